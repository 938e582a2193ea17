// SPDX-License-Identifier: MIT
// Stability at the extremes: ζ over 400 decades in scaled units, power-law exponents 0.5 … 1000.
#include <cmath>
#include <limits>
#include <numbers>

#include <catch2/catch.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/math/special_functions/next.hpp>

#include <elfric/laws/hertz.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/power_law.hpp>

#include "reference.hpp"

using namespace elfric;
using Catch::Matchers::WithinRel;

namespace {
// log of the exact power-law force (2n/(n+1))E*(κₙc)^{−1/n}ζ^{(n+1)/n} and stiffness
// 2E*(ζ/(κₙc))^{1/n}, in long double from lgamma: independent of the law's code path.
struct exact_log {
  long double force, stiffness;
};
exact_log power_exact(double e_star, double c, double n, double zeta) {
  const long double nl = n;
  const long double log_kappa = 0.5L * std::log(std::numbers::pi_v<long double>) +
                                std::lgamma(nl / 2 + 1) - std::lgamma(nl / 2 + 0.5L);
  const long double log_a = (std::log(static_cast<long double>(zeta)) - log_kappa - std::log((long double)c)) / nl;
  return {std::log(2 * nl / (nl + 1) * e_star) + std::log(static_cast<long double>(zeta)) + log_a,
          std::log(2.0L * e_star) + log_a};
}
// Representable with full precision: a normal double, with a decade to spare.
bool representable(long double log_value) { return std::abs(log_value) < 707.0L; }

// e^x for long double x, compared in relative terms: the law is expected within 1e-13
// (pow of a rounded ratio: ≤ 2 ulps; the rest of the budget absorbs lgamma's and the
// long double exp's ~1e-17 relative error at |log| ~ 700).
void check_close(double got, long double log_expected) {
  const long double expected = std::exp(log_expected);
  CHECK(std::isfinite(got));
  CHECK(got > 0);
  CHECK(std::abs(static_cast<long double>(got) / expected - 1) < 1e-13L);
}
}  // namespace

TEST_CASE("hertz in scaled units", "[extremes][hertz]") {
  // hertz in scaled units: zeta from 1e-200 to 1e200
  const hertz_law law(1.0, 1.0);
  for (int k = -200; k <= 200; k += 5) {
    const double zeta = std::pow(10.0, k);
    INFO("zeta = 1e" << k);
    // F = (4/3)ζ^{3/2} in [1e-300, 1e300], k = 2√ζ in [1e-100, 1e100]: all representable
    CHECK_THAT(law.force(zeta), WithinRel(4.0 / 3.0 * std::pow(zeta, 1.5), 1e-14));
    CHECK_THAT(law.stiffness(zeta), WithinRel(2 * std::sqrt(zeta), 1e-14));
    CHECK_THAT(law.contact_radius(zeta), WithinRel(std::sqrt(zeta), 1e-14));
    CHECK_THAT(approach(law, law.force(zeta)), WithinRel(zeta, 1e-14));
    const double z2 = zeta * (1 - 1e-9);
    CHECK(std::abs(boost::math::float_distance(force_difference(law, zeta, z2),
                                               test::reference_force_difference(law, zeta, z2))) <= 4);
  }
}

TEST_CASE("power law in scaled units", "[extremes][power]") {
  // power law in scaled units: zeta from 1e-200 to 1e200, n from 0.5 to 1000
  for (double n : {0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 7.0, 30.0, 100.0, 300.0, 1000.0}) {
    const power_law law(1.0, 1.0, n);
    for (int k = -200; k <= 200; k += 10) {
      const double zeta = std::pow(10.0, k);
      INFO("n = " << n << ", zeta = 1e" << k);
      const exact_log exact = power_exact(1.0, 1.0, n, zeta);
      if (representable(exact.force)) {
        check_close(law.force(zeta), exact.force);
        CHECK_THAT(approach(law, law.force(zeta)), WithinRel(zeta, 1e-14));
      }
      if (representable(exact.stiffness)) check_close(law.stiffness(zeta), exact.stiffness);
    }
  }
}

// The difference for n from 0.5 to 1000, at ζ where F is representable: 4 ulps of the
// 50-digit reference, as in the contract.
TEST_CASE("power law: force_difference to 4 ulps", "[extremes][power]") {
  // power law: force_difference within 4 ulps for n from 0.5 to 1000
  for (double n : {0.5, 0.75, 1.0, 1.5, 2.0, 3.0, 7.0, 30.0, 100.0, 300.0, 1000.0}) {
    for (double c : {1.0, 0.01}) {
      const power_law law(1.0, c, n);
      for (double zeta : {1e-30, 1e-6, 1.0, 1e6, 1e30}) {
        if (!representable(power_exact(1.0, c, n, zeta).force)) continue;
        for (int k = 0; k <= 15; ++k) {
          const double z2 = zeta - std::pow(10.0, -k) * zeta;
          INFO("n = " << n << ", c = " << c << ", zeta = " << zeta << ", (z1 - z2)/z1 = 1e-" << k);
          const double got = force_difference(law, zeta, z2);
          CHECK(std::isfinite(got));
          CHECK(std::abs(boost::math::float_distance(got, test::reference_force_difference(law, zeta, z2))) <= 4);
        }
      }
    }
  }
}

TEST_CASE("cone and flat punch in scaled units", "[extremes]") {
  // cone and flat punch: zeta from 1e-150 to 1e150
  const cone_law cone(1.0, std::numbers::pi / 4);       // F = 2ζ²/π, k = 4ζ/π
  const flat_punch_law punch(1.0, 1.0);                 // F = 2ζ, k = 2
  for (int k = -150; k <= 150; k += 10) {
    const double zeta = std::pow(10.0, k);
    INFO("zeta = 1e" << k);
    CHECK_THAT(cone.force(zeta), WithinRel(2 * zeta * zeta / std::numbers::pi, 1e-14));
    CHECK_THAT(cone.stiffness(zeta), WithinRel(4 * zeta / std::numbers::pi, 1e-14));
    CHECK_THAT(approach(cone, cone.force(zeta)), WithinRel(zeta, 1e-14));
    CHECK_THAT(punch.force(zeta), WithinRel(2 * zeta, 1e-15));
    CHECK_THAT(approach(punch, punch.force(zeta)), WithinRel(zeta, 1e-15));
  }
}
