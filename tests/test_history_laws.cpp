// SPDX-License-Identifier: MIT
// The history engine over the other laws: 2D Cattaneo in the law's own parameter, the rounded punch's stick zone,
// Winkler spring by spring, a tabulated Hertz curve.
#include <algorithm>
#include <cmath>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/cylinder.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/rounded_punch_2d.hpp>
#include <elfric/laws/tabulated.hpp>
#include <elfric/laws/winkler.hpp>

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

TEST_CASE("2D Cattaneo for the cylinder", "[history][laws][cylinder]") {
  // 2D Cattaneo for the cylinder: c/a = sqrt(1 - Q/(fP)), force control in the half-width
  const cylinder_law law(1.0, 1.0);
  const double f = 0.4, p = law.force(0.3);
  const tangential_law engine(law, f, 1.0);  // κ plays no part in 2D force control
  for (double q : {0.01, 0.3, 0.7, 0.99}) {
    dynamic_state st;
    engine.step_force(st, p, 0.0);
    engine.step_force(st, p, q * f * p);
    const auto slip = engine.slip(st);
    CHECK_THAT(slip.stick_radius / slip.contact_radius, WithinRel(std::sqrt(1 - q), 1e-10));
    CHECK_THAT(st.tangential_force, WithinRel(q * f * p, 1e-13));
    // Coulomb: |q(x)| <= f p(x), with equality in the slip zone c < |x| < a.
    for (int i = 0; i < 40; ++i) {
      const double x = slip.contact_radius * (i + 0.5) / 40;
      const double fp = f * law.pressure(x, st.lambda), qx = engine.traction(st, x);
      CHECK(std::abs(qx) <= fp * (1 + 1e-12) + 1e-15);
      if (x > slip.stick_radius * (1 + 1e-9)) CHECK_THAT(qx, WithinAbs(fp, 1e-12 * f * p));
    }
  }
}

TEST_CASE("2D rounded punch stick half-width", "[history][laws][punch]") {
  // 2D rounded punch: the stick half-width tends to the flat b as Q -> fP
  const double b = 5, r = 80;
  const rounded_punch_2d_law law(1000.0, b, r);
  const double f = 0.5, p = law.force(6.2);
  const tangential_law engine(law, f, 1.5);
  double previous = 6.2;
  for (double q : {0.3, 0.9, 0.999, 1 - 1e-9}) {
    dynamic_state st;
    engine.step_force(st, p, 0.0);
    engine.step_force(st, p, q * f * p);
    const double c = engine.slip(st).stick_radius;
    CHECK(c < previous);
    CHECK(c > b);
    // The stick half-width solves P(c) = P(a)(1 − Q/(fP)) (docs/closed_forms.md §2a).
    CHECK_THAT(law.force(c), WithinAbs(p * (1 - q), 1e-10 * p));
    previous = c;
  }
  CHECK(previous - b < 1e-2 * b);
}

TEST_CASE("Winkler engine traction", "[history][laws][winkler]") {
  // Winkler: the engine's traction equals the direct local Coulomb computation
  const double kz = 3.0, kx = 2.0, f = 0.3, zeta = 0.02, radius = 1.0;
  const winkler_law law(local_profile::paraboloid("winkler", radius), kz, kx);
  const tangential_law engine(law, f, law.compliance_ratio());
  for (double xi : {1e-4, 2e-3, 5e-3}) {
    dynamic_state st;
    engine.step_normal(st, zeta);
    engine.step_tangential(st, xi);
    const double a = law.contact_radius(zeta);
    for (int i = 0; i < 50; ++i) {
      const double x = a * (i + 0.5) / 50;
      const double p = kz * (zeta - x * x / (2 * radius));     // each spring on its own
      const double direct = std::min(kx * xi, f * p);          // stuck (k_x ξ) or sliding (f p)
      CHECK_THAT(engine.traction(st, x), WithinAbs(direct, 1e-12 * f * kz * zeta));
    }
  }
}

TEST_CASE("Tabulated Hertz Mindlin loop", "[history][laws][tabulated]") {
  // A tabulated Hertz curve reproduces the Hertz Mindlin loop to its interpolation error
  const hertz_law hertz(1.0, 1.0);
  std::vector<double> zs, fs;
  for (int i = 0; i <= 400; ++i) {
    const double z = 1.2 * std::pow(1e-4, 1 - i / 400.0);
    zs.push_back(z);
    fs.push_back(hertz.force(z));
  }
  const tabulated_law table(1.0, zs, fs);
  double interpolation = 0;  // the table's own error on F_z over the loop's range
  for (int i = 0; i <= 2000; ++i) {
    const double z = 0.2 + 0.8 * i / 2000.0;
    interpolation = std::max(interpolation, std::abs(table.force(z) - hertz.force(z)));
  }
  const double f = 0.3, kappa = 1.5, zeta = 1.0;
  const tangential_law exact(hertz, f, kappa);
  const tangential_law tabulated(table, f, kappa);
  dynamic_state a, b;
  exact.step_normal(a, zeta);
  tabulated.step_normal(b, zeta);
  double worst = 0;
  for (double xi : {0.1, 0.2, -0.2, 0.0, 0.2}) {
    exact.step_tangential(a, xi);
    tabulated.step_tangential(b, xi);
    worst = std::max(worst, std::abs(a.tangential_force - b.tangential_force));
  }
  INFO("F_z interpolation error " << interpolation << ", loop difference " << worst);
  // F_x is a sum of at most three F_z differences with weights <= 2f: |ΔF_x| <= 4f·max|ΔF_z|.
  CHECK(worst <= 4 * f * interpolation);
  CHECK(interpolation < 1e-5 * hertz.force(zeta));
}
