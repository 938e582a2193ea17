// SPDX-License-Identifier: MIT
// The CPU cost of one step of a two-component model on an orbit, for the table tool: ratios in one process.
#pragma once
#include <algorithm>
#include <array>
#include <ctime>
#include <cmath>
#include <numbers>
#include <vector>

#include <elfric/history/vec2.hpp>

namespace elfric::test {

/// Ellipses of 64 steps, semi-axes 0.6 and 0.3 (in units of slip), ζ = ζ0 (1 + 0.05 sin(2πt/64 + 1)),
/// after a first step into contact at the centre: the shape of elfric-bench's orbit path.
inline std::vector<std::pair<double, vec2>> timing_orbit(double zeta0, double slip, int cycles) {
  std::vector<std::pair<double, vec2>> out{{zeta0, {}}};
  for (int k = 0; k <= 64 * cycles; ++k) {
    const double t = 2 * std::numbers::pi * k / 64;
    out.push_back({zeta0 * (1 + 0.05 * std::sin(t + 1)), slip * vec2{0.6 * std::cos(t), 0.3 * std::sin(t)}});
  }
  return out;
}

/// CPU ns per step of one fresh model from make() over the path: CPU time, as elfric-bench, since
/// the wall clock also counts the time a shared machine runs other processes.
template <class Make>
double ns_per_step(Make make, const std::vector<std::pair<double, vec2>>& path) {
  auto model = make();
  double sink = 0;
  const std::clock_t start = std::clock();
  for (const auto& [zeta, xi] : path) {
    model.step(zeta, xi);
    sink += model.tangential_force().x;  // F is what a host reads each step
  }
  const double took = 1e9 * static_cast<double>(std::clock() - start) / CLOCKS_PER_SEC;
  return std::isfinite(sink) ? took / static_cast<double>(path.size()) : NAN;  // keeps the loop's result alive
}

/// The least ns per step of each model over `rounds` rounds, the models taking turns within a
/// round, so that a busy spell of a shared machine falls on all of them alike.
template <class... Make>
std::array<double, sizeof...(Make)> least_ns_per_step(const std::vector<std::pair<double, vec2>>& path, int rounds,
                                                      Make... make) {
  std::array<double, sizeof...(Make)> best;
  best.fill(INFINITY);
  for (int r = 0; r < rounds; ++r) {
    std::size_t i = 0;
    ((best[i] = std::min(best[i], ns_per_step(make, path)), ++i), ...);
  }
  return best;
}

}  // namespace elfric::test
