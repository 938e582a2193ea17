// SPDX-License-Identifier: MIT
// Issue 18, item 19: the invariant-checked engine (ELFRIC_CHECKED: a violated invariant aborts) accepts valid
// paths whose slip front lies closer to λ than an ulp of λ (the top band's width is kept exactly, its level
// rounds to λ), and the issue-11 coincidences.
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
