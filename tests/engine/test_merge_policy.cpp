// SPDX-License-Identifier: MIT
// Issue 15, item 3: which pair a full fixed state merges. The error must stay small against the
// *current* f·F_z throughout an impact's unloading, not only against the peak force.
// The hidden case [.merge_errors] prints the table of docs/history.md, "merging".
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>

#include "../../bench/paths.hpp"

using namespace elfric;

namespace {

struct merge_errors {
  double vs_current = 0;  ///< max over the steps with F_z > 0 of |F_x − F_x,exact| / (f F_z)
  double vs_peak = 0;     ///< max over laps of max |F_x − F_x,exact| / (f · max F_z of the lap)
  long beyond_bound = 0;  ///< steps with |F_x − F_x,exact| > the state's error_bound
};

/// The benchmark's setting (bench/main.cpp: steel on steel, R = 10 mm, f = 0.3, ζ0 = 1 µm) and
/// its --quick path sets (8 laps of 2048 steps per kind, each lap from a fresh contact), as
/// bench/fixture.hpp measures them: fixed_state<N> against dynamic storage (exact) on the same lap.
template <std::size_t N>
merge_errors errors_on(bench::path_kind kind, merge_rule rule, double impact_noise = bench::impact_noise) {
  const auto pair = contact_pair::equal(material(210e9, 0.3));
  const hertz_law law(pair.effective_modulus(), 0.01);
  const double f = 0.3, kappa = pair.compliance_ratio(), zeta0 = 1e-6;
  const tangential_law engine(law, f, kappa, {.merge_tolerance = 0, .track_dissipation = false, .full_stack_merge = rule});
  const bench::path_set paths = bench::make_paths(kind, 2048, 8, {zeta0, f * kappa * zeta0}, impact_noise);
  merge_errors e;
  for (const auto& lap : paths.variants) {
    fixed_state<N> fixed;
    dynamic_state exact;
    double worst = 0, peak = 0;
    for (const bench::sample& p : lap) {
      engine.step(fixed, p.zeta, p.xi);
      engine.step(exact, p.zeta, p.xi);
      const double fz = engine.normal_force(exact);
      const double diff = std::abs(fixed.tangential_force - exact.tangential_force);
      if (fz > 0) e.vs_current = std::max(e.vs_current, diff / (f * fz));
      if (diff > fixed.error_bound + 1e-13 * f * fz) ++e.beyond_bound;
      worst = std::max(worst, diff);
      peak = std::max(peak, fz);
    }
    e.vs_peak = std::max(e.vs_peak, worst / (f * peak));
  }
  return e;
}

constexpr bench::path_kind all_kinds[] = {bench::path_kind::walk, bench::path_kind::impact,
                                          bench::path_kind::fretting, bench::path_kind::decaying_fretting};

template <std::size_t N>
void print_row(bench::path_kind kind) {
  const merge_errors a = errors_on<N>(kind, merge_rule::least_bound);
  const merge_errors b = errors_on<N>(kind, merge_rule::force_relative);
  std::printf("| %s | %zu | %.3g | %.3g | %.3g | %.3g | %ld |\n", bench::name(kind).data(), N, a.vs_current,
              b.vs_current, a.vs_peak, b.vs_peak, a.beyond_bound + b.beyond_bound);
}

}  // namespace

TEST_CASE("merge errors against impact noise", "[.merge_noise]") {
  // Prints capacity 16 and 32 on the bench's impact paths with the noise of ξ per step scaled
  // from 0 (smooth impacts) to the bench's 0.01 fκζp: how much of the capacity-16 error is
  // the loading bands' random weights (docs/performance.md, "Merge rules").
  std::printf("| impact noise | capacity | error / (f F_z), least_bound | force_relative | vs peak, least_bound | "
              "force_relative | steps beyond bound |\n| ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const double noise : {0.0, 0.001, 0.003, bench::impact_noise}) {
    const auto row = [noise](std::size_t n, const merge_errors& a, const merge_errors& b) {
      std::printf("| %g | %zu | %.3g | %.3g | %.3g | %.3g | %ld |\n", noise, n, a.vs_current, b.vs_current, a.vs_peak,
                  b.vs_peak, a.beyond_bound + b.beyond_bound);
    };
    row(16, errors_on<16>(bench::path_kind::impact, merge_rule::least_bound, noise),
        errors_on<16>(bench::path_kind::impact, merge_rule::force_relative, noise));
    row(32, errors_on<32>(bench::path_kind::impact, merge_rule::least_bound, noise),
        errors_on<32>(bench::path_kind::impact, merge_rule::force_relative, noise));
  }
}

TEST_CASE("merge errors on the bench paths", "[.merge_errors]") {
  // Prints, per path kind and capacity 4, 8, 16, for merge_rule::least_bound and force_relative:
  // the worst error relative to the current f·F_z, relative to the lap's peak f·F_z, and the
  // steps where error_bound was beaten (must be 0).
  std::printf("| path | capacity | error / (f F_z), least_bound | force_relative | vs peak, least_bound | "
              "force_relative | steps beyond bound |\n");
  std::printf("| --- | ---: | ---: | ---: | ---: | ---: | ---: |\n");
  for (const auto kind : all_kinds) {
    print_row<4>(kind);
    print_row<8>(kind);
    print_row<16>(kind);
  }
}

TEST_CASE("Force-relative merges on bench paths", "[engine][merge]") {
  // On the bench's paths a full fixed_state<16> with merge_rule::force_relative keeps its error
  // small against the current f·F_z, not only against the peak; merge_rule::least_bound (the
  // default) errs by 0.249 of the current f·F_z on the impacts. Measured with this file's
  // [.merge_errors] case; the limits are about 1.4× the measured values. The goal of
  // 1e-3 on the impacts is not met (docs/history.md, "merging").
  const auto rule = merge_rule::force_relative;
  const merge_errors impact = errors_on<16>(bench::path_kind::impact, rule);
  CHECK(impact.vs_current <= 1e-2);  // measured 7.15e-3 (least_bound 0.249)
  CHECK(impact.vs_peak <= 5e-3);     // measured 3.59e-3 (least_bound 3.59e-3)
  const merge_errors walk = errors_on<16>(bench::path_kind::walk, rule);
  CHECK(walk.vs_current == 0);  // 16 bands never fill on the walk
  const merge_errors fretting = errors_on<16>(bench::path_kind::fretting, rule);
  CHECK(fretting.vs_current <= 2.5e-5);  // measured 1.64e-5 (least_bound 5.54e-5)
  const merge_errors decaying = errors_on<16>(bench::path_kind::decaying_fretting, rule);
  CHECK(decaying.vs_current <= 1.6e-2);  // measured 1.15e-2 (least_bound 6.96e-2)
  for (const merge_errors& e : {impact, walk, fretting, decaying}) CHECK(e.beyond_bound == 0);
  // The default rule does not pass the impact limit (this case's reason to exist).
  CHECK(errors_on<16>(bench::path_kind::impact, merge_rule::least_bound).vs_current > 1e-2);
}

TEST_CASE("Force-relative merges: force control", "[engine][merge]") {
  // Under force control a force_relative state ends each step on its target (the merge comes
  // before the solve), its (ζ, ξ) path replays under displacement control to the same F_x, and
  // the exact engine on that path stays within error_bound.
  const hertz_law law(1.0, 1.0);
  const double f = 0.3, kappa = 1.5, p0 = law.force(1.0);
  const tangential_law engine(law, f, kappa, {.merge_tolerance = 0, .track_dissipation = true,
                                              .full_stack_merge = merge_rule::force_relative});
  const auto run = [&]<class State>(State) {
    std::mt19937_64 rng(15);
    std::uniform_real_distribution<double> load(0.2, 1.5), share(-0.95, 0.95);
    State st;
    struct vertex { double lambda, xi, fx, bound; };
    std::vector<vertex> path;
    for (int i = 0; i < 3000; ++i) {
      const double fz = load(rng) * p0, fx = share(rng) * f * fz;
      engine.step_force(st, fz, fx);
      REQUIRE(std::abs(st.tangential_force - fx) <= 1e-12 * f * p0);
      path.push_back({st.lambda, st.xi, st.tangential_force, st.error_bound});
    }
    State same;
    dynamic_state exact;
    const tangential_law exact_engine(law, f, kappa);
    for (const vertex& v : path) {
      engine.step(same, v.lambda, v.xi);
      exact_engine.step(exact, v.lambda, v.xi);
      REQUIRE(std::abs(same.tangential_force - v.fx) <= 1e-12 * f * p0);
      REQUIRE(std::abs(v.fx - exact.tangential_force) <= v.bound + 1e-12 * f * p0);
    }
  };
  run(fixed_state<4>{});
  run(fixed_state<16>{});
}
