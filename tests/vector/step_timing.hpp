// SPDX-License-Identifier: MIT
// The CPU cost of one step of a two-component model on an orbit, for the table tool: ratios in one process.
#pragma once
#include <algorithm>
#include <chrono>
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

/// Wall-clock ns per step of a fresh model from make() over the path, the least of `repeats` runs
/// (the least is the run the shared machine disturbed least).
template <class Make>
double ns_per_step(Make make, const std::vector<std::pair<double, vec2>>& path, int repeats) {
  double best = INFINITY;
  for (int r = 0; r < repeats; ++r) {
    auto model = make();
    double sink = 0;
    const auto start = std::chrono::steady_clock::now();
    for (const auto& [zeta, xi] : path) {
      model.step(zeta, xi);
      sink += model.tangential_force().x;  // F is what a host reads each step
    }
    const std::chrono::duration<double, std::nano> took = std::chrono::steady_clock::now() - start;
    if (!std::isfinite(sink)) return NAN;  // keeps the loop's result alive
    best = std::min(best, took.count() / static_cast<double>(path.size()));
  }
  return best;
}

}  // namespace elfric::test
