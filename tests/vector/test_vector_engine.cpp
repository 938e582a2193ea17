// SPDX-License-Identifier: MIT
// The two-component engine: the scalar engine on collinear paths, Walton's no-slip regime, Coulomb and dissipation on random 2D walks, stick loops, refused input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <elfric/history/tangential_law.hpp>
#include <elfric/history/vector_tangential_law.hpp>

#include "../law_samples.hpp"

using namespace elfric;

namespace {
constexpr double f = 0.3, kappa = 1.2;

static_assert(std::is_trivially_copyable_v<fixed_vector_state<8>>);
static_assert(sizeof(fixed_vector_bands<16>) == 48 * 16 + 8);  // as vector_bands.hpp says

/// A scale of the law's load parameter: the middle of its sample values.
template <class L>
double zeta_scale(const L& law) {
  const auto lambdas = test::sample_lambdas(law);
  return lambdas[lambdas.size() / 2];
}

/// A random collinear walk in units of ζ_max and fκζ_max, with separations, zero steps
/// (the same vertex twice) and turning points hit exactly (back to an earlier vertex).
std::vector<std::pair<double, double>> collinear_walk(std::uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> zeta(-0.1, 1.0), d(-0.6, 0.6), u(0, 1);
  std::vector<std::pair<double, double>> out;
  double xi = 0;
  for (int k = 0; k < steps; ++k) {
    const double r = u(rng);
    if (r < 0.1 && !out.empty()) {
      out.push_back(out.back());  // a zero step
    } else if (r < 0.25 && out.size() >= 2) {
      out.push_back({out.back().first, out[out.size() - 2].second});  // back to the last turning point
      xi = out.back().second;
    } else if (r < 0.4 && !out.empty()) {
      xi += d(rng);
      out.push_back({out.back().first, xi});  // a tangential step at constant ζ
    } else {
      xi += d(rng);
      out.push_back({std::min(zeta(rng), 1.0), xi});
    }
  }
  return out;
}

/// The component of v along the axis (0: x, 1: y) and the other one.
double along(vec2 v, int axis) { return axis == 0 ? v.x : v.y; }
double across(vec2 v, int axis) { return axis == 0 ? v.y : v.x; }

template <class Scalar, class Vector>
void require_same(const Scalar& sc, const Vector& ve, int axis) {
  REQUIRE(ve.lambda == sc.lambda);
  REQUIRE(along(ve.tangential_force, axis) == sc.tangential_force);
  REQUIRE(across(ve.tangential_force, axis) == 0);
  REQUIRE(ve.dissipation == sc.dissipation);
  REQUIRE(ve.top_width == sc.top_width);
  REQUIRE(ve.top_span == sc.top_span);
  REQUIRE(ve.bands.size() == sc.bands.size());
  for (std::size_t j = 0; j < sc.bands.size(); ++j) {
    INFO("band " << j);
    REQUIRE(ve.bands[j].level == sc.bands[j].level);
    REQUIRE(along(ve.bands[j].weight, axis) == sc.bands[j].weight);
    REQUIRE(across(ve.bands[j].weight, axis) == 0);
    if (j + 1 < sc.bands.size()) REQUIRE(ve.bands[j].force_span == sc.bands[j].force_span);
    REQUIRE(along(ve.bands[j].force_below, axis) == sc.bands[j].force_below);
  }
}

template <class L, class ScalarState, class VectorState>
void collinear_run(const L& law, std::uint64_t seed, int axis = 0) {
  const tangential_law scalar(law, f, kappa);
  const vector_tangential_law vector(law, f, kappa);
  const double zeta_max = zeta_scale(law), delta = f * kappa * zeta_max;
  ScalarState sc;
  VectorState ve;
  int k = 0;
  for (const auto& [z, xi] : collinear_walk(seed, 300)) {
    INFO(law.name() << ", seed " << seed << ", step " << k++ << " to zeta = " << z * zeta_max << ", xi = " << xi * delta);
    scalar.step(sc, z * zeta_max, xi * delta);
    vector.step(ve, z * zeta_max, axis == 0 ? vec2{xi * delta, 0} : vec2{0, xi * delta});
    require_same(sc, ve, axis);
  }
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("Vector engine: collinear bits", "[vector][engine]", test::all_laws) {
  // On paths along x (ξ_y = 0) the vector engine performs the scalar engine's operations:
  // λ, F, every band's level, weight and spans and the dissipation agree to the last bit, for
  // every law with a finite approach, with fixed storage (4 bands: merges on most steps) and
  // dynamic storage, through separations, zero steps and turning points hit exactly. Along y
  // (ξ_x = 0) too: the algebra multiplies by the zero component and adds it, which is exact.
  using L = TestType;
  if constexpr (L::has_finite_approach) {
    for (const L& law : test::law_samples<L>::make()) {
      for (std::uint64_t seed : {1u, 2u, 3u}) {
        collinear_run<L, dynamic_state, dynamic_vector_state>(law, seed);
        collinear_run<L, fixed_state<4>, fixed_vector_state<4>>(law, seed);
        collinear_run<L, dynamic_state, dynamic_vector_state>(law, seed, 1);
      }
    }
  }
}

TEST_CASE("Vector engine: collinear extremes") {
  // The checked build's extreme paths (tests/engine/test_checked_items.cpp) along x: a fall
  // from 1e100 to 1 inside the top band, a slip front 1e-300 below λ = 1 followed by loading
  // (the band narrower than its level's ulp joins the one below), loading to subnormal ζ at
  // the stick limit (the weight clamped to f). The scalar engine's rules, bit for bit.
  const hertz_law law(1.0, 1.0);
  const tangential_law scalar(law, f, kappa);
  const vector_tangential_law vector(law, f, kappa);
  using path = std::vector<std::pair<double, double>>;
  std::vector<path> paths{{{1e100, 0.1 * kappa * 1e100}, {1.0, 0.1 * kappa}},
                          {{1.0, 0.0}, {1.0, f * kappa * 1e-300}, {2.0, f * kappa * 1e-300}},
                          {{1.0, 0.0}, {1.0, -f * kappa * 1e-300}, {2.0, -f * kappa * 1e-300}}};
  for (double z : {1e-310, 3e-311, 7.7e-312, 1e-315, 5e-320}) paths.push_back({{z, f * kappa * z}});
  for (std::size_t p = 0; p < paths.size(); ++p) {
    dynamic_state sc;
    dynamic_vector_state ve;
    fixed_state<4> scf;
    fixed_vector_state<4> vef;
    for (const auto& [z, xi] : paths[p]) {
      INFO("path " << p << ", step to zeta = " << z << ", xi = " << xi);
      scalar.step(sc, z, xi);
      vector.step(ve, z, vec2{xi, 0});
      require_same(sc, ve, 0);
      scalar.step(scf, z, xi);
      vector.step(vef, z, vec2{xi, 0});
      require_same(scf, vef, 0);
    }
  }
}

TEST_CASE("Vector engine: rotated collinear") {
  // Along a direction at 50° the engine is the rotated scalar engine to rounding: F within
  // 1e-14 fF_z of F_scalar·e and dissipation within 1e-13 relative (norms and the quadratic
  // walk round where the x-axis path computes exactly).
  const hertz_law law(1.0, 1.0);
  const vec2 e{std::cos(0.87), std::sin(0.87)};
  const tangential_law scalar(law, f, kappa);
  const vector_tangential_law vector(law, f, kappa);
  dynamic_state sc;
  dynamic_vector_state ve;
  const double delta = f * kappa;
  double worst_force = 0, worst_diss = 0;
  for (const auto& [z, xi] : collinear_walk(7, 300)) {
    scalar.step(sc, z, xi * delta);
    vector.step(ve, z, xi * delta * e);
    const double unit = f * law.force(std::max(z, 1e-3));
    worst_force = std::max(worst_force, norm(ve.tangential_force - sc.tangential_force * e) / unit);
    worst_diss = std::max(worst_diss, std::abs(ve.dissipation - sc.dissipation) / std::max(sc.dissipation, 1e-300));
  }
  CHECK(worst_force <= 1e-14);
  CHECK(worst_diss <= 1e-13);
}

TEST_CASE("Vector engine: Walton no slip") {
  // Walton's regime (every segment |Δξ| <= fκΔζ, ζ rising): nothing slips, and the engine
  // gives the closed form F = Σ_k Δξ_k [F_z(ζ_k+1) − F_z(ζ_k)]/(κΔζ_k) of ∫ k_t dξ along the
  // straight segments, to 1e-15 fF_z, with no dissipation, along a curved path.
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  fixed_vector_state<16> st;
  vec2 exact{}, xi{};
  double zeta = 0;
  for (int k = 1; k <= 40; ++k) {
    const double z = k / 40.0, dz = z - zeta;
    const vec2 dxi = 0.9 * f * kappa * dz * vec2{std::cos(0.3 * k), std::sin(0.3 * k)};
    xi += dxi;
    const auto r = vector.step(st, z, xi);
    CHECK(r.regime == step_regime::stuck);
    exact += ((law.force(z) - law.force(zeta)) / (kappa * dz)) * dxi;
    zeta = z;
    REQUIRE(norm(st.tangential_force - exact) <= 1e-15 * f * law.force(z));
  }
  CHECK(st.dissipation == 0);
}

TEMPLATE_LIST_TEST_CASE("Vector engine: Coulomb, D >= 0", "[vector][engine]", test::all_laws) {
  // On random 2D walks (with separations) for every law with a finite approach:
  // |F| <= fF_z (1 + 1e-12) and |w_j| <= f (1 + 1e-15) after every step, no step
  // dissipates a negative amount, fixed (6 bands) and dynamic storage.
  using L = TestType;
  if constexpr (L::has_finite_approach) {
    for (const L& law : test::law_samples<L>::make()) {
      const vector_tangential_law vector(law, f, kappa);
      const double zeta_max = zeta_scale(law), delta = f * kappa * zeta_max;
      fixed_vector_state<6> fixed;
      dynamic_vector_state dynamic;
      std::mt19937_64 rng(17);
      std::uniform_real_distribution<double> zeta(-0.1, 1.0), d(-0.6, 0.6), u(0, 1);
      vec2 xi{};
      double z = 0.5;
      for (int k = 0; k < 300; ++k) {
        xi += delta * vec2{d(rng), d(rng)};
        if (u(rng) < 0.7) z = std::min(zeta(rng), 1.0);  // else a tangential step
        const double d0 = fixed.dissipation, d1 = dynamic.dissipation;
        vector.step(fixed, z * zeta_max, xi);
        vector.step(dynamic, z * zeta_max, xi);
        const double fz = law.force(std::max(z * zeta_max, 0.0));
        INFO(law.name() << ", step " << k);
        REQUIRE(norm(fixed.tangential_force) <= f * fz * (1 + 1e-12));
        REQUIRE(norm(dynamic.tangential_force) <= f * fz * (1 + 1e-12));
        REQUIRE(fixed.dissipation >= d0);
        REQUIRE(dynamic.dissipation >= d1);
        for (std::size_t j = 0; j < dynamic.bands.size(); ++j) REQUIRE(norm(dynamic.bands[j].weight) <= f * (1 + 1e-15));
        for (std::size_t j = 0; j < fixed.bands.size(); ++j) REQUIRE(norm(fixed.bands[j].weight) <= f * (1 + 1e-15));
      }
    }
  }
}

TEST_CASE("Vector engine: stick loops") {
  // After a history with rotating slip, a closed loop that stays inside the stick limit —
  // up in ζ along a curve with |dξ| <= 0.8 fκ dζ, then back down the same vertices — returns
  // the start force to 1e-14 fF_z and dissipates nothing (< 1e-15 fF_z δ: the rounding of
  // the cut's carried slip against Δξ).
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  dynamic_vector_state st;
  const double delta = f * kappa;
  vector.step(st, 0.6, {0, 0});
  vector.step(st, 0.6, {0.3 * delta, 0});
  vector.step(st, 0.6, {0.3 * delta, 0.3 * delta});
  vector.step(st, 0.6, {0.1 * delta, 0.35 * delta});
  const vec2 start = st.tangential_force, x0 = st.xi;
  const double d0 = st.dissipation;
  std::vector<std::pair<double, vec2>> up;
  vec2 xi = st.xi;
  for (int k = 1; k <= 10; ++k) {
    xi += 0.8 * f * kappa * 0.03 * vec2{std::cos(0.5 * k), std::sin(0.5 * k)};
    up.push_back({0.6 + 0.03 * k, xi});
  }
  for (const auto& [z, x] : up) vector.step(st, z, x);
  for (std::size_t k = up.size() - 1; k-- > 0;) vector.step(st, up[k].first, up[k].second);
  vector.step(st, 0.6, x0);
  CHECK(norm(st.tangential_force - start) <= 1e-14 * f * law.force(0.6));
  CHECK(st.dissipation - d0 <= 1e-15 * f * law.force(0.6) * delta);
}

TEST_CASE("Vector engine: refused input") {
  // Non-finite ζ or ξ, and a ξ infinitely far from the current one, are refused with
  // invalid_parameter (laws/errors.hpp) and leave the state unchanged byte for byte.
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  fixed_vector_state<8> st;
  vector.step(st, 0.5, {0.01, 0.02});
  vector.step(st, 0.4, {-0.02, 0.03});
  vector.step(st, 0.4, {1e308, 0.03});
  const auto before = st;
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  CHECK_THROWS_AS(vector.step(st, nan, {0, 0}), invalid_parameter);
  CHECK_THROWS_AS(vector.step(st, inf, {0, 0}), invalid_parameter);
  CHECK_THROWS_AS(vector.step(st, 0.5, {nan, 0}), invalid_parameter);
  CHECK_THROWS_AS(vector.step(st, 0.5, {0, inf}), invalid_parameter);
  CHECK_THROWS_AS(vector.step(st, 0.5, {-1e308, 0}), invalid_parameter);  // Δξ overflows
  CHECK(std::memcmp(&before, &st, sizeof st) == 0);
}
