// SPDX-License-Identifier: MIT
// The engine on random paths: against the brute-force spring bed, Coulomb's conditions at every step, force control.
#include <algorithm>
#include <cmath>
#include <random>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <catch2/catch.hpp>

#include <elfric/history/spring_bed.hpp>
#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

#include "history_paths.hpp"

using namespace elfric;
using elfric::testing::random_path;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
const hertz_law law(1.0, 1.0);  // scaled units: E* = 1, R = 1, ζ <= 1
const double f = 0.3, kappa = 1.5;
const double force_scale = f * law.force(1.0);  // errors are reported relative to f·F_z(1)

double bed_error(int paths, std::size_t springs, std::uint64_t seed) {
  const tangential_law engine(law, f, kappa);
  std::mt19937_64 rng(seed);
  double worst = 0;
  for (int p = 0; p < paths; ++p) {
    dynamic_state st;
    spring_bed bed(law, f, kappa, 1.0, springs);
    for (const auto& v : random_path(rng, 40, f, kappa)) {
      engine.step(st, v.zeta, v.xi);
      bed.step(v.zeta, v.xi);
      worst = std::max(worst, std::abs(st.tangential_force - bed.tangential_force()) / force_scale);
    }
  }
  return worst;
}
}  // namespace

TEST_CASE("Exact engine against the spring bed", "[history][springbed]") {
  // Exact engine against the spring bed on 1000 random paths, the gap shrinking with N
  const double coarse = bed_error(1000, 250, 7), fine = bed_error(1000, 1000, 7);
  INFO("max |Fx - Fx_bed|/(f Fz(1)): N = 250: " << coarse << ", N = 1000: " << fine);
  // Measured 1.05e-4 and 1.3e-5: the midpoint bed converges like N^-1.5 here.
  CHECK(coarse < 2e-4);
  CHECK(fine < 2.5e-5);
  CHECK(fine < coarse / 4);
}

TEST_CASE("Dissipation and stored energy", "[history][springbed][energy]") {
  // Dissipation and stored energy agree with the spring bed
  const tangential_law engine(law, f, kappa);
  std::mt19937_64 rng(11);
  for (int p = 0; p < 20; ++p) {
    dynamic_state st;
    spring_bed bed(law, f, kappa, 1.0, 20000);
    double last = 0;
    for (const auto& v : random_path(rng, 40, f, kappa)) {
      engine.step(st, v.zeta, v.xi);
      bed.step(v.zeta, v.xi);
      const double scale = f * f * kappa * law.force(1.0);  // energy units: f·F·(fκζ)
      CHECK(st.dissipation >= last - 1e-14 * scale);          // never decreases (rounding aside)
      last = st.dissipation;
      CHECK_THAT(st.dissipation, WithinAbs(bed.dissipation(), 2e-4 * scale));
      CHECK_THAT(engine.stored_energy(st), WithinAbs(bed.stored_energy(), 2e-4 * scale));
    }
  }
}

TEST_CASE("Coulomb's conditions on random paths", "[history][coulomb]") {
  // Coulomb's conditions at every step of random paths
  const tangential_law engine(law, f, kappa);
  std::mt19937_64 rng(3);
  for (int p = 0; p < 100; ++p) {
    dynamic_state st;
    for (const auto& v : random_path(rng, 40, f, kappa)) {
      engine.step(st, v.zeta, v.xi);
      const double fz = law.force(st.lambda);
      REQUIRE(std::abs(st.tangential_force) <= f * fz * (1 + 1e-14));
      const auto slip = engine.slip(st);
      const double a = slip.contact_radius, p0 = law.pressure(0.0, st.lambda);
      CHECK(slip.stick_radius <= a);
      CHECK_THAT(slip.stick_radius, WithinRel(law.contact_radius(slip.stick_level), 1e-15));
      for (int i = 0; i < 64; ++i) {
        const double x = a * (i + 0.5) / 64;
        const double q = engine.traction(st, x), fp = f * law.pressure(x, st.lambda);
        CHECK(std::abs(q) <= fp + 1e-14 * f * p0);
        if (slip.direction != 0 && x > slip.stick_radius * (1 + 1e-9))  // slip zone: q = ±f p
          CHECK_THAT(q, WithinAbs(slip.direction * fp, 1e-12 * f * p0));
      }
      // ∫ q dA = F_x: the traction query against the force bookkeeping. Between consecutive
      // band radii q is smooth but for a square-root edge at the upper end, which the
      // substitution r = hi − (hi − lo)t² removes; then Gauss–Kronrod converges fast.
      std::vector<double> edges{0.0};
      for (std::size_t j = 1; j < st.bands.size(); ++j) edges.push_back(law.contact_radius(st.bands[j].level));
      edges.push_back(a);
      double integral = 0;
      for (std::size_t k = 0; k + 1 < edges.size(); ++k) {
        const double lo = edges[k], hi = edges[k + 1];
        if (!(hi > lo)) continue;
        const auto ring = [&](double t) {
          const double r = hi - (hi - lo) * t * t;
          return 2 * M_PI * r * engine.traction(st, r) * 2 * (hi - lo) * t;
        };
        integral += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(ring, 0.0, 1.0, 8, 1e-15);
      }
      CHECK_THAT(integral, WithinAbs(st.tangential_force, 1e-12 * f * fz));
    }
  }
}

TEST_CASE("Force and displacement control agree", "[history][force]") {
  // Force control and displacement control reach the same states
  const tangential_law engine(law, f, kappa);
  std::mt19937_64 rng(5);
  int compared = 0;
  for (int p = 0; p < 200; ++p) {
    dynamic_state by_xi, by_force;
    for (const auto& v : random_path(rng, 40, f, kappa)) {
      const auto r = engine.step(by_xi, v.zeta, v.xi);
      if (r.regime == step_regime::gross_slip) break;  // force control cannot express sliding
      engine.step_force(by_force, law.force(by_xi.lambda), by_xi.tangential_force);
      // ζ from the inverse law (1 ulp), ξ from a bracketed root: 1e-10 of the slip scale.
      REQUIRE_THAT(by_force.lambda, WithinRel(by_xi.lambda, 1e-14));
      REQUIRE_THAT(by_force.xi, WithinAbs(by_xi.xi, 1e-10 * f * kappa));
      REQUIRE_THAT(by_force.tangential_force, WithinAbs(by_xi.tangential_force, 1e-12 * force_scale));
      ++compared;
    }
  }
  CHECK(compared > 500);  // vertices before the first gross slip of each path
}

TEST_CASE("Force control beyond sliding", "[history][force]") {
  // Force control beyond sliding is an error that says so
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step_force(st, 1.0, 0.0);
  CHECK_THROWS_AS(engine.step_force(st, 1.0, f * 1.0), model_error);
  CHECK_THROWS_WITH(engine.step_force(st, 1.0, 0.5), Catch::Contains("the contact slides"));
  CHECK_THROWS_AS(engine.step_force(st, std::nan(""), 0.0), invalid_parameter);
  CHECK(st.tangential_force == 0);  // a refused step leaves the state alone
}

TEST_CASE("Proportional loading", "[history][proportional]") {
  // Proportional loading: no slip below f, the paper's eqs. (12)-(13)
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step_force(st, 0.2, 0.0);
  const double zeta0 = st.lambda, tan_beta = 0.2;
  engine.step_proportional(st, 0.9, tan_beta);
  CHECK(engine.slip(st).direction == 0);  // fully stuck
  CHECK_THAT(st.xi, WithinRel(kappa * tan_beta * (st.lambda - zeta0), 1e-10));  // (12): Δξ = κ tanβ Δζ
  for (double x : {0.0, 0.3, 0.6}) {  // (13): q − q0 = tanβ (p − p0)
    const double expected = tan_beta * (law.pressure(x, st.lambda) - law.pressure(x, zeta0));
    CHECK_THAT(engine.traction(st, x), WithinAbs(expected, 1e-12));
  }
}

TEST_CASE("Masing cycle and normal cycles", "[history][cycle]") {
  // A Masing cycle returns exactly to its state, and normal cycles at xi = 0 dissipate nothing
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step_normal(st, 0.8);
  engine.step_tangential(st, 0.1);
  const auto after_loading = st;
  engine.step_tangential(st, -0.1);
  engine.step_tangential(st, 0.1);
  REQUIRE(st.bands.size() == after_loading.bands.size());
  for (std::size_t j = 0; j < st.bands.size(); ++j) {
    CHECK_THAT(st.bands[j].level, WithinAbs(after_loading.bands[j].level, 1e-16));
    CHECK(st.bands[j].weight == after_loading.bands[j].weight);
  }
  CHECK_THAT(st.tangential_force, WithinAbs(after_loading.tangential_force, 1e-16));

  dynamic_state normal;
  for (int i = 0; i < 10; ++i) {
    engine.step_normal(normal, 1.0);
    engine.step_normal(normal, 0.1);
  }
  CHECK(normal.dissipation == 0);
  CHECK(normal.tangential_force == 0);
}
