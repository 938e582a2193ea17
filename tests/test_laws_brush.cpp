// SPDX-License-Identifier: MIT
// Wire-brush strip, 2D local springs (docs/closed_forms.md §4): force integrals, finite approach, the reduction spring by spring.
#include <cmath>

#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <elfric/laws/brush.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/parse.hpp>

using namespace elfric;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
using gk = boost::math::quadrature::gauss_kronrod<double, 31>;
double force_by_quadrature(const brush_law& law, double zeta, double kink = 0) {
  const double a = law.contact_radius(zeta);
  auto f = [&](double x) { return 2 * law.pressure(x, zeta); };
  if (kink > 0 && kink < a) return gk::integrate(f, 0.0, kink, 15, 1e-15) + gk::integrate(f, kink, a, 15, 1e-15);
  return gk::integrate(f, 0.0, a, 15, 1e-15);
}
}  // namespace

// docs/closed_forms.md §4: cylinder a = √(2Rζ), F' = (4/3)kzζa; rounded punch a = b + √(2Rζ),
// F' = 2kz[bζ + (2/3)ζ√(2Rζ)]; dF'/dζ = 2kz a. GK on polynomials: 1e-14.
TEST_CASE("brush: force integrals and closed forms", "[brush]") {
  const double kz = 2.0, r = 5.0, b = 0.7;
  const brush_law cyl(local_profile::paraboloid("brush", r), kz, 1.0);
  const brush_law punch(local_profile::rounded_punch("brush", b, r), kz, 1.0);
  for (double zeta : {1e-8, 1e-3, 0.2, 3.0}) {
    INFO("zeta = " << zeta);
    const double a = std::sqrt(2 * r * zeta);
    CHECK_THAT(cyl.force(zeta), WithinRel(4.0 / 3.0 * kz * zeta * a, 1e-15));
    CHECK_THAT(force_by_quadrature(cyl, zeta), WithinRel(cyl.force(zeta), 1e-14));
    CHECK_THAT(punch.force(zeta), WithinRel(2 * kz * (b * zeta + 2.0 / 3.0 * zeta * a), 1e-15));
    CHECK_THAT(force_by_quadrature(punch, zeta, b), WithinRel(punch.force(zeta), 1e-14));
    CHECK_THAT(punch.stiffness(zeta), WithinRel(2 * kz * (b + a), 1e-15));
    const double h = 1e-6 * zeta;
    CHECK_THAT(cyl.stiffness(zeta), WithinRel((cyl.force(zeta + h) - cyl.force(zeta - h)) / (2 * h), 1e-8));
  }
  // ∫_0^ζ F' = 2kz[bζ²/2 + (4/15)√(2R)ζ^{5/2}]
  CHECK_THAT(punch.force_integral(0.3),
             WithinRel(2 * kz * (b * 0.09 / 2 + 4.0 / 15.0 * std::sqrt(2 * r) * std::pow(0.3, 2.5)), 1e-15));
  // rounded punch: contact starts at a = b with dF'/dζ = 2kz b
  CHECK_THAT(punch.contact_radius(1e-30), WithinRel(b, 1e-14));
  CHECK_THAT(punch.stiffness(1e-30), WithinRel(2 * kz * b, 1e-14));
}

// The springs are independent: q = min(kx ξ, f p) is f[p(ζ) − p(ζ*)] exactly, and
// Q = f[F'(ζ) − F'(ζ*)] equals ∫q dx.
TEST_CASE("brush: reduced friction principle", "[brush][reduction]") {
  // brush: reduced friction principle spring by spring
  const double f = 0.3;
  for (const auto& law : {brush_law(local_profile::paraboloid("brush", 1.0), 2.0, 1.0),
                          brush_law(local_profile::rounded_punch("brush", 0.5, 2.0), 1.0, 4.0),
                          brush_law(local_profile::table("brush", {0.0, 0.3, 1.0}, {0.0, 0.02, 0.5}), 1.0, 1.0)}) {
    const double kz = law.normal_stiffness(), kx = law.tangential_stiffness(), kappa = law.compliance_ratio();
    const double zeta = 0.2, a = law.contact_radius(zeta);
    for (double xi : {1e-3, 0.02, 0.1, 1.0}) {
      const double zs = zeta - xi / (f * kappa);
      auto direct = [&](double x) { return std::min(kx * xi, f * kz * std::max(0.0, zeta - law.profile().height(x))); };
      for (int i = 0; i <= 100; ++i) {
        const double x = a * i / 100.0;
        const double reduced = f * (law.pressure(x, zeta) - (zs > 0 ? law.pressure(x, zs) : 0.0));
        CHECK_THAT(reduced, WithinAbs(direct(x), 4e-16 * f * kz * zeta));
      }
      const double c = zs > 0 ? law.contact_radius(zs) : 0.0;
      const double q = 2 * ((c > 0 ? gk::integrate(direct, 0.0, c, 15, 1e-15) : 0.0) + gk::integrate(direct, c, a, 15, 1e-15));
      CHECK_THAT(f * (zs > 0 ? law.force_difference(zeta, zs) : law.force(zeta)), WithinRel(q, 1e-11));
    }
  }
}

TEST_CASE("brush: registry and bad input", "[brush][bad-input]") {
  const std::optional<double> none;
  const any_law law = make_law("brush", {{"profile", "rounded-punch"}, {"b", "1"}, {"R", "2"}, {"kz", "3"}, {"kx", "1"}}, none);
  CHECK(std::holds_alternative<brush_law>(law));
  CHECK(brush_law::has_finite_approach);
  CHECK_THROWS_WITH(make_law("brush", {{"profile", "cone"}, {"kz", "1"}, {"kx", "1"}}, none),
                    Contains("'cone' is not a profile of law brush"));
  CHECK_THROWS_MATCHES(brush_law(local_profile::rounded_punch("brush", -1.0, 1.0), 1.0, 1.0), invalid_parameter,
                       Catch::Matchers::Message("brush: flat half-width b = -1, but must be finite and >= 0"));
  CHECK_THROWS_AS(make_law("brush", {{"profile", "cylinder"}, {"R", "1"}, {"kz", "0"}, {"kx", "1"}}, none),
                  invalid_parameter);
}
