// SPDX-License-Identifier: MIT
// Every law's forward F(λ) and inverse λ(F) at 1e-300 … 1e300, three points a decade: each is
// a finite, non-negative number that round-trips, or an IEEE overflow (+inf) when the exact
// value exceeds the largest double (the CLI turns that into an error naming the input).
#include <cmath>
#include <cstdio>
#include <limits>
#include <tuple>

#include <catch2/catch.hpp>

#include <elfric/laws/law_access.hpp>

#include "law_samples.hpp"

using namespace elfric;

namespace {
// The round trip's relative tolerance: the inverse is solved to a few ulps of λ, and F moves by
// (λF'/F) ulps per ulp of λ; 1e-10 leaves room for exponents up to ~10^5 and quadrature laws.
constexpr double round_trip_tolerance = 1e-10;

std::vector<double> sweep_points() {
  std::vector<double> out;
  for (int k = -300; k <= 300; ++k)
    for (double m : {1.0, 2.2, 4.7}) out.push_back(m * std::pow(10.0, k));
  return out;
}

bool close(double got, double want) { return std::abs(got - want) <= round_trip_tolerance * std::abs(want); }

/// λ inverts F to the precision of λ itself: F(λ) ≈ F, or F lies between F at the doubles
/// either side of λ (a law whose load parameter is a half-width a > b resolves a − b only
/// to ulp(b), so the smallest forces are answered by the nearest representable a).
template <class L>
bool inverts(const L& law, double lambda, double force) {
  if (close(law.force(lambda), force)) return true;
  const double below = law.force(std::nextafter(lambda, 0.0));
  const double above = law.force(std::nextafter(lambda, std::numeric_limits<double>::infinity()));
  return below <= force && force <= above;
}

template <class L>
void sweep_forward(const L& law) {
  for (double lambda : sweep_points()) {
    const double force = law.force(lambda);
    INFO(law.name() << ": lambda = " << lambda << ", F = " << force);
    REQUIRE(force >= 0);  // neither negative nor NaN
    // The round trip is checked where F is within the sweep's range (1e-300 ... 1e300).
    if (!(force >= 1e-300 && force <= 1e300)) continue;
    const double back = approach(law, force);
    INFO("approach(F) = " << back);
    // A flat stretch (F constant over an interval of λ) has many preimages: compare forces.
    REQUIRE(inverts(law, back, force));
  }
}

template <class L>
void sweep_inverse(const L& law) {
  for (double force : sweep_points()) {
    const double lambda = approach(law, force);
    INFO(law.name() << ": F = " << force << ", approach(F) = " << lambda);
    REQUIRE(lambda >= 0);
    if (std::isinf(lambda)) {  // only when F is beyond what the law reaches at the largest double
      REQUIRE(law.force(std::numeric_limits<double>::max()) < force);
      continue;
    }
    REQUIRE(inverts(law, lambda, force));
  }
}

template <class L>
void sweep_law() {
  for (const L& law : test::law_samples<L>::make()) {
    sweep_forward(law);
    sweep_inverse(law);
  }
}
}  // namespace

// Every registered law (tests/law_samples.hpp), so that a new law is swept as soon as it is registered.
using swept_laws = test::all_laws;

TEMPLATE_LIST_TEST_CASE("law sweep over 600 decades", "[laws][sweep]", swept_laws) { sweep_law<TestType>(); }
