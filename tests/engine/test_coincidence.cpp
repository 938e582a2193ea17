// SPDX-License-Identifier: MIT
// Issue 11: targets chosen exactly equal to stored values (turning points in F_x and ξ, ζ back at a band
// level, F_z back at an earlier value, F_x = 0, repeated vertices, the sliding limit from inside, a step
// ending exactly at gross slip), for every registered law, both controls and three state types.
#include <cmath>
#include <limits>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>

#include "../law_samples.hpp"
#include "engine_checks.hpp"

using namespace elfric;
using elfric::test::reached;
using elfric::test::target;

namespace {

// (F_z/P0, F_x/(f P0)): loading, a turning point at +0.5 reached three times, F_x = 0, repeated
// vertices, F_z away and back to the same value, and +0.5 again after a normal excursion.
const std::vector<target> force_program = {
    {1, 0},    {1, 0.5},  {1, -0.5}, {1, 0.5},  {1, 0.2},   {1, 0.5}, {1, 0.5}, {1, 0},
    {1, 0},    {0.7, 0.3}, {1, 0.3}, {1, -0.5}, {1.3, -0.5}, {1, -0.5}, {1, 0.5}, {1, -0.5},
    {0.7, 0},  {1, 0.5},  {0.7, 0},  {1, 0.5},  {1, 0.2},   {1, 0.5}};

// (ζ/λ0, ξ/(f κ λ0)): the same in displacement control, plus ζ back at the level where a band
// was stored (0.7 after 0.7 → 1), a separation and a step ending exactly at gross slip.
const std::vector<target> displacement_program = {
    {1, 0},   {1, 0.3},  {1, -0.3}, {1, 0.3},   {1, 0.1},  {1, 0.3},  {1, 0.3}, {0.7, 0.3},
    {1, 0.3}, {0.7, 0.3}, {1, 0.5}, {0.7, 0.2}, {1, 0},    {1, 0},    {-0.1, 0}, {1, 0},
    {1, 1},   {1, 0.2},  {1, 1.5},  {1, 1.5},   {0.5, 1.5}, {1, 1.5}};

template <class Law, class S>
std::vector<reached> run_force(const tangential_law<Law>& engine, double p0) {
  const double f = engine.friction_coefficient();
  contact_state<S> st;
  std::vector<reached> out;
  double dissipation = 0;
  for (const auto& [fz_share, fx_share] : force_program) {
    const double fz = fz_share * p0, fx = fx_share * f * p0;
    engine.step_force(st, fz, fx);
    INFO("force control to (" << fz << ", " << fx << ")");
    REQUIRE(std::abs(st.tangential_force - fx) <= 1e-12 * f * p0);
    elfric::test::check_coulomb(engine, st);
    REQUIRE(st.dissipation >= dissipation);
    dissipation = st.dissipation;
    out.push_back({st.lambda, st.xi, st.tangential_force, st.error_bound});
  }
  // The sliding limit approached from inside: the largest double below f·F_z is accepted.
  engine.step_force(st, p0, std::nextafter(f * p0, 0.0));
  REQUIRE(std::abs(st.tangential_force - f * p0) <= 1e-12 * f * p0);
  elfric::test::check_coulomb(engine, st);
  engine.step_force(st, p0, -std::nextafter(f * p0, 0.0));
  elfric::test::check_coulomb(engine, st);
  return out;
}

/// The force-controlled run replayed under displacement control (its ξ column): the same F_x
/// to 1e-12 f P0 with the same state type, and within error_bound of the exact engine.
template <class Law, class S>
void replay(const tangential_law<Law>& engine, const std::vector<reached>& path, double p0) {
  const double f = engine.friction_coefficient();
  contact_state<S> same;
  dynamic_state exact;
  for (const reached& v : path) {
    engine.step(same, v.lambda, v.xi);
    engine.step(exact, v.lambda, v.xi);
    INFO("replay at (" << v.lambda << ", " << v.xi << ")");
    REQUIRE(std::abs(same.tangential_force - v.fx) <= 1e-12 * f * p0);
    REQUIRE(std::abs(v.fx - exact.tangential_force) <= v.error_bound + 1e-12 * f * p0);
  }
}

template <class Law, class S>
void run_displacement(const tangential_law<Law>& engine, double lambda0) {
  const double scale = engine.friction_coefficient() * engine.compliance_ratio() * lambda0;
  contact_state<S> st;
  dynamic_state exact;
  double dissipation = 0;
  for (const auto& [zeta_share, xi_share] : displacement_program) {
    engine.step(st, zeta_share * lambda0, xi_share * scale);
    engine.step(exact, zeta_share * lambda0, xi_share * scale);
    INFO("displacement control to (" << zeta_share * lambda0 << ", " << xi_share * scale << ")");
    elfric::test::check_coulomb(engine, st);
    REQUIRE(st.dissipation >= dissipation);
    dissipation = st.dissipation;
    const double slack = 1e-12 * engine.friction_coefficient() * engine.law().force(lambda0);
    REQUIRE(std::abs(st.tangential_force - exact.tangential_force) <= st.error_bound + slack);
  }
}

template <class Law, class S>
void coincidences(const Law& law, double lambda0, merge_rule rule = merge_rule::least_bound) {
  const tangential_law engine(law, 0.3, 1.5, {.merge_tolerance = 0, .track_dissipation = true, .full_stack_merge = rule});
  const double p0 = law.force(lambda0);
  const auto path = run_force<Law, S>(engine, p0);
  if constexpr (Law::has_finite_approach) {
    replay<Law, S>(engine, path, p0);
    run_displacement<Law, S>(engine, lambda0);
  }
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("coincidence family", "[engine][coincidence]", elfric::test::all_laws) {
  // Every sample of every law at the middle of its grid, for fixed_state<4> (merging all the
  // time), fixed_state<16> and the exact dynamic_state; the fixed states with both merge rules.
  using L = TestType;
  for (const L& law : elfric::test::law_samples<L>::make()) {
    const auto lambdas = elfric::test::sample_lambdas(law);
    const double lambda0 = lambdas[lambdas.size() / 2];
    INFO(law.name() << ", lambda0 = " << lambda0);
    coincidences<L, fixed_bands<4>>(law, lambda0);
    coincidences<L, fixed_bands<16>>(law, lambda0);
    coincidences<L, fixed_bands<4>>(law, lambda0, merge_rule::force_relative);
    coincidences<L, fixed_bands<16>>(law, lambda0, merge_rule::force_relative);
    coincidences<L, dynamic_bands>(law, lambda0);
  }
}
