// SPDX-License-Identifier: MIT
// The engine against the Mindlin–Deresiewicz closed forms for Hertz (docs/closed_forms.md §7) and the paper's eqs. (17)–(21).
#include <cmath>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// Steel on steel, R = 10 mm (SI units).
const contact_pair steel = contact_pair::equal(material(210e9, 0.3));
const hertz_law sphere(steel.effective_modulus(), 0.01);
const double kappa = steel.compliance_ratio();
const double f = 0.3;
const double zeta = 1e-6;

// Mindlin 1949 in the forms of docs/closed_forms.md §7 (X = 1/G*, a, P of the Hertz contact).
double mindlin_xi(double q_over_fp) {  // loading 0 → Q
  return f * kappa * zeta * -std::expm1(2.0 / 3.0 * std::log1p(-q_over_fp));
}
// 1 − (1−q)^{5/3} − (5q/6)(1 + (1−q)^{2/3}) = 5q³/162 + …: summed as its binomial series for
// small q, where the closed form cancels to (q³)/eps.
double energy_bracket(double q) {
  if (q > 0.1) return 1 - std::pow(1 - q, 5.0 / 3.0) - 5 * q / 6 * (1 + std::pow(1 - q, 2.0 / 3.0));
  double sum = 0, c53 = 1, c23 = 1, qk = 1;  // c_α = C(α, k)(−1)^k, running
  for (int k = 1; k <= 40; ++k) {
    const double c23_prev = c23;
    c53 *= -(5.0 / 3.0 - (k - 1)) / k;
    c23 *= -(2.0 / 3.0 - (k - 1)) / k;
    qk *= q;
    sum += qk * (-c53 - 5.0 / 6.0 * c23_prev - (k == 1 ? 5.0 / 6.0 : 0.0));
  }
  return sum;
}
double mindlin_energy(double q) {  // one cycle ±Q*, q = Q*/(fP)
  const double p = sphere.force(zeta), a = sphere.contact_radius(zeta);
  const double x = 1 / steel.effective_shear_modulus();
  return 9 * f * f * p * p * x / (10 * a) * energy_bracket(q);
}
}  // namespace

TEST_CASE("Mindlin loading and inverse", "[history][mindlin]") {
  // Mindlin loading: Q(xi), stick radius, inverse xi(Q)
  const tangential_law engine(sphere, f, kappa);
  const double fp = f * sphere.force(zeta);
  for (double q : {1e-6, 0.01, 0.2, 0.5, 0.9, 0.999}) {
    dynamic_state st;
    engine.step_normal(st, zeta);
    const auto r = engine.step_tangential(st, mindlin_xi(q));
    CHECK(r.regime == step_regime::partial_slip);
    // Mindlin's ξ(Q) inverted by the engine: 1e-12 relative however small q (the front's
    // depth is kept exactly, not as a difference of levels).
    CHECK_THAT(st.tangential_force / fp, WithinRel(q, 1e-12));
    const auto slip = engine.slip(st);
    CHECK_THAT(slip.stick_radius / slip.contact_radius, WithinRel(std::cbrt(1 - q), 1e-10));
  }
}

TEST_CASE("Mindlin unloading and reloading branches", "[history][mindlin]") {
  const tangential_law engine(sphere, f, kappa);
  const double fp = f * sphere.force(zeta);
  const double q_star = 0.7, xi_star = mindlin_xi(q_star);
  dynamic_state st;
  engine.step_normal(st, zeta);
  engine.step_tangential(st, xi_star);
  for (double q : {0.6, 0.2, -0.3, -0.69}) {  // unloading Q* → Q: ξ = ξ* − 2 ξ_load((Q* − Q)/2)
    auto copy = st;
    engine.step_tangential(copy, xi_star - 2 * mindlin_xi((q_star - q) / 2));
    CHECK_THAT(copy.tangential_force / fp, WithinAbs(q, 1e-12));
  }
  engine.step_tangential(st, -xi_star);
  CHECK_THAT(st.tangential_force / fp, WithinRel(-q_star, 1e-10));
  for (double q : {-0.5, 0.0, 0.4, 0.69}) {  // reloading −Q* → Q: ξ = −ξ* + 2 ξ_load((Q* + Q)/2)
    auto copy = st;
    engine.step_tangential(copy, -xi_star + 2 * mindlin_xi((q_star + q) / 2));
    CHECK_THAT(copy.tangential_force / fp, WithinAbs(q, 1e-12));
  }
}

TEST_CASE("Mindlin cyclic energy", "[history][mindlin][energy]") {
  // Mindlin cyclic energy, and its small-amplitude limit
  CHECK_THAT(energy_bracket(0.1 - 1e-12), WithinRel(energy_bracket(0.1 + 1e-12), 1e-9));  // series = closed form
  const tangential_law engine(sphere, f, kappa);
  for (double q : {1e-3, 0.05, 0.3, 0.8, 0.99}) {
    dynamic_state st;
    engine.step_normal(st, zeta);
    engine.step_tangential(st, mindlin_xi(q));
    const double before = st.dissipation;
    engine.step_tangential(st, -mindlin_xi(q));
    engine.step_tangential(st, mindlin_xi(q));
    const double w = st.dissipation - before;
    INFO("q = " << q << " rel err " << std::abs(w / mindlin_energy(q) - 1));
    CHECK_THAT(w, WithinRel(mindlin_energy(q), 1e-10));  // measured <= 3.1e-11 (q = 0.05), 3.6e-12 at q = 1e-3
  }
  // W ≈ X Q*³/(36 a f P) for small q (docs/closed_forms.md §7): relative error O(q).
  const double q = 1e-4, p = sphere.force(zeta), a = sphere.contact_radius(zeta);
  const double q_force = q * f * p;
  dynamic_state st;
  engine.step_normal(st, zeta);
  engine.step_tangential(st, mindlin_xi(q));
  const double before = st.dissipation;
  engine.step_tangential(st, -mindlin_xi(q));
  engine.step_tangential(st, mindlin_xi(q));
  const double small = q_force * q_force * q_force / (36 * a * f * p * steel.effective_shear_modulus());
  CHECK_THAT(st.dissipation - before, WithinRel(small, 3 * q));
}

TEST_CASE("The paper's example", "[history][paper]") {
  // The paper's example: zeta* = 0.8 and eqs. (17)-(21)
  const hertz_law law(1.0, 1.0);  // scaled units
  const double f1 = 0.2, k1 = 1.5, z1 = 1.0;
  const tangential_law engine(law, f1, k1);
  dynamic_state st;
  engine.step_normal(st, z1);
  engine.step_tangential(st, 0.06);
  CHECK_THAT(engine.slip(st).stick_level, WithinRel(0.8, 1e-14));
  const double xi1 = 0.22;
  engine.step_tangential(st, xi1);
  CHECK_THAT(st.tangential_force, WithinRel(f1 * law.force(z1) - f1 * law.force(z1 - xi1 / (f1 * k1)), 1e-13));  // (18)
  for (double xi2 : {0.2, 0.1, 0.0, -0.1, -0.2}) {
    auto copy = st;
    engine.step_tangential(copy, xi2);
    const double eq21 = -f1 * law.force(z1) - f1 * law.force(z1 - xi1 / (f1 * k1)) +
                        2 * f1 * law.force(z1 + (xi2 - xi1) / (2 * f1 * k1));
    CHECK_THAT(copy.tangential_force, WithinAbs(eq21, 1e-14 * f1 * law.force(z1)));
    CHECK_THAT(engine.slip(copy).stick_level, WithinRel(z1 + (xi2 - xi1) / (2 * f1 * k1), 1e-13));  // (20)
  }
}

TEST_CASE("Mindlin-Deresiewicz varying normal load", "[history][mindlin][varying]") {
  // Mindlin-Deresiewicz varying normal load (docs/closed_forms.md section 7)
  const tangential_law engine(sphere, f, kappa);
  const double fp_scale = f * sphere.force(zeta);
  SECTION("Q and P raised together with dQ/dP = lambda < f: no slip, xi = kappa lambda zeta") {
    dynamic_state st;
    const double ratio = 0.2;
    engine.step_proportional(st, sphere.force(zeta), ratio);
    CHECK(engine.slip(st).direction == 0);
    CHECK_THAT(st.xi, WithinRel(kappa * ratio * zeta, 1e-10));
  }
  SECTION("from (zeta0, Q = 0), dxi/dzeta = s: stuck below f kappa, the monotonic state above") {
    for (double s : {0.5 * f * kappa, 2.0 * f * kappa}) {
      dynamic_state st;
      const double z0 = 0.5 * zeta;
      engine.step_normal(st, z0);
      engine.step(st, zeta, s * (zeta - z0));
      const double expected = s < f * kappa ? s / kappa * (sphere.force(zeta) - sphere.force(z0))
                                            : f * (sphere.force(zeta) - sphere.force(zeta - st.xi / (f * kappa)));
      CHECK_THAT(st.tangential_force, WithinAbs(expected, 1e-13 * fp_scale));
    }
  }
  SECTION("P raised at constant Q: no new slip and xi does not change") {
    dynamic_state st;
    const double p0 = sphere.force(zeta), q = 0.5 * f * p0;
    engine.step_force(st, p0, 0.0);  // P first, then Q: Mindlin's partial slip
    engine.step_force(st, p0, q);
    const double xi0 = st.xi;
    REQUIRE(engine.slip(st).direction == 1);
    const auto r = engine.step_force(st, 1.7 * p0, q);
    CHECK(r.regime == step_regime::stuck);
    CHECK(engine.slip(st).direction == 0);  // the old slip annulus is buried under stuck material
    CHECK_THAT(st.xi, WithinRel(xi0, 1e-12));
  }
  SECTION("P lowered at constant Q: xi follows the monotonic formula at the current P") {
    dynamic_state st;
    const double p0 = sphere.force(zeta), q = 0.3 * f * p0;
    engine.step_force(st, p0, 0.0);
    engine.step_force(st, p0, q);
    for (double factor : {0.9, 0.7, 0.5}) {
      engine.step_force(st, factor * p0, q);
      const double p = factor * p0;
      const double xi_monotonic = f * kappa * st.lambda * -std::expm1(2.0 / 3.0 * std::log1p(-q / (f * p)));
      CHECK_THAT(st.xi, WithinRel(xi_monotonic, 1e-10));
    }
  }
}
