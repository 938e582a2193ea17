// SPDX-License-Identifier: MIT
// Hertz line contact (Johnson 1985 ch. 4; docs/closed_forms.md §3b) and the reference-depth wrapper (laws/reference_depth.hpp).
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <elfric/laws/cylinder.hpp>
#include <elfric/laws/half_plane.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/reference_depth.hpp>
#include <elfric/laws/rounded_punch_2d.hpp>

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
using gk = boost::math::quadrature::gauss_kronrod<double, 31>;

/// One body's approach of x = 0 relative to the axis point at depth d, by integrating the
/// Flamant strain of p along the axis in closed form per line load (derived independently):
/// K(s) = ((1 − ν²)/(πE))[ln(1 + d²/s²) − d²/((1 − ν)(s² + d²))].
template <class Law>
double flamant_approach(const Law& law, double a, double d, double e, double nu) {
  auto f = [&](double s) {
    // ln(1 + d²/s²) written so that s → 0 (tanh–sinh's abscissae) stays finite
    const double k = (1 - nu * nu) / (std::numbers::pi * e) *
                     (2 * std::log(d / s) + std::log1p(s * s / (d * d)) - d * d / ((1 - nu) * (s * s + d * d)));
    return 2 * law.pressure(s, a) * k;
  };
  boost::math::quadrature::tanh_sinh<double> rule;
  return rule.integrate(f, 0.0, a / 2, 1e-14) + rule.integrate(f, a / 2, a, 1e-14);
}
}  // namespace

// Johnson 1985 §4.3 (line contact): a² = 4PR/(πE*), p0 = 2P/(πa) = √(PE*/(πR)).
TEST_CASE("cylinder: spot values", "[cylinder]") {
  const double e = 2.1e11 / (2 * (1 - 0.09)), r = 0.02, load = 1e5;  // steel on steel, 100 kN/m
  const cylinder_law law(e, r);
  const double a = law.approach(load);
  CHECK_THAT(a * a, WithinRel(4 * load * r / (std::numbers::pi * e), 1e-15));
  CHECK_THAT(law.pressure(0.0, a), WithinRel(std::sqrt(load * e / (std::numbers::pi * r)), 1e-15));
  CHECK_THAT(law.pressure(0.0, a), WithinRel(2 * load / (std::numbers::pi * a), 1e-15));
  CHECK_THAT(law.force(a), WithinRel(load, 1e-15));
  // tanh–sinh absorbs the √ edge: 1e-14
  boost::math::quadrature::tanh_sinh<double> rule;
  const double q = rule.integrate([&](double x) { return 2 * law.pressure(x, a); }, 0.0, a, 1e-15);
  CHECK_THAT(q, WithinRel(load, 1e-14));
}

// docs/closed_forms.md §3b (checked there against a Flamant superposition to 1e-10): our closed
// form (summed over both bodies) against the independent axis-strain integral of p.
TEST_CASE("cylinder at subnormal forces", "[cylinder][extremes]") {
  // F = (πE*/4R)a² where F is subnormal but a² alone would be too (a = 3e-162: a² is two
  // multiples of the smallest double): the coefficient must multiply first. Reference in long
  // double (15-bit exponent: a² is normal there). Found by the checked-build fuzz (issue 18).
  const cylinder_law law(1.1e11, 0.01);
  const long double coef = std::numbers::pi_v<long double> * 1.1e11L / (4 * 0.01L);
  for (double a : {3.1434555694052576e-162, 1e-158, 7e-160}) {
    const double width = 0.3 * a, lower = a - width;
    const double force = static_cast<double>(coef * a * a);
    const double drop = static_cast<double>(coef * ((long double)a - lower) * ((long double)a + lower));
    INFO("a = " << a);
    // rounded once to a subnormal: within one spacing of the smallest double (4.9e-324) and 1e-15 relative
    CHECK(std::abs(law.force(a) - force) <= 1e-15 * force + 5e-324);
    CHECK(std::abs(force_drop(law, a, width) - drop) <= 1e-15 * drop + 5e-324);
  }
}

TEST_CASE("cylinder: Flamant axis integral", "[cylinder][reference-depth]") {
  // cylinder: reference approach equals the Flamant axis integral
  const double e1 = 2.0, nu1 = 0.3, e2 = 0.7, nu2 = 0.45;
  const double inv_e = (1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2;
  const double chi = nu1 * (1 + nu1) / e1 + nu2 * (1 + nu2) / e2;
  const cylinder_law law(1 / inv_e, 3.0);
  for (double a : {0.01, 0.3, 1.0}) {
    for (double d : {0.5 * a, 10 * a, 1000 * a}) {
      const double ref = flamant_approach(law, a, d, e1, nu1) + flamant_approach(law, a, d, e2, nu2);
      INFO("a = " << a << ", d/a = " << d / a);
      CHECK_THAT(law.reference_approach(a, d, chi), WithinRel(ref, 1e-10));
    }
  }
  // asymptote d ≫ a: (2P(1 − ν²)/(πE))[ln(2d/a) − ν/(2(1 − ν))] per body
  const double a = 0.1, d = 1e6;
  const double asym = 2 * law.force(a) / std::numbers::pi *
                      ((1 - nu1 * nu1) / e1 * (std::log(2 * d / a) - nu1 / (2 * (1 - nu1))) +
                       (1 - nu2 * nu2) / e2 * (std::log(2 * d / a) - nu2 / (2 * (1 - nu2))));
  CHECK_THAT(law.reference_approach(a, d, chi), WithinRel(asym, 1e-12));
}

// The generic path of with_reference_depth (ζ = ∫P'δ₁, composite Gauss) on the cylinder
// written as a half-plane table (h' = x/R, exact) must reproduce the cylinder's closed form.
TEST_CASE("reference depth: cylinder closed form", "[reference-depth]") {
  // reference depth: generic integral reproduces the cylinder closed form
  const double chi = 0.25;
  const with_reference_depth<cylinder_law> exact(cylinder_law(1.0, 2.0), 50.0, chi);
  const with_reference_depth<half_plane_law> generic(
      half_plane_law(1.0, piecewise_linear_slope({0.0, 1.0}, {0.0, 0.5})), 50.0, chi);
  for (double a : {1e-3, 0.1, 1.0, 5.0}) {
    INFO("a = " << a);
    CHECK_THAT(generic.approach_at_half_width(a), WithinRel(exact.approach_at_half_width(a), 1e-13));
  }
  for (double zeta : {1e-4, 0.01, 0.5}) {
    CHECK_THAT(generic.force(zeta), WithinRel(exact.force(zeta), 1e-12));
    // stiffness dF/dζ = 1/δ₁(a) against a central difference (h = 1e-5 ζ, truncation ~1e-10)
    const double h = 1e-5 * zeta;
    CHECK_THAT(exact.stiffness(zeta), WithinRel((exact.force(zeta + h) - exact.force(zeta - h)) / (2 * h), 1e-8));
    CHECK_THAT(approach(exact, exact.force(zeta)), WithinRel(zeta, 1e-14));
  }
}

// Rounded punch 2D with a depth: ζ(a) against the Flamant axis integral of its pressure.
TEST_CASE("reference depth: rounded punch 2d", "[reference-depth]") {
  // reference depth: rounded punch 2d against the Flamant axis integral
  const double e = 1.0, nu = 0.3;
  const double inv_e = 2 * (1 - nu * nu) / e, chi = 2 * nu * (1 + nu) / e;
  const rounded_punch_2d_law punch(1 / inv_e, 1.0, 10.0);
  const with_reference_depth<rounded_punch_2d_law> law(punch, 20.0, chi);
  for (double a : {1.01, 1.5, 3.0}) {
    const double ref = 2 * flamant_approach(punch, a, 20.0, e, nu);
    INFO("a = " << a);
    CHECK_THAT(law.approach_at_half_width(a), WithinRel(ref, 1e-9));
  }
  // contact starts at a = b with the finite slope 1/δ₁(b)
  CHECK_THAT(law.contact_radius(1e-14), WithinRel(1.0, 1e-6));
  CHECK_THAT(law.stiffness(1e-14), WithinRel(1 / law.flat_compliance(1.0), 1e-6));
}

TEST_CASE("cylinder and reference depth: bad input", "[cylinder][bad-input]") {
  // cylinder and reference depth: bad parameters
  CHECK_THROWS_MATCHES(cylinder_law(1.0, -1.0), invalid_parameter,
                       Catch::Matchers::Message("cylinder: radius R = -1, but must be finite and > 0"));
  CHECK_THROWS_MATCHES(with_reference_depth<cylinder_law>(cylinder_law(1.0, 1.0), 0.0, 0.1), invalid_parameter,
                       Catch::Matchers::Message("cylinder: reference depth d = 0, but must be finite and > 0"));
  CHECK_THROWS_AS(with_reference_depth<cylinder_law>(cylinder_law(1.0, 1.0), 1.0, 5.0), invalid_parameter);
}
