// SPDX-License-Identifier: MIT
// Stability of the engine at the extremes: micro-slip, f → 0 and f → ∞, the onset of sliding, very long paths, merging.
#include <cmath>
#include <random>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>

#include "history_paths.hpp"

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const hertz_law law(1.0, 1.0);
const double kappa = 1.5;
}  // namespace

TEST_CASE("Micro-slip stick stiffness", "[history][extremes]") {
  // Micro-slip: xi/(f kappa zeta) = 1e-14 gives the stick stiffness
  const double f = 0.3, zeta = 0.7;
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step_normal(st, zeta);
  const double xi = 1e-14 * f * kappa * zeta;
  engine.step_tangential(st, xi);
  const double stick = xi * law.stiffness(zeta) / kappa;
  // Exact F_x differs from ξF'/κ by O(ξ²): 1e-14 relative. The front's depth below ζ is
  // kept exactly (contact_state::top_width), so F_x is good to a few ulps, not to ulp(ζ)·F'.
  CHECK_THAT(st.tangential_force, WithinRel(stick, 1e-12));
  CHECK_THAT(engine.stiffness(st).dfx_dxi_backward, WithinRel(law.stiffness(zeta) / kappa, 1e-15));
}

TEST_CASE("f -> 0 and f = 1e6", "[history][extremes]") {
  std::mt19937_64 rng(1);
  for (double f : {0.0, 1e-12, 1e6}) {
    const tangential_law engine(law, f, kappa);
    dynamic_state st;
    for (const auto& v : elfric::testing::random_path(rng, 40, 0.3, kappa)) {
      engine.step(st, v.zeta, v.xi);
      REQUIRE(std::isfinite(st.tangential_force));
      REQUIRE(std::abs(st.tangential_force) <= f * law.force(st.lambda) * (1 + 1e-14));
      REQUIRE(std::isfinite(st.dissipation));
    }
  }
  // f = 1e6: a tangential step from the normal state stays stuck to O(1/f).
  const tangential_law sticky(law, 1e6, kappa);
  dynamic_state st;
  sticky.step_normal(st, 0.5);
  sticky.step_tangential(st, 1e-3);
  CHECK_THAT(st.tangential_force, WithinRel(1e-3 * law.stiffness(0.5) / kappa, 1e-8));
}

TEST_CASE("onset of gross slip", "[history][extremes]") {
  // The onset of gross slip: the stick level zeta* -> 0.
  const double f = 0.3, zeta = 0.5;
  const tangential_law engine(law, f, kappa);
  const double limit = f * kappa * zeta;
  for (double below : {1e-3, 1e-8, 1e-13}) {
    dynamic_state st;
    engine.step_normal(st, zeta);
    const auto r = engine.step_tangential(st, limit * (1 - below));
    CHECK(r.regime == step_regime::partial_slip);
    CHECK_THAT(st.tangential_force, WithinRel(f * law.force(zeta), 2 * below));
    CHECK(engine.slip(st).stick_radius / engine.slip(st).contact_radius < std::sqrt(below) * 1.01);
  }
  dynamic_state st;
  engine.step_normal(st, zeta);
  const auto r = engine.step_tangential(st, 1.5 * limit);
  CHECK(r.regime == step_regime::gross_slip);
  CHECK_THAT(r.sliding, WithinRel(0.5 * limit, 1e-14));
  CHECK_THAT(st.tangential_force, WithinRel(f * law.force(zeta), 1e-15));
  CHECK(engine.slip(st).stick_radius == 0);
  CHECK(engine.stiffness(st).dfx_dxi_forward == 0);
}

TEST_CASE("1e7 segments of a cyclic path", "[history][extremes][long]") {
  // 1e7 segments of a cyclic path: no drift, bounded memory
  const double f = 0.3;
  const tangential_law engine(law, f, kappa, history_options{0, false});
  dynamic_state st;
  // A fretting cycle with the normal load breathing: 4 segments per cycle.
  const auto cycle = [&] {
    engine.step(st, 0.9, 0.05);
    engine.step(st, 0.6, -0.04);
    engine.step(st, 0.8, -0.06);
    engine.step(st, 0.7, 0.03);
  };
  cycle();
  cycle();
  const auto reference = st;
  std::size_t deepest = 0;
  for (int i = 0; i < 2'500'000; ++i) {
    cycle();
    deepest = std::max(deepest, st.bands.size());
  }
  CHECK(deepest <= reference.bands.size() + 4);
  CHECK_THAT(st.tangential_force, WithinAbs(reference.tangential_force, 1e-14));
  CHECK_THAT(st.xi, WithinAbs(reference.xi, 1e-15));
}

TEST_CASE("Fixed-capacity error budget", "[history][merge]") {
  // The fixed-capacity error budget bounds the difference from the exact mode
  const double f = 0.3;
  const power_law cone_like(1.0, 1.0, 1.3);
  const tangential_law exact(cone_like, f, kappa);
  const tangential_law tolerant(cone_like, f, kappa, history_options{1e-2, true});
  std::mt19937_64 rng(9);
  double largest_bound = 0;
  for (int p = 0; p < 300; ++p) {
    dynamic_state ref;
    fixed_state<4> four;
    fixed_state<8> eight;
    dynamic_state merged;
    for (const auto& v : elfric::testing::random_path(rng, 60, f, kappa)) {
      exact.step(ref, v.zeta, v.xi);
      exact.step(four, v.zeta, v.xi);
      exact.step(eight, v.zeta, v.xi);
      tolerant.step(merged, v.zeta, v.xi);
      const double slack = 1e-13 * f * cone_like.force(1.0);
      REQUIRE(std::abs(four.tangential_force - ref.tangential_force) <= four.error_bound + slack);
      REQUIRE(std::abs(eight.tangential_force - ref.tangential_force) <= eight.error_bound + slack);
      REQUIRE(std::abs(merged.tangential_force - ref.tangential_force) <= merged.error_bound + slack);
      REQUIRE(four.bands.size() <= 4);
      largest_bound = std::max(largest_bound, four.error_bound);
    }
  }
  CHECK(largest_bound > 0);  // the capacity was reached, so the bound was exercised
}

TEST_CASE("Separation then virgin re-contact", "[history][extremes]") {
  // Separation to negative zeta, then contact again, starts from a virgin memory
  const tangential_law engine(law, 0.3, kappa);
  dynamic_state apart, fresh;
  engine.step(apart, 0.5, 0.1);
  CHECK(engine.step(apart, -0.2, 0.1).regime == step_regime::separated);
  CHECK(apart.tangential_force == 0);
  // Back into contact along (−0.2, 0.1) → (0.5, 0.2): the contact starts where the segment
  // crosses ζ = 0, so its in-contact increment is 0.1·0.5/0.7, a fresh contact's first step.
  engine.step(apart, 0.5, 0.2);
  engine.step(fresh, 0.5, 0.1 * 0.5 / 0.7);
  CHECK_THAT(apart.tangential_force, WithinRel(fresh.tangential_force, 1e-15));
  CHECK_THAT(apart.top_span, WithinRel(fresh.top_span, 1e-15));
}
