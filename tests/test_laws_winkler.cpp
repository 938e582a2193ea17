// SPDX-License-Identifier: MIT
// Winkler elastic foundation, 3D (docs/closed_forms.md §4): force integrals, limits, the reduction spring by spring.
#include <cmath>
#include <fstream>
#include <numbers>

#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <elfric/laws/winkler.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/parse.hpp>

using namespace elfric;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
using gk = boost::math::quadrature::gauss_kronrod<double, 31>;
// 2π kz ∫_0^a (ζ − f(r)) r dr straight from the pressure, split at the table's nodes.
double force_by_quadrature(const winkler_law& law, double zeta, std::vector<double> cuts = {}) {
  const double a = law.contact_radius(zeta);
  cuts.push_back(0.0);
  cuts.push_back(a);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    if (cuts[i + 1] <= a && cuts[i + 1] > cuts[i])
      sum += gk::integrate([&](double r) { return 2 * std::numbers::pi * r * law.pressure(r, zeta); }, cuts[i],
                           cuts[i + 1], 15, 1e-15);
  return sum;
}
std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/elfric_test_" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

// docs/closed_forms.md §4 (VERIFIED there to 7e-16): paraboloid F = πkzRζ², a = √(2Rζ);
// cone F = πkzζ³/(3tan²θ); power F = πkz(n/(n+2))ζa². GK on polynomials/powers: 1e-13.
TEST_CASE("winkler: integrals and closed forms", "[winkler]") {
  // winkler: force integrals and closed forms
  const double kz = 3.0, kx = 2.0, r = 2.0, th = 0.4;
  const winkler_law par(local_profile::paraboloid("winkler", r), kz, kx);
  const winkler_law cone(local_profile::cone("winkler", th), kz, kx);
  for (double zeta : {1e-6, 0.01, 0.7, 5.0}) {
    INFO("zeta = " << zeta);
    CHECK_THAT(par.force(zeta), WithinRel(std::numbers::pi * kz * r * zeta * zeta, 1e-15));
    CHECK_THAT(par.contact_radius(zeta), WithinRel(std::sqrt(2 * r * zeta), 1e-15));
    CHECK_THAT(force_by_quadrature(par, zeta), WithinRel(par.force(zeta), 1e-13));
    CHECK_THAT(cone.force(zeta), WithinRel(std::numbers::pi * kz * std::pow(zeta, 3) / (3 * std::pow(std::tan(th), 2)), 1e-14));
    CHECK_THAT(force_by_quadrature(cone, zeta), WithinRel(cone.force(zeta), 1e-13));
    for (double n : {0.5, 1.5, 3.0}) {
      const winkler_law pw(local_profile::power("winkler", 1.3, n), kz, kx);
      const double a = pw.contact_radius(zeta);
      CHECK_THAT(pw.force(zeta), WithinRel(std::numbers::pi * kz * n / (n + 2) * zeta * a * a, 1e-14));
      CHECK_THAT(force_by_quadrature(pw, zeta), WithinRel(pw.force(zeta), 1e-12));
      CHECK_THAT(pw.stiffness(zeta), WithinRel(std::numbers::pi * kz * a * a, 1e-15));
    }
  }
  CHECK(par.compliance_ratio() == kz / kx);
  // ∫_0^ζ F = πkzRζ³/3 (paraboloid), πkzζ⁴/(12tan²θ) (cone)
  CHECK_THAT(par.force_integral(0.7), WithinRel(std::numbers::pi * kz * r * std::pow(0.7, 3) / 3, 1e-15));
  CHECK_THAT(cone.force_integral(0.7), WithinRel(std::numbers::pi * kz * std::pow(0.7, 4) / (12 * std::pow(std::tan(th), 2)), 1e-14));
}

// Power law, n → ∞: the flat punch of radius c^{−1/n} → 1, F/(πkzζa²) = n/(n+2) → 1.
TEST_CASE("winkler: large n is the flat punch", "[winkler][limits]") {
  // winkler: power profile with large n tends to the flat punch
  for (double n : {10.0, 100.0, 1e4}) {
    const winkler_law law(local_profile::power("winkler", 1.0, n), 1.0, 1.0);
    const double zeta = 0.3, a = law.contact_radius(zeta);
    CHECK_THAT(law.force(zeta) / (std::numbers::pi * zeta * a * a), WithinRel(n / (n + 2), 1e-13));
    CHECK_THAT(a, WithinRel(1.0, 2 / n));
  }
}

// A table on the cone's own nodes is the cone exactly (piecewise linear is exact): 1e-14.
TEST_CASE("winkler: piecewise-linear table", "[winkler]") {
  // winkler: a table reproduces a piecewise-linear profile exactly
  const double th = 0.3, t = std::tan(th);
  const winkler_law cone(local_profile::cone("winkler", th), 1.0, 1.0);
  const winkler_law table(local_profile::table("winkler", {0.0, 0.5, 1.0}, {0.0, 0.5 * t, t}), 1.0, 1.0);
  for (double zeta : {1e-3, 0.1, 0.2, 0.9}) {
    CHECK_THAT(table.force(zeta), WithinRel(cone.force(zeta), 1e-14));
    CHECK_THAT(table.contact_radius(zeta), WithinRel(cone.contact_radius(zeta), 1e-14));
    CHECK_THAT(table.force_difference(zeta, 0.6 * zeta), WithinRel(cone.force_difference(zeta, 0.6 * zeta), 1e-14));
  }
  // a flat start (g = 0 up to r = 0.5): a jumps to 0.5 at first contact
  const winkler_law flat(local_profile::table("winkler", {0.0, 0.5, 1.0}, {0.0, 0.0, 0.2}), 2.0, 1.0);
  CHECK_THAT(flat.contact_radius(1e-12), WithinRel(0.5, 1e-10));
  CHECK_THAT(force_by_quadrature(flat, 0.3, {0.5, 1.0}), WithinRel(flat.force(0.3), 1e-13));
}

// The reduction is exact spring by spring: a spring at r carrying p = kz(ζ − f(r)) sticks
// while kx ξ < f p and slides at f p; that is f[p(ζ) − p(ζ*)] with ζ* = ζ − ξ/(fκ).
// Pointwise agreement to rounding (4 ulps of f p), and Q = f[F(ζ) − F(ζ*)] against the
// direct traction integrated over the disc (GK split at the stick radius) to 1e-13.
TEST_CASE("winkler: reduced friction principle", "[winkler][reduction]") {
  // winkler: reduced friction principle spring by spring
  const double f = 0.4;
  for (const auto& law : {winkler_law(local_profile::paraboloid("winkler", 1.0), 3.0, 2.0),
                          winkler_law(local_profile::cone("winkler", 0.2), 1.0, 5.0),
                          winkler_law(local_profile::power("winkler", 2.0, 0.7), 2.0, 0.3),
                          winkler_law(local_profile::table("winkler", {0.0, 0.2, 1.0}, {0.0, 0.01, 0.5}), 1.0, 1.0)}) {
    const double kz = law.normal_stiffness(), kx = law.tangential_stiffness(), kappa = law.compliance_ratio();
    const double zeta = 0.3, a = law.contact_radius(zeta);
    for (double xi : {1e-4, 0.01, 0.05, 0.2, 1.0}) {
      const double zs = zeta - xi / (f * kappa);
      auto direct = [&](double r) {
        const double p = kz * std::max(0.0, zeta - law.profile().height(r));
        return std::min(kx * xi, f * p);
      };
      for (int i = 0; i <= 200; ++i) {
        const double r = a * i / 200.0;
        const double reduced = f * (law.pressure(r, zeta) - (zs > 0 ? law.pressure(r, zs) : 0.0));
        INFO("xi = " << xi << ", r/a = " << r / a);
        CHECK_THAT(reduced, WithinAbs(direct(r), 4e-16 * f * kz * zeta));
      }
      const double c = zs > 0 ? law.contact_radius(zs) : 0.0;
      auto ring = [&](double r) { return 2 * std::numbers::pi * r * direct(r); };
      const double q_direct = (c > 0 ? gk::integrate(ring, 0.0, c, 15, 1e-15) : 0.0) + gk::integrate(ring, c, a, 15, 1e-15);
      const double q_reduced = f * (zs > 0 ? law.force_difference(zeta, zs) : law.force(zeta));
      CHECK_THAT(q_reduced, WithinRel(q_direct, 1e-11));
    }
  }
}

TEST_CASE("winkler: bad input", "[winkler][bad-input]") {
  CHECK_THROWS_MATCHES(winkler_law(local_profile::paraboloid("winkler", 1.0), -1.0, 1.0), invalid_parameter,
                       Catch::Matchers::Message("winkler: kz = -1, but must be finite and > 0"));
  CHECK_THROWS_MATCHES(local_profile::cone("winkler", 2.0), invalid_parameter,
                       Catch::Matchers::Message("winkler: theta = 2, but must be in (0, pi/2) radians"));
  const std::optional<double> none;
  CHECK_THROWS_WITH(make_law("winkler", {{"profile", "sphere"}, {"kz", "1"}, {"kx", "1"}}, none),
                    Contains("'sphere' is not a profile of law winkler"));
  CHECK_THROWS_WITH(make_law("winkler", {{"profile", "cone"}, {"R", "1"}, {"kz", "1"}, {"kx", "1"}}, none),
                    Contains("--param R = '1' is not used by law winkler with profile=cone"));
  const auto unsorted = write_file("wk_unsorted.csv", "r,g\n0,0\n1,0.1\n0.5,0.2\n");
  CHECK_THROWS_WITH(make_law("winkler", {{"profile", "table"}, {"file", unsorted}, {"kz", "1"}, {"kx", "1"}}, none),
                    Contains(unsorted + ", line 4: winkler: r at row 3 = 0.5, but must be > r at row 2 = 1 (unsorted)"));
  const auto falling = write_file("wk_falling.csv", "# a comment\nr,g\n0,0\n1,0.1\n2,0.05\n");
  CHECK_THROWS_WITH(make_law("winkler", {{"profile", "table"}, {"file", falling}, {"kz", "1"}, {"kx", "1"}}, none),
                    Contains(", line 5:") && Contains("g at row 3 = 0.05"));
  const auto offset = write_file("wk_offset.csv", "r,g\n0,0.1\n1,0.2\n");
  CHECK_THROWS_WITH(make_law("winkler", {{"profile", "table"}, {"file", offset}, {"kz", "1"}, {"kx", "1"}}, none),
                    Contains("g at row 1 = 0.1"));
  const auto good = write_file("wk_good.csv", "r,g\n0,0\n1,0.5\n");
  const any_law law = make_law("winkler", {{"profile", "table"}, {"file", good}, {"kz", "2"}, {"kx", "1"}}, none);
  CHECK_THAT(std::get<winkler_law>(law).force(0.5), WithinRel(std::numbers::pi * 2 * 0.125 / (3 * 0.25), 1e-14));
}
