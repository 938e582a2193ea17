// SPDX-License-Identifier: MIT
// Issue 11: error_bound bounds the present |F_x − F_x,exact| after every step (random paths, every capacity,
// δ-merging), never exceeds the trivial bound 2 f F_z, and forgets merges on separation and long gross slip.
// The hidden case [.tightness] prints bound / true error on the benchmark's paths (docs/performance.md).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>

#include "../../bench/paths.hpp"
#include "../history_paths.hpp"

using namespace elfric;

namespace {
const double f = 0.3, kappa = 1.5;

/// Drives `approx` and the exact engine along the same path; REQUIREs the bound at every step.
template <class Law, class S>
void check_path(const tangential_law<Law>& engine, const tangential_law<Law>& exact_engine,
                const std::vector<elfric::testing::vertex>& path) {
  contact_state<S> approx;
  dynamic_state exact;
  for (const auto& v : path) {
    engine.step(approx, v.zeta, v.xi);
    exact_engine.step(exact, v.zeta, v.xi);
    const double fz = engine.law().force(approx.lambda);
    INFO("at (" << v.zeta << ", " << v.xi << "): Fx = " << approx.tangential_force << ", exact "
                << exact.tangential_force << ", bound " << approx.error_bound);
    REQUIRE(approx.error_bound <= 2 * f * fz);
    REQUIRE(std::abs(approx.tangential_force - exact.tangential_force) <= approx.error_bound + 1e-13 * f * fz);
  }
}
}  // namespace

TEST_CASE("error bound on random paths", "[engine][error_bound]") {
  // 300 random 60-segment paths (history_paths.hpp) for Hertz and a cone-like power law, the
  // three fixed capacities with either merge rule and δ = 1e-2 merging on dynamic storage.
  const hertz_law hertz(1.0, 1.0);
  const power_law cone_like(1.0, 1.0, 1.3);
  std::mt19937_64 rng(17);
  const auto run = [&](const auto& law) {
    const tangential_law exact(law, f, kappa);
    const tangential_law tolerant(law, f, kappa, history_options{1e-2, true});
    const tangential_law relative(law, f, kappa, history_options{0, true, merge_rule::force_relative});
    for (int p = 0; p < 300; ++p) {
      const auto path = elfric::testing::random_path(rng, 60, f, kappa);
      check_path<std::decay_t<decltype(law)>, fixed_bands<4>>(exact, exact, path);
      check_path<std::decay_t<decltype(law)>, fixed_bands<8>>(exact, exact, path);
      check_path<std::decay_t<decltype(law)>, fixed_bands<16>>(exact, exact, path);
      check_path<std::decay_t<decltype(law)>, fixed_bands<4>>(relative, exact, path);
      check_path<std::decay_t<decltype(law)>, fixed_bands<8>>(relative, exact, path);
      check_path<std::decay_t<decltype(law)>, fixed_bands<16>>(relative, exact, path);
      check_path<std::decay_t<decltype(law)>, dynamic_bands>(tolerant, exact, path);
    }
  };
  run(hertz);
  run(cone_like);
}

TEST_CASE("error bound forgets", "[engine][error_bound]") {
  // A long random walk in partial slip fills fixed_state<4> with merges; then a separation,
  // or a gross slip farther than every spring's error (slip_error), makes the state exact again: bound 0.
  const hertz_law law(1.0, 1.0);
  const tangential_law engine(law, f, kappa);
  std::mt19937_64 rng(5);
  std::normal_distribution<double> step(0.0, 0.05 * f * kappa);
  fixed_state<4> st;
  double xi = 0;
  engine.step(st, 1.0, 0.0);
  for (int i = 0; i < 2000; ++i) engine.step(st, 0.8 + 0.2 * std::sin(0.1 * i), xi += step(rng));
  REQUIRE(st.error_bound > 0);
  fixed_state<4> separated = st;
  engine.step(separated, -0.1, xi);
  CHECK(separated.error_bound == 0);
  engine.step(st, 1.0, xi + st.slip_error + 3 * f * kappa);  // slides farther than any spring's error
  CHECK(st.error_bound == 0);
  CHECK(st.slip_error == 0);
}

TEST_CASE("error bound on a 200000-step walk", "[engine][error_bound]") {
  // The case: a long random walk at constant ζ (the benchmark's walk) with a small
  // memory, capacity 4. The old bound (the sum of every merge ever made) grew without limit,
  // far above 2 f F_z; the present bound stays below it and above the true error at every step.
  const hertz_law law(1.0, 1.0);
  const tangential_law engine(law, f, kappa, history_options{0, false});
  const auto set = elfric::bench::make_paths(elfric::bench::path_kind::walk, 200000, 1, {1.0, f * kappa});
  fixed_state<4> approx;
  dynamic_state exact;
  double worst_error = 0, largest_bound = 0;
  for (const auto& p : set.variants[0]) {
    engine.step(approx, p.zeta, p.xi);
    engine.step(exact, p.zeta, p.xi);
    const double error = std::abs(approx.tangential_force - exact.tangential_force);
    const double fz = law.force(approx.lambda);
    if (!(error <= approx.error_bound + 1e-13 * f * fz) || !(approx.error_bound <= 2 * f * fz)) {
      INFO("error " << error << ", bound " << approx.error_bound);
      REQUIRE(false);
    }
    worst_error = std::max(worst_error, error);
    largest_bound = std::max(largest_bound, approx.error_bound);
  }
  WARN("200000-step walk, capacity 4: worst error " << worst_error << ", largest bound " << largest_bound
                                                     << ", 2 f Fz " << 2 * f * law.force(1.0));
  CHECK(largest_bound <= 2 * f * law.force(1.0));
}

TEST_CASE("error bound tightness", "[.tightness]") {
  // bound / true error at every step where the true error exceeds 1e-12 f F_z, on the
  // benchmark's four path kinds (bench/paths.hpp, 4 laps of 4096 steps each), capacities 4 and 16.
  const hertz_law law(1.0, 1.0);
  const tangential_law engine(law, f, kappa, history_options{0, false});
  for (auto kind : {elfric::bench::path_kind::walk, elfric::bench::path_kind::impact,
                    elfric::bench::path_kind::fretting, elfric::bench::path_kind::decaying_fretting}) {
    const auto set = elfric::bench::make_paths(kind, 4096, 4, {1.0, f * kappa});
    const auto measure = [&](auto approx) {
      std::vector<double> ratios;
      double worst_error = 0;
      for (const auto& lap : set.variants) {
        dynamic_state exact;
        approx = {};
        for (const auto& p : lap) {
          engine.step(approx, p.zeta, p.xi);
          engine.step(exact, p.zeta, p.xi);
          const double error = std::abs(approx.tangential_force - exact.tangential_force);
          worst_error = std::max(worst_error, error);
          if (error > 1e-12 * f * law.force(approx.lambda)) ratios.push_back(approx.error_bound / error);
        }
      }
      std::sort(ratios.begin(), ratios.end());
      const double median = ratios.empty() ? 0 : ratios[ratios.size() / 2];
      std::printf("%-18s capacity %2zu: %6zu steps with error, bound/error median %.3g, min %.3g, max %.3g (worst error %.3g f Fz0)\n",
                  std::string(elfric::bench::name(kind)).c_str(), decltype(approx.bands)::max_size(), ratios.size(),
                  median, ratios.empty() ? 0 : ratios.front(), ratios.empty() ? 0 : ratios.back(),
                  worst_error / (f * law.force(1.0)));
    };
    measure(fixed_state<4>{});
    measure(fixed_state<16>{});
  }
}
