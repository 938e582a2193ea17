// SPDX-License-Identifier: MIT
// Spot values of each law against its closed form, computed here independently, with the source of each formula.
#include <cmath>
#include <numbers>
#include <tuple>

#include <catch2/catch.hpp>
#include <boost/math/differentiation/autodiff.hpp>
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/gamma.hpp>

#include <elfric/laws/hertz.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/power_law.hpp>

#include "law_samples.hpp"

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;
using std::numbers::pi;

namespace {
// κₙ = √π Γ(n/2 + 1)/Γ(n/2 + 1/2) (docs/closed_forms.md §5), by full gamma functions.
double kappa_n(double n) { return std::sqrt(pi) * std::tgamma(n / 2 + 1) / std::tgamma(n / 2 + 0.5); }
}  // namespace

// Hertz 1882; Johnson 1985 §4.2; docs/closed_forms.md §1. Every operation here is exact to a
// few ulps, hence 1e-12 relative.
TEST_CASE("hertz: spot values", "[spot][hertz]") {
  // hertz: F = (4/3)E*sqrt(R) zeta^(3/2), a = sqrt(R zeta), k = 2E*a, p0 = 2E*a/(pi R)
  const double e_star = 1.153846153846e11, radius = 0.005;
  const hertz_law law(e_star, radius);
  for (double zeta : {1e-9, 1e-6, 4e-6, 1e-4}) {
    INFO("zeta = " << zeta);
    const double a = std::sqrt(radius * zeta);
    CHECK_THAT(law.force(zeta), WithinRel(4.0 / 3.0 * e_star * std::sqrt(radius) * std::pow(zeta, 1.5), 1e-12));
    CHECK_THAT(law.contact_radius(zeta), WithinRel(a, 1e-12));
    CHECK_THAT(law.stiffness(zeta), WithinRel(2 * e_star * a, 1e-12));
    CHECK_THAT(law.pressure(0.0, zeta), WithinRel(2 * e_star * a / (pi * radius), 1e-12));
    // p0 = 3F/(2πa²), the other form of the same peak pressure
    CHECK_THAT(law.pressure(0.0, zeta), WithinRel(3 * law.force(zeta) / (2 * pi * a * a), 1e-12));
    CHECK_THAT(law.pressure(0.6 * a, zeta), WithinRel(2 * e_star / (pi * radius) * a * 0.8, 1e-12));
    CHECK_THAT(force_integral(law, zeta), WithinRel(0.4 * zeta * law.force(zeta), 1e-12));
    CHECK_THAT(approach(law, law.force(zeta)), WithinRel(zeta, 1e-14));
  }
  // Johnson's inverse a = (3FR/(4E*))^{1/3}
  const double f = 250.0;
  CHECK_THAT(law.contact_radius(approach(law, f)), WithinRel(std::cbrt(3 * f * radius / (4 * e_star)), 1e-12));
}

// Sneddon 1965 / Popov & Heß 2015 ch. 3: n = 2, c = 1/(2R) is the paraboloid.
TEST_CASE("power law n = 2 is Hertz", "[spot][power]") {
  // A power law of exponent n = 2 and c = 1/(2R) is Hertz's paraboloid, to rounding.
  const double e_star = 3.5, radius = 0.7;
  const hertz_law hertz(e_star, radius);
  const power_law power(e_star, 1 / (2 * radius), 2.0);
  for (double zeta : {1e-12, 1e-5, 0.01, 0.3, 20.0}) {
    INFO("zeta = " << zeta);
    CHECK_THAT(power.force(zeta), WithinRel(hertz.force(zeta), 1e-12));
    CHECK_THAT(power.stiffness(zeta), WithinRel(hertz.stiffness(zeta), 1e-12));
    CHECK_THAT(power.contact_radius(zeta), WithinRel(hertz.contact_radius(zeta), 1e-12));
    const double a = hertz.contact_radius(zeta);
    for (double rho : {0.0, 0.3, 0.9, 0.999})
      CHECK_THAT(power.pressure(rho * a, zeta), WithinRel(hertz.pressure(rho * a, zeta), 1e-12));
    CHECK_THAT(force_integral(power, zeta), WithinRel(force_integral(hertz, zeta), 1e-12));
  }
}

// docs/closed_forms.md §5: ζ = κₙ c aⁿ, F = (2n/(n+1))E*κₙ c a^{n+1}, so F/(2E*aζ) = n/(n+1)
// exactly, for every n (0.909, 0.976, 0.994 at n = 10, 40, 160 are quoted there).
TEST_CASE("power law: spot values", "[spot][power]") {
  // power law: zeta = kappa_n c a^n and F/(2E* a zeta) = n/(n+1)
  for (double n : {0.5, 1.0, 1.5, 2.0, 3.0, 4.0, 10.0, 40.0, 160.0}) {
    const double e_star = 2.0, c = 0.75;
    const power_law law(e_star, c, n);
    for (double zeta : {1e-3, 0.2, 5.0}) {
      INFO("n = " << n << ", zeta = " << zeta);
      const double a = law.contact_radius(zeta);
      CHECK_THAT(kappa_n(n) * c * std::pow(a, n), WithinRel(zeta, 1e-12));
      CHECK_THAT(law.force(zeta) / (2 * e_star * a * zeta), WithinRel(n / (n + 1), 1e-12));
      CHECK_THAT(law.stiffness(zeta), WithinRel(2 * e_star * a, 1e-12));
    }
  }
  CHECK_THAT(kappa_n(1), WithinRel(pi / 2, 1e-14));
  CHECK_THAT(kappa_n(2), WithinRel(2.0, 1e-14));
  CHECK_THAT(kappa_n(4), WithinRel(8.0 / 3.0, 1e-14));
}

// n = 4: ∫_ρ^1 s³/√(s² − ρ²) ds = ρ²s + s³/3 with s = √(1 − ρ²), so
// p(r) = (4κ₄cE*a³/π)(ρ²s + s³/3), κ₄ = 8/3 (docs/closed_forms.md §5). The law evaluates the
// integral by tanh–sinh quadrature: 1e-12.
TEST_CASE("power law n = 4: pressure", "[spot][power]") {
  // power law n = 4: pressure equals its elementary closed form
  const double e_star = 1.7, c = 0.4, zeta = 0.05;
  const power_law law(e_star, c, 4.0);
  const double a = std::pow(zeta / (8.0 / 3.0 * c), 0.25);
  REQUIRE_THAT(law.contact_radius(zeta), WithinRel(a, 1e-13));
  // Near the edge s = √(1 − ρ²) amplifies the ulp by which r/a differs from ρ by
  // ρ²/(1 − ρ²): 5e5 at ρ = 1 − 1e-6, hence 1e-10 there (input conditioning, not the law).
  for (double rho : {0.0, 1e-6, 0.1, 0.5, 0.8, 0.99, 0.999999}) {
    INFO("rho = " << rho);
    const double s = std::sqrt(1 - rho * rho);
    const double expected = 4 * (8.0 / 3.0) * c * e_star * a * a * a / pi * (rho * rho * s + s * s * s / 3);
    CHECK_THAT(law.pressure(rho * a, zeta), WithinRel(expected, rho < 0.999 ? 1e-12 : 1e-10));
  }
}

// n < 1 near the centre: ∫_ρ^1 s^{n−1}/√(s² − ρ²) ds = ρ^{n−1}B((1−n)/2, 1/2)/2 − 1/(1−n)
// − ρ²/(2(3−n)) − O(ρ⁴) (split at ∞ and expand the tail). At ρ <= 1e-8 the neglected
// terms are below 1e-30 of the leading one: 1e-13 (quadrature with a 64ε stop).
TEST_CASE("power law n < 1: singular centre", "[spot][power]") {
  // power law n < 1: centre-singular pressure at r/a down to 1e-300
  for (double n : {0.5, 0.9}) {
    const power_law law(1.0, 1.0, n);
    const double zeta = 1.0, a = law.contact_radius(zeta);
    for (double rho : {1e-300, 1e-200, 1e-100, 1e-20, 1e-8}) {
      INFO("n = " << n << ", rho = " << rho);
      const double shape = 0.5 * boost::math::beta((1 - n) / 2, 0.5) * std::pow(rho, n - 1) - 1 / (1 - n) -
                           rho * rho / (2 * (3 - n));
      CHECK_THAT(law.pressure(rho * a, zeta), WithinRel(n / (pi * a) * zeta * shape, 1e-13));
    }
  }
}

// Love 1939 / Sneddon 1965; docs/closed_forms.md §5: ζ = (π/2) a tanθ, F = 2E*ζ²/(π tanθ) =
// (π/2)E*a² tanθ, p(r) = (E* tanθ/2) arccosh(a/r). Elementary: 1e-12.
TEST_CASE("cone: spot values", "[spot][cone]") {
  // cone: F = 2E* zeta^2/(pi tan theta), p = (E* tan theta/2) arccosh(a/r)
  const double e_star = 2.1e11, theta = 0.3;
  const cone_law law(e_star, theta);
  const double t = std::tan(theta);
  for (double zeta : {1e-8, 1e-5, 0.02}) {
    INFO("zeta = " << zeta);
    const double a = 2 * zeta / (pi * t);
    CHECK_THAT(law.contact_radius(zeta), WithinRel(a, 1e-12));
    CHECK_THAT(law.force(zeta), WithinRel(2 * e_star * zeta * zeta / (pi * t), 1e-12));
    CHECK_THAT(law.force(zeta), WithinRel(pi / 2 * e_star * a * a * t, 1e-12));
    CHECK_THAT(law.stiffness(zeta), WithinRel(2 * e_star * a, 1e-12));
    for (double rho : {1e-9, 0.25, 0.75, 0.999})
      CHECK_THAT(law.pressure(rho * a, zeta), WithinRel(e_star * t / 2 * std::acosh(1 / rho), 1e-12));
  }
  // the power law with n = 1, c = tanθ is the same cone (pressure through the n = 1 branch)
  const power_law power(e_star, t, 1.0);
  CHECK_THAT(power.force(1e-5), WithinRel(law.force(1e-5), 1e-12));
  CHECK_THAT(power.pressure(0.3 * law.contact_radius(1e-5), 1e-5),
             WithinRel(law.pressure(0.3 * law.contact_radius(1e-5), 1e-5), 1e-12));
}

// Boussinesq 1885; docs/closed_forms.md §5: F = 2E*aζ, k = 2E*a, p = E*ζ/(π√(a² − r²)).
TEST_CASE("flat punch: spot values", "[spot][flat-punch]") {
  // flat punch: F = 2E* a zeta, p = E* zeta/(pi sqrt(a^2 - r^2))
  const double e_star = 7e10, a = 2e-3;
  const flat_punch_law law(e_star, a);
  for (double zeta : {1e-9, 1e-6}) {
    INFO("zeta = " << zeta);
    CHECK_THAT(law.force(zeta), WithinRel(2 * e_star * a * zeta, 1e-12));
    CHECK_THAT(law.stiffness(zeta), WithinRel(2 * e_star * a, 1e-12));
    CHECK(law.contact_radius(zeta) == a);  // jumps to a at first touch
    for (double rho : {0.0, 0.5, 0.99})
      CHECK_THAT(law.pressure(rho * a, zeta),
                 WithinRel(e_star * zeta / (pi * std::sqrt(a * a - rho * rho * a * a)), 1e-12));
    // F/(2πa√(a² − r²)) at the centre: the same distribution written through F
    CHECK_THAT(law.pressure(0.0, zeta), WithinRel(law.force(zeta) / (2 * pi * a * a), 1e-12));
  }
}

// Scalar genericity: force<fvar> differentiated by Boost autodiff is the stiffness. Both
// are the same closed form differentiated once, by hand or by the chain rule: 1e-13.
// Over the laws whose force uses only functions Boost 1.74's autodiff implements (it has
// no log1p/expm1); the others are held to the central difference of the contract.
using autodiff_laws = std::tuple<hertz_law, power_law, cone_law, flat_punch_law>;
TEMPLATE_LIST_TEST_CASE("autodiff: force derivative", "[spot][autodiff]", autodiff_laws) {
  // autodiff derivative of force equals stiffness
  using boost::math::differentiation::make_fvar;
  for (const TestType& law : elfric::test::law_samples<TestType>::make()) {
    for (double lambda : elfric::test::sample_lambdas(law)) {
      INFO(law.name() << " at lambda = " << lambda);
      const auto f = law.force(make_fvar<double, 1>(lambda));
      CHECK_THAT(f.derivative(0), WithinRel(law.force(lambda), 1e-15));
      CHECK_THAT(f.derivative(1), WithinRel(law.stiffness(lambda), 1e-13));
      // the closed-form curvature F'' against the second derivative by autodiff
      const auto f2 = law.force(make_fvar<double, 2>(lambda));
      CHECK_THAT(elfric::curvature(law, lambda), WithinAbs(f2.derivative(2), 1e-13 * std::abs(f2.derivative(2))));
    }
  }
}
