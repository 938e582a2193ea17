// SPDX-License-Identifier: MIT
// Issue 11: only the library's documented exceptions (invalid_parameter, model_error) leave the engine, whatever
// the input: every public step and query driven with random and adversarial values.
#include <cmath>
#include <exception>
#include <limits>
#include <random>
#include <tuple>
#include <typeinfo>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/errors.hpp>

#include "../law_samples.hpp"

using namespace elfric;

namespace {

/// Runs `call`; a thrown exception must be one of the documented types. Returns true if it threw.
template <class Call>
bool only_documented(Call&& call, const char* what) {
  try {
    call();
    return false;
  } catch (const invalid_parameter&) {
    return true;
  } catch (const model_error&) {
    return true;
  } catch (const std::exception& e) {
    FAIL_CHECK(what << " threw " << typeid(e).name() << ": " << e.what());
    return true;
  } catch (...) {
    FAIL_CHECK(what << " threw a non-std exception");
    return true;
  }
}

/// Adversarial values in units of a scale s: NaN, ±inf, denormals, 1e±300, zero, negatives.
std::vector<double> adversarial(double s) {
  const double inf = std::numeric_limits<double>::infinity();
  return {std::nan(""), inf, -inf, 5e-324, -5e-324, 1e-310, 1e-300, 1e300, -1e300, 0.0, -0.0,
          -s, s, 1e-200 * s, 1e200 * s, std::nextafter(s, 0.0), 0.5 * s};
}

template <class Law, class S>
void fuzz(const Law& law, double lambda0, std::mt19937_64& rng, merge_rule rule = merge_rule::least_bound) {
  const double f = 0.3, p0 = law.force(lambda0), xi0 = f * 1.5 * lambda0;
  const tangential_law engine(law, f, 1.5, {.merge_tolerance = 0, .track_dissipation = true, .full_stack_merge = rule});
  const auto zetas = adversarial(lambda0), xis = adversarial(xi0), fzs = adversarial(p0), fxs = adversarial(f * p0);
  std::uniform_int_distribution<std::size_t> pick(0, zetas.size() - 1);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const auto value = [&](const std::vector<double>& v, double scale) {
    return rng() % 3 == 0 ? scale * (1 + unit(rng)) : v[pick(rng)];
  };
  contact_state<S> st;
  for (int i = 0; i < 300; ++i) {
    const double z = value(zetas, lambda0), x = value(xis, xi0), fz = value(fzs, p0), fx = value(fxs, f * p0);
    INFO("step " << i << ", inputs zeta = " << z << ", xi = " << x << ", Fz = " << fz << ", Fx = " << fx);
    INFO("state before: lambda = " << st.lambda << ", xi = " << st.xi << ", Fx = " << st.tangential_force);
    const contact_state<S> before = st;
    bool threw = false;
    const char* call = "step_force";
    switch (rng() % 6) {
      case 0: threw = only_documented([&] { engine.step_force(st, fz, fx); }, call); break;
      case 1: call = "step_proportional"; threw = only_documented([&] { engine.step_proportional(st, fz, unit(rng)); }, call); break;
      default:
        if constexpr (Law::has_finite_approach) {
          switch (rng() % 3) {
            case 0: call = "step"; threw = only_documented([&] { engine.step(st, z, x); }, call); break;
            case 1: call = "step_normal"; threw = only_documented([&] { engine.step_normal(st, z); }, call); break;
            default: call = "step_tangential"; threw = only_documented([&] { engine.step_tangential(st, x); }, call); break;
          }
        } else {
          threw = only_documented([&] { engine.step_force(st, fz, fx); }, call);
        }
    }
    INFO("call " << call << (threw ? " (refused)" : " (accepted)"));
    if (threw) {  // a refused step leaves the state alone
      REQUIRE(st.lambda == before.lambda);
      REQUIRE(st.tangential_force == before.tangential_force);
      REQUIRE(st.bands.size() == before.bands.size());
    }
    // whatever was accepted leaves a finite state (never a silent NaN)
    REQUIRE(std::isfinite(st.tangential_force));
    REQUIRE(std::isfinite(st.xi));
    REQUIRE(std::isfinite(st.dissipation));
    REQUIRE(st.dissipation >= before.dissipation);
    REQUIRE(std::isfinite(st.error_bound));
    // the queries are noexcept: they must not crash or trip the sanitizers on any state or x
    (void)engine.normal_force(st);
    (void)engine.slip(st);
    (void)engine.stiffness(st);
    (void)engine.traction(st, value(zetas, lambda0));
    (void)engine.pressure(st, value(zetas, lambda0));
    if constexpr (Law::has_finite_approach) (void)engine.stored_energy(st);
  }
}

}  // namespace

// Every registered law (tests/law_samples.hpp): its own functions must survive the adversarial
// inputs too. Winkler, brush, rounded-punch-2d and the reference-depth laws used to abort here
// (issue 18, item 8: inverses whose TOMS 748 over- or underflowed on extreme forces, a(ζ) lost
// below ulp(a₀), ζ(a) integrated without end at a = inf); mended in laws/.
using fuzzed_laws = elfric::test::all_laws;

TEMPLATE_LIST_TEST_CASE("exception fuzz", "[engine][fuzz]", fuzzed_laws) {
  using L = TestType;
  std::mt19937_64 rng(2024 + Catch::rngSeed());  // ctest: seed 0; a longer campaign: --rng-seed N
  for (const L& law : elfric::test::law_samples<L>::make()) {
    const auto lambdas = elfric::test::sample_lambdas(law);
    const double lambda0 = lambdas[lambdas.size() / 2];
    INFO(law.name());
    fuzz<L, fixed_bands<4>>(law, lambda0, rng);
    fuzz<L, fixed_bands<4>>(law, lambda0, rng, merge_rule::force_relative);
    fuzz<L, dynamic_bands>(law, lambda0, rng);
  }
}
