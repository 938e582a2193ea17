// SPDX-License-Identifier: MIT
// The oblique impact scene: frictionless limits against Hertz's closed forms, sliding throughout
// against the impulse balance, and the whole ψ_in range against the brute-force spring bed.
#include <cmath>
#include <numbers>

#include <boost/math/special_functions/beta.hpp>
#include <catch2/catch.hpp>

#include <elfric/history/spring_bed.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>
#include <elfric/models/material.hpp>
#include <elfric/models/oblique_impact.hpp>

using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using namespace elfric;

namespace {

// A steel sphere, R = 10 mm, on a steel half-space (equal materials: the reduction's assumption).
struct steel_sphere {
  contact_pair pair = contact_pair::equal(material(210e9, 0.3));
  double radius = 0.01, mass = solid_sphere_mass(7850, radius);
  hertz_law law{pair.effective_modulus(), radius};
  double kappa = pair.compliance_ratio(), friction = 0.3, speed = 0.1;
  impact_masses masses = impact_masses::body_on_base(mass, 0.4);
  impact_velocities at(double psi) const { return {speed, psi * friction * kappa * speed}; }
};

}  // namespace

TEST_CASE("oblique impact: frictionless Hertz", "[impact][hertz]") {
  // oblique impact: the frictionless normal impact of Hertz
  const steel_sphere s;
  const normal_impact n = frictionless_impact(s.law, s.mass, s.speed);
  // Johnson 1985 eq. (11.24): ζ_max = (15MV²/(16E*√R))^{2/5}; t_c = 2 ζ_max/V ∫_0^1 dx/√(1 − x^{5/2})
  // = (4/5) B(2/5, 1/2) ζ_max/V = 2.9432… ζ_max/V.
  const double z_max = std::pow(15 * s.mass * s.speed * s.speed / (16 * s.pair.effective_modulus() * std::sqrt(s.radius)), 0.4);
  CHECK_THAT(n.max_approach, WithinRel(z_max, 1e-14));
  CHECK_THAT(n.duration, WithinRel(0.8 * boost::math::beta(0.4, 0.5) * z_max / s.speed, 1e-12));
  CHECK_THAT(n.max_force, WithinRel(s.law.force(z_max), 1e-13));
  // The same for a power law n = 3 (another shape, same quadrature): t_c from the beta function
  // with F ∝ ζ^m, m = 1 + 1/n, W ∝ ζ^{m+1}: t_c = (2/(m+1)) B(1/(m+1), 1/2) ζ_max/V.
  const power_law cubic(s.pair.effective_modulus(), 1e6, 3.0);
  const normal_impact c = frictionless_impact(cubic, s.mass, s.speed);
  const double m = 1 + 1.0 / 3.0;
  CHECK_THAT(force_integral(cubic, c.max_approach), WithinRel(0.5 * s.mass * s.speed * s.speed, 1e-13));
  CHECK_THAT(c.duration, WithinRel(2 / (m + 1) * boost::math::beta(1 / (m + 1), 0.5) * c.max_approach / s.speed, 1e-12));
}

TEST_CASE("oblique impact: sliding throughout", "[impact]") {
  // oblique impact: sliding throughout gives psi_out = psi_in - 4 chi, from psi_in = 4 chi - 1
  // While the contact slides, F_x = f F_z, so v_t − fκv_n changes linearly with the normal
  // impulse; it stays >= 0 (sliding continues, the memory is all w = f) iff it does at both ends:
  // ψ_in >= 1 and ψ_out = ψ_in − 4χ >= −1. Hence sliding throughout exactly for ψ_in >= 4χ − 1
  // (χ >= ½), below the rigid-body threshold 4χ.
  const steel_sphere s;
  const double chi = s.masses.normal / (2 * s.kappa * s.masses.tangential);
  CHECK_THAT(chi, WithinRel((1 + 1 / 0.4) * (1 - 0.3) / (2 - 0.3), 1e-14));  // MBF: (1 + ρ²/k²)(1 − ν)/(2 − ν)
  for (const double psi : {4 * chi - 1 + 1e-3, 4 * chi, 10.0, 100.0}) {
    INFO("psi_in = " << psi);
    const oblique_impact_result r = oblique_impact(s.law, s.friction, s.kappa, s.masses, s.at(psi), {500});
    // In the discrete scheme too: Δv_t = f (M_n/M_t) Δv_n step by step.
    const double dvn = r.normal_velocity_out - s.speed;
    CHECK_THAT(r.tangential_velocity_out - s.at(psi).tangential,
               WithinRel(s.friction * s.masses.normal / s.masses.tangential * dvn, 1e-12));
    CHECK_THAT(r.psi_out, WithinAbs(psi - 4 * chi, 1e-8));  // the rebound speed is V to O(dt²) = 1e-9
    CHECK_THAT(r.tangential_impulse, WithinRel(s.friction * r.normal_impulse, 1e-12));  // J_t = f J_n
    CHECK_THAT(r.normal_impulse, WithinRel(2 * s.masses.normal * s.speed, 1e-8));
  }
  // Rigid Coulomb, for comparison: the same line, but only from 4χ on (rolling off below), odd in ψ_in.
  CHECK(rigid_coulomb_psi_out(4 * chi - 0.5, chi) == 0.0);
  CHECK_THAT(rigid_coulomb_psi_out(10.0, chi), WithinRel(10.0 - 4 * chi, 1e-15));
  CHECK_THAT(rigid_coulomb_psi_out(-10.0, chi), WithinRel(-(10.0 - 4 * chi), 1e-15));
  // Just below the threshold the contact sticks before the end, so the friction impulse falls
  // short of f times the normal one.
  const double psi_below = 4 * chi - 1.05;
  const oblique_impact_result below = oblique_impact(s.law, s.friction, s.kappa, s.masses, s.at(psi_below), {500});
  CHECK(below.psi_out > psi_below - 4 * chi + 1e-3);
}

TEST_CASE("oblique impact: energy and convergence", "[impact][spring-bed]") {
  // oblique impact: energy balance, second-order convergence, and the spring bed
  const steel_sphere s;
  for (const double psi : {0.1, 1.0, 2.5, 4.0}) {
    INFO("psi_in = " << psi);
    const auto at = [&](int steps) { return oblique_impact(s.law, s.friction, s.kappa, s.masses, s.at(psi), {steps}); };
    const oblique_impact_result coarse = at(1000), fine = at(4000), reference = at(32000);
    // Kinetic energy lost = the engine's exact friction work, to the integrator's O(dt²).
    const double kinetic_t = 0.5 * s.masses.tangential * std::pow(s.at(psi).tangential, 2);
    CHECK(std::abs(fine.energy_residual) < 1e-6 * kinetic_t);
    // ψ_out against 32 000 steps: below 2e-7 at 4000 steps, and at least 4× below the error at
    // 1000 (second order would be 16×; the discrete slip–stick events make the convergence
    // irregular: measured 4.5× at ψ_in = 4, 14–42× elsewhere).
    const double e_coarse = std::abs(coarse.psi_out - reference.psi_out), e_fine = std::abs(fine.psi_out - reference.psi_out);
    INFO("error at 1000 steps: " << e_coarse << ", at 4000: " << e_fine);
    CHECK(e_fine < 2e-7);
    CHECK(e_fine * 4 < e_coarse);

    // The same integrator with the brute-force spring bed as the tangential law (docs/theory.md's
    // reference, no bands): converges to the engine as the bed is refined.
    const auto bed_psi = [&](std::size_t springs) {
      spring_bed bed(s.law, s.friction, s.kappa, 1.001 * fine.max_approach, springs);
      auto contact = [&](double zeta, double xi) {
        bed.step(zeta, xi);
        return impact_contact_force{s.law.force(zeta), zeta > 0 ? bed.tangential_force() : 0.0, step_regime::stuck};
      };
      impact_velocities v{};
      integrate_impact(s.masses, s.at(psi), fine.frictionless_duration / 4000, 9000, contact, [](const impact_trace_row&) {}, v);
      return v.tangential / (s.friction * s.kappa * s.speed);
    };
    const double e200 = std::abs(bed_psi(200) - fine.psi_out), e2000 = std::abs(bed_psi(2000) - fine.psi_out);
    INFO("spring bed 200: " << e200 << ", 2000: " << e2000);
    CHECK(e2000 < 2e-5);       // measured 1.6e-7 … 1.2e-5
    CHECK(e2000 * 10 < e200);  // measured 31–35× for 10× the springs
  }
}

TEST_CASE("oblique impact: fixed memory converges", "[impact]") {
  // oblique impact: fixed memory converges to the exact engine as the capacity grows
  // Each loading step with a new stick ratio adds a band (about half the 2000 steps), so a fixed
  // stack merges throughout; the merge bound keeps F_x close, and ψ_out follows.
  const steel_sphere s;
  for (const double psi : {0.5, 2.0, 4.0}) {
    INFO("psi_in = " << psi);
    const auto run = [&]<class State>(State) {
      return oblique_impact<hertz_law, State>(s.law, s.friction, s.kappa, s.masses, s.at(psi), {2000}).psi_out;
    };
    const double exact = run(dynamic_state{});
    const double e4 = std::abs(run(fixed_state<4>{}) - exact), e16 = std::abs(run(fixed_state<16>{}) - exact),
                 e64 = std::abs(run(fixed_state<64>{}) - exact);
    CHECK(e16 < 1e-3);  // measured <= 5.4e-4 over psi_in = 0.25 ... 8 (docs/performance.md)
    CHECK(e64 <= e16);
    CHECK(e16 <= e4);
  }
}

TEST_CASE("oblique impact: merge rule", "[impact]") {
  // impact_options::full_stack_merge reaches the engine: at capacity 16 force_relative gives another
  // ψ_out than least_bound, still close to the exact engine's (docs/history.md, "merging": it moves
  // ψ_out by up to 2.4e-3 on the benchmark's impact, least_bound by 5.4e-4).
  const steel_sphere s;
  for (const double psi : {0.5, 2.0}) {
    INFO("psi_in = " << psi);
    const auto run = [&]<class State>(State, merge_rule rule) {
      return oblique_impact<hertz_law, State>(s.law, s.friction, s.kappa, s.masses, s.at(psi), {2000, false, rule})
          .psi_out;
    };
    const double exact = run(dynamic_state{}, merge_rule::least_bound);
    const double least = run(fixed_state<16>{}, merge_rule::least_bound);
    const double relative = run(fixed_state<16>{}, merge_rule::force_relative);
    CHECK(least == oblique_impact<hertz_law, fixed_state<16>>(s.law, s.friction, s.kappa, s.masses, s.at(psi)).psi_out);
    CHECK(relative != least);
    CHECK(std::abs(relative - exact) < 3e-3);
    CHECK(run(dynamic_state{}, merge_rule::force_relative) == exact);  // the exact memory never merges
  }
}

TEST_CASE("oblique impact: bad input", "[impact][bad-input]") {
  // oblique impact: bad input names the parameter
  const steel_sphere s;
  CHECK_THROWS_WITH(impact_masses::body_on_base(-1, 0.4), Catch::Matchers::Contains("mass = -1"));
  CHECK_THROWS_WITH(impact_masses::equal_bodies(1, 0), Catch::Matchers::Contains("gyration ratio"));
  CHECK_THROWS_WITH(oblique_impact(s.law, 0.0, s.kappa, s.masses, s.at(1)), Catch::Matchers::Contains("friction f"));
  CHECK_THROWS_WITH(oblique_impact(s.law, s.friction, s.kappa, s.masses, {-1, 0}), Catch::Matchers::Contains("normal velocity = -1"));
  CHECK_THROWS_WITH(oblique_impact(s.law, s.friction, s.kappa, s.masses, {1, std::nan("")}),
                    Catch::Matchers::Contains("tangential velocity = nan"));
  CHECK_THROWS_WITH(oblique_impact(s.law, s.friction, s.kappa, s.masses, s.at(1), {5}), Catch::Matchers::Contains("steps = 5"));
  CHECK_THROWS_WITH(oblique_impact(s.law, s.friction, s.kappa, s.masses, s.at(1), {20'000'000}),
                    Catch::Matchers::Contains("steps = 20000000"));
}
