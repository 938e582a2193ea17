// SPDX-License-Identifier: MIT
// Every law through the history engine: a force-controlled cycle with a varying normal load, Coulomb's conditions
// checked on the traction after every step.
#include <cmath>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>

#include "law_samples.hpp"

using namespace elfric;

TEMPLATE_LIST_TEST_CASE("Every law through the engine", "[history][laws][all]", elfric::test::all_laws) {
  // Every law runs through the engine and satisfies Coulomb's conditions
  using L = TestType;
  const double f = 0.3;
  for (const L& law : elfric::test::law_samples<L>::make()) {
    const auto lambdas = elfric::test::sample_lambdas(law);
    const double lambda = lambdas[lambdas.size() / 2];
    const double p0 = law.force(lambda);
    REQUIRE(p0 > 0);
    const tangential_law engine(law, f, 1.5);
    dynamic_state st;
    // (F_z/P0, F_x/(f P0)): load, partial slip both ways, the normal load changing under it.
    const double program[][2] = {{1.0, 0.0}, {1.0, 0.6}, {0.8, 0.3}, {1.0, -0.7}, {1.3, -0.2}, {0.6, 0.5}, {1.0, 0.9}};
    for (const auto& [fz_share, fx_share] : program) {
      engine.step_force(st, fz_share * p0, fx_share * f * p0);
      const double fz = law.force(st.lambda);
      INFO(law.name() << " at lambda = " << st.lambda << ", Fz = " << fz << ", Fx = " << st.tangential_force);
      REQUIRE(std::abs(st.tangential_force) <= f * fz * (1 + 1e-12));
      CHECK(std::abs(st.tangential_force - fx_share * f * p0) <= 1e-9 * f * p0);
      const auto zone = engine.slip(st);
      double peak = 0;
      for (int i = 0; i < 64; ++i) peak = std::max(peak, law.pressure(zone.contact_radius * (i + 0.5) / 64, st.lambda));
      for (int i = 0; i < 64; ++i) {
        const double x = zone.contact_radius * (i + 0.5) / 64;
        const double fp = f * law.pressure(x, st.lambda), q = engine.traction(st, x);
        CHECK(std::abs(q) <= fp + 1e-10 * f * peak);                       // stick inequality
        if (zone.direction != 0 && x > zone.stick_radius * (1 + 1e-6))      // slip zone: q = ±f p
          CHECK(std::abs(q - zone.direction * fp) <= 1e-8 * f * peak);
      }
    }
  }
}
