// SPDX-License-Identifier: MIT
// Plane-strain rounded flat punch (Ciavarella, Hills & Monno 1998; docs/closed_forms.md §2a): spot values, limits, checks.
#include <algorithm>
#include <cmath>
#include <numbers>

#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>

#include <elfric/laws/cylinder.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/rounded_punch_2d.hpp>

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
using gk = boost::math::quadrature::gauss_kronrod<double, 31>;
double force_from_pressure(const rounded_punch_2d_law& law, double a) {
  const double b = law.flat_half_width();
  auto f = [&](double x) { return 2 * law.pressure(x, a); };
  // √ at x = a, (x − b) ln|x − b| at x = b: end behaviours of tanh–sinh pieces split at b
  static boost::math::quadrature::tanh_sinh<double> rule(10);
  if (b == 0) return rule.integrate(f, 0.0, a, 1e-14);
  return rule.integrate(f, 0.0, b, 1e-14) + rule.integrate(f, b, a, 1e-14);
}
/// The exact increment form p = (1/π)∫_{max(x,b)}^{a} P'(t)/√(t² − x²) dt, by GK in t = x + w²
/// (independent of the factored closed form).
double pressure_by_increments(const rounded_punch_2d_law& law, double x, double a) {
  const double lo = std::max(x, law.flat_half_width());
  const double gap = lo - x;  // 0 on the rounded part, b − x in the flat
  auto f = [&](double w) {
    const double t = lo + w * w;
    return 2 * w * law.stiffness(t) / std::sqrt((gap + w * w) * (t + x));
  };
  // on [0, 1] (w = top·v): Boost 1.74 compares the unscaled [−1, 1] error estimate with
  // tol × the scaled integral, so a short range would exhaust the depth
  const double top = std::sqrt(a - lo);
  return top * gk::integrate([&](double v) { return f(top * v); }, 0.0, 1.0, 15, 1e-15) / std::numbers::pi;
}
}  // namespace

// Spot value by hand, b = 1, R = 10, E* = 2, a = 2: ψ = π/3, 2ψ − sin 2ψ = 2π/3 − √3/2,
// P = (2·4/40)(2π/3 − √3/2), dP/da = 2·2·(π/3)/10.
TEST_CASE("rounded punch 2d: spot value at a = 2b", "[rounded-punch-2d]") {
  const rounded_punch_2d_law law(2.0, 1.0, 10.0);
  CHECK_THAT(law.force(2.0), WithinRel(0.2 * (2 * std::numbers::pi / 3 - std::sqrt(3.0) / 2), 1e-15));
  CHECK_THAT(law.stiffness(2.0), WithinRel(0.4 * std::numbers::pi / 3, 1e-15));
  CHECK(law.force(1.0) == 0.0);
  CHECK(law.force(0.5) == 0.0);
  CHECK(law.pressure(0.2, 1.0) == 0.0);
}

// Bounded pressure, tanh–sinh split at x = b: 1e-13 (measured <= 2e-15 for a/b >= 1.15).
TEST_CASE("rounded punch 2d: force integral", "[rounded-punch-2d]") {
  // rounded punch 2d: force is the integral of the pressure
  for (const auto& law : {rounded_punch_2d_law(1.0, 1.0, 10.0), rounded_punch_2d_law(666.7, 5.0, 80.0)}) {
    const double b = law.flat_half_width();
    for (double a : {b * 1.001, b * 1.01, b * 1.08, b * 1.3, 2 * b, 10 * b}) {
      INFO("b = " << b << ", a/b = " << a / b);
      CHECK_THAT(force_from_pressure(law, a), WithinRel(law.force(a), 1e-13));
    }
  }
}

// The factored closed form against the increment integral, in the flat, at the corner,
// on the rounded part and near the edge; 1e-12 relative to p(0) (the log-singular slope at
// x = b limits the reference quadrature, not the closed form).
TEST_CASE("rounded punch 2d: factored form", "[rounded-punch-2d]") {
  // rounded punch 2d: factored form equals the increment integral
  const rounded_punch_2d_law law(1.0, 1.0, 10.0);
  for (double a : {1.2, 1.5, 3.0, 20.0}) {
    const double p0 = law.pressure(0.0, a);
    for (double rho : {0.0, 0.3, 1.0 / a, 0.999 / a, 1.001 / a, 0.5 * (1 + 1 / a), 0.99, 0.999999}) {
      const double x = rho * a;
      const double ref = pressure_by_increments(law, x, a);
      INFO("a = " << a << ", x = " << x << ", difference/p(0) = " << (law.pressure(x, a) - ref) / p0);
      CHECK_THAT(law.pressure(x, a), WithinAbs(ref, 1e-12 * p0));
    }
  }
}

// The singular integral equation (1/π) PV∫ p(s)/(x − s) ds = (E*/2) h'(x), by singularity
// subtraction: ∫ (p(s) − p(x))/(x − s) ds + p(x) ln((a + x)/(a − x)); split at ±b and x.
TEST_CASE("rounded punch 2d: singular equation", "[rounded-punch-2d]") {
  // rounded punch 2d: pressure satisfies the singular integral equation
  const double e = 1.0, b = 1.0, r = 10.0, a = 1.5;
  const rounded_punch_2d_law law(e, b, r);
  for (double x : {0.0, 0.4, 0.9, 1.2, 1.4}) {
    const double px = law.pressure(x, a);
    auto f = [&](double s) { return s == x ? 0.0 : (law.pressure(s, a) - px) / (x - s); };
    double integral = 0;
    double cuts[] = {-a, -b, x, b, a};
    std::sort(std::begin(cuts), std::end(cuts));
    for (int i = 0; i < 4; ++i)
      if (cuts[i + 1] > cuts[i]) integral += gk::integrate(f, cuts[i], cuts[i + 1], 8, 1e-13);
    integral += px * std::log((a + x) / (a - x));
    const double slope = x > b ? (x - b) / r : 0.0;
    INFO("x = " << x);
    // scale: E* h'(a)/2 = 0.025; the quadrature of the log-kinked quotient reaches ~1e-12
    CHECK_THAT(integral / std::numbers::pi, WithinAbs(e / 2 * slope, 1e-11));
  }
}

// Central difference h = 1e-6 a on P ∝ smooth in a away from b: 1e-9.
TEST_CASE("rounded punch 2d: stiffness is dP/da", "[rounded-punch-2d]") {
  const rounded_punch_2d_law law(1.0, 1.0, 10.0);
  for (double a : {1.05, 1.5, 4.0}) {
    const double h = 1e-6 * a;
    CHECK_THAT(law.stiffness(a), WithinRel((law.force(a + h) - law.force(a - h)) / (2 * h), 1e-8));
  }
}

TEST_CASE("rounded punch 2d: b -> 0 is the cylinder", "[rounded-punch-2d][limits]") {
  const cylinder_law cyl(2.0, 3.0);
  const rounded_punch_2d_law exact(2.0, 0.0, 3.0), near(2.0, 1e-10, 3.0);
  for (double a : {1e-3, 0.5, 2.0}) {
    CHECK_THAT(exact.force(a), WithinRel(cyl.force(a), 1e-15));
    CHECK_THAT(exact.stiffness(a), WithinRel(cyl.stiffness(a), 1e-15));
    CHECK_THAT(near.force(a), WithinRel(cyl.force(a), 1e-6));  // O(b/a)
    for (double rho : {0.0, 0.5, 0.95}) {
      CHECK_THAT(exact.pressure(rho * a, a), WithinRel(cyl.pressure(rho * a, a), 1e-15));
      CHECK_THAT(near.pressure(rho * a, a), WithinRel(cyl.pressure(rho * a, a), 1e-5));  // O((b/a) ln(a/b))
    }
  }
}

// At fixed P, R → 0: p → P/(π√(b² − x²)) in the flat, with corrections O(√(R·(a − b)))…;
// docs/closed_forms.md reports 3e-5 at R = 1e-6 (b = 1, P such that a − b ~ R).
TEST_CASE("rounded punch 2d: R -> 0 is flat punch", "[rounded-punch-2d][limits]") {
  // rounded punch 2d: R -> 0 at fixed P is the flat punch
  const double load = 1e-3, b = 1.0;
  double previous = 1.0;
  for (double r : {1e-2, 1e-4, 1e-6}) {
    const rounded_punch_2d_law law(1.0, b, r);
    const double a = law.approach(load);
    double worst = 0;
    for (double x : {0.0, 0.3, 0.6}) {
      const double flat = load / (std::numbers::pi * std::sqrt(b * b - x * x));
      worst = std::max(worst, std::abs(law.pressure(x, a) / flat - 1));
    }
    INFO("R = " << r << ", worst relative deviation " << worst);
    CHECK(worst < previous);  // converges
    previous = worst;
  }
  CHECK(previous < 1e-3);
}

// a → b: P = (E*a²/(4R))(2ψ − sin 2ψ) with 2ψ − sin 2ψ = (2ψ)³/6 (1 − (2ψ)²/20 + …): the
// series keeps full precision where the direct form would have lost everything.
TEST_CASE("rounded punch 2d: a -> b series", "[rounded-punch-2d][limits]") {
  // rounded punch 2d: a -> b stays accurate (series)
  const double e = 1.0, b = 1.0, r = 10.0;
  const rounded_punch_2d_law law(e, b, r);
  for (double eps : {1e-4, 1e-8, 1e-12}) {
    const double a = b * (1 + eps);
    const double psi = std::atan2(std::sqrt((a - b) * (a + b)), b);
    const double x = 2 * psi;
    const double series = e * a * a / (4 * r) * std::pow(x, 3) / 6 * (1 - x * x / 20 + std::pow(x, 4) / 840);
    INFO("a/b - 1 = " << eps);
    CHECK_THAT(law.force(a), WithinRel(series, std::pow(x, 6) / 1e4 + 1e-15));
    CHECK_THAT(law.approach(law.force(a)) - b, WithinRel(a - b, 1e-9));
  }
}

TEST_CASE("rounded punch 2d: no cancellation", "[rounded-punch-2d]") {
  // rounded punch 2d: force and pressure differences without cancellation
  const rounded_punch_2d_law law(1.0, 1.0, 10.0);
  for (double a1 : {1.001, 1.3, 5.0}) {
    for (double rel : {0.3, 1e-4, 1e-9, 1e-13}) {
      const double a2 = std::max(1.0, a1 * (1 - rel));
      // reference: from the corner in w = √(t − b) (smooth); a narrow range in t itself
      // (exact limits); shallow adaptivity (deep bisection only adds rounding)
      const double ref =
          a2 == 1.0 ? gk::integrate([&](double w) { return 2 * w * law.stiffness(1.0 + w * w); }, 0.0, std::sqrt(a1 - 1.0), 4, 1e-15)
                    : gk::integrate([&](double t) { return law.stiffness(t); }, a2, a1, 4, 1e-15);
      INFO("a1 = " << a1 << ", rel = " << rel);
      CHECK_THAT(law.force_difference(a1, a2), WithinRel(ref, 1e-14));
      const double x = 0.5;
      const double dp = law.pressure_difference(x, a1, a2);
      CHECK(dp >= 0);
      if (rel >= 1e-4) CHECK_THAT(dp, WithinRel(law.pressure(x, a1) - law.pressure(x, a2), 1e-8));
    }
  }
}

// ∫_b^a P da' in closed form (a' = b sec ψ, ∫ by parts with ∫sec³):
// (E*/(6R))[ψa³ − 2abs + b³ asinh(s/b)], s = √(a² − b²) (b = 0: πE*a³/(12R), the cylinder's).
// Its leading terms cancel to O(ψ⁵) against O(ψ): ~ε/ψ⁴ relative, <= 2e-15 at a >= 1.15b,
// hence 1e-13. The kink of P at a = b (P ~ (a − b)^{3/2}) is the reason for a closed form:
// an unsplit quadrature over [0, a] is off by 2.4e-11 at a = 1.15b (measured).
TEST_CASE("rounded punch 2d: force_integral", "[rounded-punch-2d]") {
  // rounded punch 2d: force_integral is the closed-form integral of P
  for (const auto& law : {rounded_punch_2d_law(1.0, 1.0, 10.0), rounded_punch_2d_law(666.7, 5.0, 80.0)}) {
    const double b = law.flat_half_width(), e = law.effective_modulus(), r = law.corner_radius();
    for (double a : {1.15 * b, 1.5 * b, 3 * b, 10 * b}) {
      const double s = std::sqrt((a - b) * (a + b)), psi = std::atan2(s, b);
      const double closed = e / (6 * r) * (psi * a * a * a - 2 * a * s * b + b * b * b * std::asinh(s / b));
      INFO("b = " << b << ", a/b = " << a / b);
      CHECK_THAT(force_integral(law, a), WithinRel(closed, 1e-13));
    }
  }
}

TEST_CASE("rounded punch 2d: bad parameters", "[rounded-punch-2d][bad-input]") {
  CHECK_THROWS_MATCHES(rounded_punch_2d_law(1.0, -2.0, 1.0), invalid_parameter,
                       Catch::Matchers::Message("rounded-punch-2d: flat half-width b = -2, but must be finite and >= 0"));
  CHECK_THROWS_AS(rounded_punch_2d_law(0.0, 1.0, 1.0), invalid_parameter);
}
