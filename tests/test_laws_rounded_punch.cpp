// SPDX-License-Identifier: MIT
// Axisymmetric rounded flat punch (Ciavarella 1999; docs/closed_forms.md §2b): spot values, limits, independent checks.
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <elfric/laws/hertz.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/power_law.hpp>
#include <elfric/laws/rounded_punch.hpp>

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
// The "original" form of docs/closed_forms.md §2b, independent of the compact one the law uses;
// well conditioned for a/b − 1 >= 0.1 (its cancellation is at a → b).
double original_force(double e, double b, double r, double a) {
  return e / (3 * r) * ((4 * a * a - b * b) * std::sqrt(a * a - b * b) - 3 * a * a * b * std::acos(b / a));
}
double original_depth(double b, double r, double a) {
  return a / r * (std::sqrt(a * a - b * b) - b * std::acos(b / a));
}
double force_from_pressure(const rounded_punch_law& law, double zeta) {
  const double a = law.contact_radius(zeta), b = law.flat_radius();
  auto f = [&](double r) { return 2 * std::numbers::pi * r * law.pressure(r, zeta); };
  // split at r = b, where the slope of p is log-singular; tanh–sinh absorbs the end
  // behaviours (√ at r = a, r ln r at r = b) with few pressure evaluations (each is itself
  // a quadrature); 8 refinement levels bound the cost
  static boost::math::quadrature::tanh_sinh<double> rule(8);
  if (b == 0) return rule.integrate(f, 0.0, a, 1e-14);
  return rule.integrate(f, 0.0, b, 1e-14) + rule.integrate(f, b, a, 1e-14);
}
}  // namespace

// The compact form and the original form are algebraically equal; at a/b >= 1.1 the
// original loses at most a few digits to cancellation, so 1e-12.
TEST_CASE("rounded punch: original closed forms", "[rounded-punch]") {
  // rounded punch: F(a), zeta(a) match the original closed forms
  const rounded_punch_law law(2.0, 1.0, 10.0);
  for (double a : {1.1, 1.5, 2.0, 5.0}) {
    INFO("a = " << a);
    CHECK_THAT(law.approach_at_radius(a), WithinRel(original_depth(1.0, 10.0, a), 1e-12));
    CHECK_THAT(law.force_at_radius(a), WithinRel(original_force(2.0, 1.0, 10.0, a), 1e-12));
    const double zeta = law.approach_at_radius(a);
    CHECK_THAT(law.contact_radius(zeta), WithinRel(a, 1e-14));
    CHECK_THAT(law.force(zeta), WithinRel(original_force(2.0, 1.0, 10.0, a), 1e-12));
  }
}

// Spot value, by hand from §2b with b = 1, R = 10, a = 2, E* = 2: θ = π/3,
// ζ = (4/10)(√3/2 − (π/3)/2) = 0.13697... and F = 2[2ζ + 3^{3/2}/30].
TEST_CASE("rounded punch: spot value at a = 2b", "[rounded-punch]") {
  const rounded_punch_law law(2.0, 1.0, 10.0);
  const double zeta = 0.4 * (std::sqrt(3.0) / 2 - std::numbers::pi / 6);
  CHECK_THAT(law.approach_at_radius(2.0), WithinRel(zeta, 1e-15));
  CHECK_THAT(law.force(zeta), WithinRel(2 * (2 * zeta + std::pow(3.0, 1.5) / 30), 1e-14));
  CHECK_THAT(law.stiffness(zeta), WithinRel(8.0, 1e-14));
}

TEST_CASE("rounded punch: force integral", "[rounded-punch]") {
  // rounded punch: force is the integral of the pressure
  // tanh–sinh split at r = b converges to ~1e-15; the pressure's own Gauss–Kronrod error
  // is below 1e-14 (measured: worst 5e-15 here), so 1e-13.
  for (const auto& law : {rounded_punch_law(1.0, 1.0, 10.0), rounded_punch_law(666.7, 5.0, 80.0)}) {
    for (double zeta : {1e-3, 0.05, 0.5}) {
      INFO("b = " << law.flat_radius() << ", zeta = " << zeta);
      CHECK_THAT(force_from_pressure(law, zeta), WithinRel(law.force(zeta), 1e-13));
    }
  }
}

// Central difference, h = 1e-5 ζ: truncation (h/ζ)²·F'''ζ²/(6F') ≲ 1e-10, rounding 1e-11.
TEST_CASE("rounded punch: stiffness", "[rounded-punch]") {
  // rounded punch: stiffness is dF/dzeta = 2E*a
  const rounded_punch_law law(1.0, 1.0, 10.0);
  for (double zeta : {1e-4, 0.01, 0.3, 3.0}) {
    const double h = 1e-5 * zeta;
    const double fd = (law.force(zeta + h) - law.force(zeta - h)) / (2 * h);
    CHECK_THAT(law.stiffness(zeta), WithinRel(fd, 1e-9));
  }
}

TEST_CASE("rounded punch: b -> 0 is Hertz", "[rounded-punch][limits]") {
  const hertz_law hertz(3.0, 2.0);
  const rounded_punch_law exact(3.0, 0.0, 2.0), near(3.0, 1e-9, 2.0);
  for (double zeta : {1e-4, 0.1, 1.0}) {
    CHECK_THAT(exact.force(zeta), WithinRel(hertz.force(zeta), 1e-15));
    CHECK_THAT(exact.contact_radius(zeta), WithinRel(hertz.contact_radius(zeta), 1e-15));
    // b/a ~ 1e-9/√(Rζ): F changes by O(b/a) relative
    CHECK_THAT(near.force(zeta), WithinRel(hertz.force(zeta), 1e-6));
    const double a = hertz.contact_radius(zeta);
    for (double rho : {0.0, 0.3, 0.9}) CHECK_THAT(exact.pressure(rho * a, zeta), WithinRel(hertz.pressure(rho * a, zeta), 1e-13));
  }
}

// At fixed force the corner radius R → 0 leaves the flat punch of radius b:
// F = 2E*bζ, p = F/(2πb√(b² − r²)). The corrections are O(√(R ζ)/b) relative.
TEST_CASE("rounded punch: R -> 0 is the flat punch", "[rounded-punch][limits]") {
  const flat_punch_law flat(1.0, 1.0);
  const double force = 1e-3;
  for (double r : {1e-2, 1e-4, 1e-6}) {
    const rounded_punch_law law(1.0, 1.0, r);
    const double zeta = law.approach(force);
    INFO("R = " << r);
    CHECK_THAT(zeta, WithinRel(flat.approach(force), 10 * std::sqrt(r * zeta) + 1e-12));
    CHECK_THAT(law.pressure(0.5, zeta), WithinRel(flat.pressure(0.5, flat.approach(force)), 20 * std::sqrt(std::sqrt(r * zeta))));
  }
}

// a → b: θ³ series. With a/b − 1 = 1e-9, θ = √(2e-9): ζ = a²θ³/(3R)(1 − θ²/10 + …) and
// F = 2E*bζ(1 + O(θ²)); both checked against the leading terms to the size of the next one.
TEST_CASE("rounded punch: a -> b series", "[rounded-punch][limits]") {
  // rounded punch: a -> b stays accurate (series)
  const double b = 1.0, r = 10.0, e = 1.0;
  const rounded_punch_law law(e, b, r);
  for (double eps : {1e-3, 1e-6, 1e-9, 1e-12}) {
    const double a = b * (1 + eps);
    const double th = std::atan2(std::sqrt((a - b) * (a + b)), b);
    const double zeta_series = a * a * std::pow(th, 3) / (3 * r) * (1 - th * th / 10 + std::pow(th, 4) / 280);
    INFO("a/b - 1 = " << eps);
    CHECK_THAT(law.approach_at_radius(a), WithinRel(zeta_series, std::pow(th, 6) + 1e-15));
    const double zeta = law.approach_at_radius(a);
    CHECK_THAT(law.contact_radius(zeta) - b, WithinRel(a - b, 1e-10));
    CHECK_THAT(law.force(zeta), WithinRel(2 * e * b * zeta, 2 * th * th));
  }
  // contact starts at a = b with slope 2E*b
  CHECK_THAT(law.contact_radius(1e-30), WithinRel(b, 1e-15));
  CHECK_THAT(law.stiffness(1e-30), WithinRel(2 * e * b, 1e-15));
}

// Without cancellation: the difference against an adaptive Gauss–Kronrod integral of the
// stiffness (an independent path) for (ζ1 − ζ2)/ζ1 down to 1e-12.
TEST_CASE("rounded punch: force_difference", "[rounded-punch]") {
  // rounded punch: force_difference against integral of the stiffness
  const rounded_punch_law law(1.0, 1.0, 10.0);
  for (double z1 : {1e-5, 0.02, 1.0}) {
    for (double rel : {0.5, 1e-3, 1e-8, 1e-12}) {
      const double z2 = z1 * (1 - rel);
      const double ref = boost::math::quadrature::gauss_kronrod<double, 15>::integrate(
          [&](double s) { return law.stiffness(s); }, z2, z1, 4, 1e-15);  // shallow: no rounding build-up
      INFO("z1 = " << z1 << ", rel = " << rel);
      CHECK_THAT(law.force_difference(z1, z2), WithinRel(ref, 1e-14));
      // ∂p/∂ζ = E*/(π√(a² − r²)) (the flat-punch increment, MDR): for small steps the
      // difference is that times Δζ to O(Δζ/ζ); for large ones the plain difference.
      const double a1 = law.contact_radius(z1), r0 = 0.3;
      const double dp = law.pressure_difference(r0, z1, z2);
      if (rel <= 1e-3)
        CHECK_THAT(dp, WithinRel((z1 - z2) / (std::numbers::pi * std::sqrt(a1 * a1 - r0 * r0)), 2 * rel + 1e-9));
      else
        CHECK_THAT(dp, WithinRel(law.pressure(r0, z1) - law.pressure(r0, z2), 1e-12));
    }
  }
}

TEST_CASE("rounded punch: bad parameters", "[rounded-punch][bad-input]") {
  CHECK_THROWS_MATCHES(rounded_punch_law(1.0, -1.0, 1.0), invalid_parameter,
                       Catch::Matchers::Message("rounded-punch: flat radius b = -1, but must be finite and >= 0"));
  CHECK_THROWS_MATCHES(rounded_punch_law(1.0, 1.0, 0.0), invalid_parameter,
                       Catch::Matchers::Message("rounded-punch: corner radius R = 0, but must be finite and > 0"));
}
