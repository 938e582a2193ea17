// SPDX-License-Identifier: MIT
// The NormalLaw contract (laws/normal_law.hpp), written once and run over every law in all_laws.
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <type_traits>
#include <variant>
#include <vector>

#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <boost/math/special_functions/next.hpp>

#include <elfric/laws/law_access.hpp>
#include <elfric/laws/normal_law.hpp>
#include <elfric/models/law_registry.hpp>

#include "law_samples.hpp"
#include "reference.hpp"

using namespace elfric;
using elfric::test::all_laws;
using elfric::test::law_samples;
using elfric::test::sample_force_breaks;
using elfric::test::sample_lambdas;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {

template <class T, class Tuple>
struct tuple_contains;
template <class T, class... U>
struct tuple_contains<T, std::tuple<U...>> : std::bool_constant<(std::is_same_v<T, U> || ...)> {};

template <class Variant, class Tuple>
struct covers;
template <class... V, class Tuple>
struct covers<std::variant<V...>, Tuple> : std::bool_constant<(tuple_contains<V, Tuple>::value && ...)> {};

// A registered law without samples would silently escape the contract.
static_assert(covers<any_law, all_laws>::value,
              "every alternative of elfric::any_law needs a law_samples specialisation and an entry in all_laws");

template <class... L>
constexpr bool all_normal_laws(std::tuple<L...>*) { return (NormalLaw<L> && ...); }
static_assert(all_normal_laws(static_cast<all_laws*>(nullptr)));

template <class L>
std::string describe(const L& law, double lambda) {
  return std::string(law.name()) + " sample at lambda = " + std::to_string(lambda);
}

/// Interior points of (0, a) where the law's pressure is not smooth (profile kinks):
/// the trait's optional `pressure_breaks(law, λ)`, else none.
template <class L>
std::vector<double> pressure_breaks(const L& law, double lambda) {
  if constexpr (requires { law_samples<L>::pressure_breaks(law, lambda); })
    return law_samples<L>::pressure_breaks(law, lambda);
  else
    return {};
}

/// ∫ p dA over the contact: 2π∫_0^a p r dr (3D) or ∫_{-a}^{a} p dx (2D, p even in x).
/// The interval is split at a/2 and at the trait's pressure_breaks so that each
/// tanh–sinh piece has its singularities (centre: n < 1 and cone; edge: flat punch;
/// kinks) only at its ends, where the rule's double-exponential clustering absorbs them.
/// 10 refinement levels bound the cost for laws whose pressure is itself a quadrature;
/// a piece that needs more is reported by the tolerance check, not by a hang.
template <class L>
double pressure_integral(const L& law, double lambda) {
  const double a = law.contact_radius(lambda);
  static boost::math::quadrature::tanh_sinh<double> rule(10);  // Boost 1.74: integrate(f, a, b) is not const
  const auto f = [&](double x) {
    const double p = law.pressure(x, lambda);
    return L::dimension == law_dimension::three_d ? 2 * std::numbers::pi * x * p : 2 * p;
  };
  std::vector<double> cuts{0.0, a / 2, a};
  for (double x : pressure_breaks(law, lambda))
    if (x > 0 && x < a) cuts.push_back(x);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
    if (cuts[i + 1] > cuts[i]) sum += rule.integrate(f, cuts[i], cuts[i + 1]);
  return sum;
}

}  // namespace

TEMPLATE_LIST_TEST_CASE("contract: no contact for lambda <= 0", "[contract]", all_laws) {
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double lambda : {0.0, -0.0, -1e-300, -1.0, -std::numeric_limits<double>::infinity()}) {
      INFO(describe(law, lambda));
      CHECK(law.force(lambda) == 0.0);
      CHECK(law.stiffness(lambda) == 0.0);
      CHECK(law.contact_radius(lambda) == 0.0);
      CHECK(law.pressure(0.0, lambda) == 0.0);
      CHECK(law.pressure(1.0, lambda) == 0.0);
      CHECK(force_integral(law, lambda) == 0.0);
    }
    CHECK(approach(law, 0.0) == 0.0);
  }
}

TEMPLATE_LIST_TEST_CASE("contract: positive and increasing", "[contract]", all_laws) {
  // contract: positive, increasing, pressure only inside the contact
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double lambda : sample_lambdas(law)) {
      INFO(describe(law, lambda));
      const double a = law.contact_radius(lambda);
      CHECK(law.force(lambda) > 0);
      CHECK(law.stiffness(lambda) > 0);
      CHECK(a > 0);
      CHECK(law.force(lambda * 1.01) > law.force(lambda));
      CHECK(law.pressure(a * 1.000001, lambda) == 0.0);
      CHECK(law.pressure(-a * 1.000001, lambda) == 0.0);
      CHECK(law.pressure(a * 0.5, lambda) > 0);
      CHECK(law.pressure(-a * 0.5, lambda) == law.pressure(a * 0.5, lambda));
    }
  }
}

// Central difference with h = 1e-4 λ: truncation error (h/λ)² |m(m−1)(m−2)|/6 ≤ 1e-8 for
// the power laws here (F ∝ λ^m, m ≤ 3) and rounding ε F/(h k) ≈ 1e-12, so 1e-7 relative
// leaves a margin of 10 over the worst truncation while still catching a wrong factor.
TEMPLATE_LIST_TEST_CASE("contract: stiffness is dF/dlambda", "[contract]", all_laws) {
  // contract: stiffness is dF/dlambda (central difference)
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double lambda : sample_lambdas(law)) {
      INFO(describe(law, lambda));
      const double h = 1e-4 * lambda;
      const double fd = (law.force(lambda + h) - law.force(lambda - h)) / (2 * h);
      CHECK_THAT(law.stiffness(lambda), WithinRel(fd, 1e-7));
    }
  }
}

// Bounded or centre-singular pressures integrate to ~1e-15; an edge singularity
// (a − r)^{−1/2} loses the part of the integral within one ulp of the edge, where r
// rounds to a: relative √(ε) ≈ 1.5e-8. Hence 1e-12 when the pressure is bounded at the
// edge and 5e-8 otherwise (decided by the pressure itself, not by the law's name).
TEMPLATE_LIST_TEST_CASE("contract: pressure integral is force", "[contract]", all_laws) {
  // contract: integral of the pressure over the contact is the force
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double lambda : sample_lambdas(law)) {
      INFO(describe(law, lambda));
      const double a = law.contact_radius(lambda);
      const double mid = law.pressure(0.5 * a, lambda);
      const bool edge_singular = law.pressure(a * (1 - 1e-12), lambda) > 100 * mid;
      CHECK_THAT(pressure_integral(law, lambda), WithinRel(law.force(lambda), edge_singular ? 5e-8 : 1e-12));
    }
  }
}

// Closed-form inverses lose at most the conditioning of F ∝ λ^m (m ~ 1.5) times a few
// ulps; the generic TOMS 748 fallback stops at 52 bits. 1e-14 relative covers both.
TEMPLATE_LIST_TEST_CASE("contract: approach inverts force", "[contract]", all_laws) {
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double lambda : sample_lambdas(law)) {
      INFO(describe(law, lambda));
      CHECK_THAT(approach(law, law.force(lambda)), WithinRel(lambda, 1e-14));
    }
  }
}

// The difference is the quantity the tangential laws live on (Q = f[F(ζ) − F(ζ*)]) and
// must not cancel as ζ* → ζ: 4 ulps of the exact difference of the law's own formula,
// evaluated in 50 digits (reference.cpp), over (ζ1 − ζ2)/ζ1 = 1e-15 … 1.
TEMPLATE_LIST_TEST_CASE("contract: force_difference to 4 ulps", "[contract]", all_laws) {
  // contract: force_difference within 4 ulps of the 50-digit reference
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double z1 : sample_lambdas(law)) {
      for (int k = 0; k <= 15; ++k) {
        for (double mantissa : {1.0, 3.7}) {
          const double ratio = std::min(1.0, mantissa * std::pow(10.0, -k));
          const double z2 = z1 - ratio * z1;
          INFO(describe(law, z1) << ", (z1 - z2)/z1 = " << ratio);
          const double ref = elfric::test::reference_force_difference(law, z1, z2);
          const double got = force_difference(law, z1, z2);
          REQUIRE(ref > 0);
          CHECK(std::abs(boost::math::float_distance(got, ref)) <= 4);
          // antisymmetric, to the same accuracy
          CHECK(std::abs(boost::math::float_distance(-force_difference(law, z2, z1), ref)) <= 4);
        }
      }
      CHECK(force_difference(law, z1, z1) == 0.0);
    }
  }
}

// Advancing contact: the pressure at every point of the current contact grows with λ
// (the increment is a positive flat-punch-like distribution). Checked on a midpoint grid
// (the centre may be singular) for both the plain values and pressure_difference.
TEMPLATE_LIST_TEST_CASE("contract: pressure grows with lambda", "[contract]", all_laws) {
  // contract: pressure increases with lambda on the contact (advancing)
  constexpr int grid = 40;
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double lambda : sample_lambdas(law)) {
      const double a = law.contact_radius(lambda);
      for (double step : {1e-6, 1e-2, 0.5}) {
        const double lambda2 = lambda * (1 + step);
        for (int i = 0; i < grid; ++i) {
          const double x = a * (i + 0.5) / grid;
          INFO(describe(law, lambda) << ", x/a = " << x / a << ", step " << step);
          CHECK(law.pressure(x, lambda2) >= law.pressure(x, lambda));
          CHECK(pressure_difference(law, x, lambda2, lambda) >= 0);
        }
      }
    }
  }
}

// ∫_0^λ F: adaptive Gauss–Kronrod on a smooth power of λ converges to ~1e-16; 1e-12. Split
// where F is not smooth (force_breaks: e.g. the 2D rounded punch, F ∝ (a − b)^{3/2} from a = b).
TEMPLATE_LIST_TEST_CASE("contract: force_integral", "[contract]", all_laws) {
  // contract: force_integral is the integral of force
  for (const TestType& law : law_samples<TestType>::make()) {
    for (double lambda : sample_lambdas(law)) {
      INFO(describe(law, lambda));
      std::vector<double> cuts{0.0};
      for (double b : sample_force_breaks(law))
        if (b > 0 && b < lambda) cuts.push_back(b);
      cuts.push_back(lambda);
      double q = 0;
      for (std::size_t k = 0; k + 1 < cuts.size(); ++k)
        q += boost::math::quadrature::gauss_kronrod<double, 61>::integrate(
            [&](double z) { return law.force(z); }, cuts[k], cuts[k + 1], 10, 1e-15);
      CHECK_THAT(force_integral(law, lambda), WithinRel(q, 1e-12));
    }
  }
}

// The runtime catalogue (CLI, tables) and the variant name the same laws.
TEST_CASE("registry: catalogue matches any_law", "[contract][registry]") {
  // registry: law_catalogue() names exactly the alternatives of any_law
  std::vector<std::string> from_variant, from_catalogue;
  [&]<class... L>(std::variant<L...>*) {
    (from_variant.emplace_back(law_samples<L>::make().front().name()), ...);
  }(static_cast<any_law*>(nullptr));
  for (const auto& info : law_catalogue()) from_catalogue.emplace_back(info.name);
  // As sets: a wrapper alternative (with_reference_depth<L>) carries its law's name.
  std::sort(from_variant.begin(), from_variant.end());
  from_variant.erase(std::unique(from_variant.begin(), from_variant.end()), from_variant.end());
  std::sort(from_catalogue.begin(), from_catalogue.end());
  CHECK(from_variant == from_catalogue);
}
