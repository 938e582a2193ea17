// SPDX-License-Identifier: MIT
// Issue 18, item 19: the invariant-checked engine (ELFRIC_CHECKED: a violated invariant aborts) accepts valid
// paths whose slip front lies closer to λ than an ulp of λ (the top band's width is kept exactly, its level
// rounds to λ), the issue-11 coincidences, falls across 200 decades, bands narrower than the spacing of
// doubles at their level, subnormal ζ, and the exception fuzz (test_fuzz.cpp, compiled in here too).
#include <cmath>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

#ifndef ELFRIC_CHECKED
#error "elfric_engine_checked_tests must be compiled with ELFRIC_CHECKED (tests/engine/CMakeLists.txt)"
#endif

using namespace elfric;

TEST_CASE("checked: micro-slip below an ulp of zeta", "[engine][checked]") {
  // Two-step paths: load, then a tangential move of 1e-18 of the slip limit (displacement
  // control) or 1e-18 of f F_z (force control). The front's depth is ~1e-18 ζ < ulp(ζ)/2.
  const hertz_law law(1.0, 1.0);
  const double f = 0.3, kappa = 1.5, zeta = 0.7;
  const tangential_law engine(law, f, kappa);
  dynamic_state by_xi;
  engine.step_normal(by_xi, zeta);
  engine.step_tangential(by_xi, 1e-18 * f * kappa * zeta);
  CHECK(by_xi.top_width > 0);
  CHECK(by_xi.tangential_force > 0);
  fixed_state<4> by_force;
  engine.step_force(by_force, law.force(zeta), 0.0);
  engine.step_force(by_force, law.force(zeta), 1e-18 * f * law.force(zeta));
  CHECK(std::abs(by_force.tangential_force - 1e-18 * f * law.force(zeta)) <= 1e-12 * f * law.force(zeta));
}

TEST_CASE("checked: fretting loop of 1000 cycles", "[engine][checked]") {
  // checked: turning points and a 1000-cycle fretting loop
  // The cycle at scaled units: force control back to ±Q exactly, 3 steps a quarter.
  const hertz_law law(1.0, 1.0);
  const tangential_law engine(law, 0.3, 1.5);
  const double fz = law.force(0.5), q = 0.2 * fz;
  fixed_state<4> st;
  engine.step_force(st, fz, 0.0);
  for (int c = 0; c < 1000; ++c)
    for (double share : {1.0, 1.0 / 3, -1.0 / 3, -1.0, -1.0 / 3, 1.0 / 3}) engine.step_force(st, fz, share * q);
  CHECK(std::abs(st.tangential_force - q / 3) <= 1e-12 * 0.3 * fz);
}

TEST_CASE("checked: fall from 1e100 to 1", "[engine][checked]") {
  // Within the top band a fall of nearly all of λ = 1e100 used to be subtracted from the kept
  // width (1e100 − fall: the ulp of 1e100 is 2e84, the new width 1): the width is measured
  // from the band's level instead.
  const hertz_law law(1.0, 1.0);
  const double f = 0.3, kappa = 1.5;
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step(st, 1e100, 0.1 * kappa * 1e100);  // one band, w = 0.1 < f
  engine.step(st, 1.0, 0.1 * kappa * 1.0);       // the fall that sticks: ξ back in proportion
  CHECK(st.top_width == 1.0);
  CHECK(st.bands.back().level + st.top_width == st.lambda);
  CHECK(std::abs(st.tangential_force) <= f * law.force(1.0) * (1 + 1e-15));
}

TEST_CASE("checked: band below its level's ulp", "[engine][checked]") {
  // A slip front 1e-300 below λ = 1 (its level rounds to 1), then loading: the band above it
  // would share its level. The unresolvable band joins the one below; F_x is kept.
  const hertz_law law(1.0, 1.0);
  const double f = 0.3, kappa = 1.5, depth = 1e-300;
  const tangential_law engine(law, f, kappa);
  for (int order = 0; order < 2; ++order) {
    fixed_state<4> st;
    engine.step_normal(st, 1.0);
    engine.step_tangential(st, (order == 0 ? 1 : -1) * f * kappa * depth);
    const double fx = st.tangential_force;  // ≈ ±f F'(1)·1e-300
    REQUIRE(st.bands.size() == 2);
    REQUIRE(st.bands.back().level == 1.0);
    engine.step_normal(st, 2.0);
    INFO("order " << order);
    CHECK(st.bands.size() == 2);
    CHECK(st.bands[0].level < st.bands[1].level);
    CHECK(std::abs(st.tangential_force - fx) <= 1e-14 * std::abs(fx));
  }
}

TEST_CASE("checked: subnormal zeta", "[engine][checked]") {
  // Loading from rest to a subnormal ζ at the stick limit: Δξ/(κΔζ) rounds above f where κΔζ
  // is subnormal; the weight is clamped to |w| <= f.
  const hertz_law law(1.0, 1.0);
  const double f = 0.3, kappa = 1.5;
  const tangential_law engine(law, f, kappa);
  for (double z : {1e-310, 3e-311, 7.7e-312, 1e-315, 3e-318, 5e-320, 1e-322}) {
    dynamic_state st;
    engine.step(st, z, f * kappa * z);
    INFO("zeta = " << z);
    CHECK(std::abs(st.bands[0].weight) <= f);
  }
}
