// SPDX-License-Identifier: MIT
// The vector spring bed: the scalar bed on collinear paths, Coulomb and dissipation on random 2D walks, exact turning points.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>

#include <elfric/history/spring_bed.hpp>
#include <elfric/history/vector_spring_bed.hpp>

#include "../law_samples.hpp"

using namespace elfric;

namespace {
constexpr double f = 0.3, kappa = 1.2;

/// Random 2D walk through (ζ, ξ) in units of ζ_max and fκζ_max, with separations.
template <class Step>
void random_walk(std::uint64_t seed, double zeta_max, int steps, Step step) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> zeta(-0.1, 1.0), d(-0.6, 0.6);
  vec2 xi{};
  for (int k = 0; k < steps; ++k) {
    xi += f * kappa * zeta_max * vec2{d(rng), d(rng)};
    step(std::min(zeta(rng), 1.0) * zeta_max, xi);
  }
}
}  // namespace

TEMPLATE_TEST_CASE("Vector bed Coulomb and dissipation", "", hertz_law, power_law, cone_law, flat_punch_law,
                   rounded_punch_law) {
  // Every axisymmetric law with a finite approach: |F| <= f F_z after every step, no step
  // dissipates a negative amount, on random walks that also separate the bodies.
  for (const auto& law : test::law_samples<TestType>::make()) {
    const double zeta_max = 1.0;
    vector_spring_bed bed(law, f, kappa, zeta_max, 64);
    double before = 0;
    random_walk(5, zeta_max, 60, [&](double z, vec2 xi) {
      bed.step(z, xi);
      // Its own springs' normal force (F_z up to the discretisation) bounds |F| spring by spring.
      REQUIRE(norm(bed.tangential_force()) <= f * bed.normal_force() * (1 + 1e-12) + 1e-300);
      REQUIRE(bed.dissipation() >= before - 1e-15 * std::abs(before));
      before = bed.dissipation();
    });
  }
}

TEST_CASE("Vector bed equals the scalar bed") {
  // Vector bed equals the scalar bed on collinear paths
  // The same springs along a direction at 50°: the vector segment reduces to the scalar
  // clip, so forces and dissipation agree to rounding (not bit for bit: norms are taken).
  const hertz_law law(1.0, 1.0);
  const vec2 e{std::cos(0.87), std::sin(0.87)};
  vector_spring_bed vec(law, f, kappa, 1.0, 200);
  spring_bed scalar(law, f, kappa, 1.0, 200);
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> zeta(0.05, 1.0), d(-0.5, 0.5);
  double xi = 0;
  for (int k = 0; k < 200; ++k) {
    xi += f * kappa * d(rng);
    const double z = zeta(rng);
    vec.step(z, xi * e);
    scalar.step(z, xi);
    const double unit = f * law.force(1.0);
    REQUIRE(norm(vec.tangential_force() - scalar.tangential_force() * e) <= 1e-13 * unit);
    REQUIRE(std::abs(vec.dissipation() - scalar.dissipation()) <= 1e-12 * unit * f * kappa + 1e-13 * scalar.dissipation());
  }
}

TEST_CASE("Vector bed turning points hit exactly") {
  // A cycle ±A in a direction at 120° at fixed ζ, repeated: from the second cycle on every
  // vertex returns the same force (Masing: a closed cycle's memory is erased) and each cycle
  // dissipates the same; the turning points are hit exactly.
  const hertz_law law(1.0, 1.0);
  const vec2 e{std::cos(2.1), std::sin(2.1)};
  vector_spring_bed bed(law, f, kappa, 1.0, 100);
  bed.step(1.0, {});
  const double a = 0.4 * f * kappa;
  std::vector<vec2> second;
  std::vector<double> per_cycle;
  for (int c = 0; c < 3; ++c) {
    const double d0 = bed.dissipation();
    for (int k = 0; k < 8; ++k) {
      constexpr double level[8] = {0.5, 1, 0.5, 0, -0.5, -1, -0.5, 0};  // turning points ±a exactly
      bed.step(1.0, level[k] * a * e);
      if (c == 1) second.push_back(bed.tangential_force());
      if (c == 2) REQUIRE(norm(bed.tangential_force() - second[static_cast<std::size_t>(k)]) <= 1e-13 * f * law.force(1.0));
    }
    per_cycle.push_back(bed.dissipation() - d0);
  }
  CHECK(per_cycle[2] == Approx(per_cycle[1]).epsilon(1e-12));
  CHECK(per_cycle[1] > 0);
}
