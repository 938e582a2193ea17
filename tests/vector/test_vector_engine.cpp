// SPDX-License-Identifier: MIT
// The two-component engine: the scalar engine on collinear paths, Walton's no-slip regime, Coulomb and dissipation on random 2D walks, stick loops, refused input.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>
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

TEST_CASE("Vector engine: subnormal scale") {
  // A 2D walk scaled by 2^-1040: |R| and the front's quadratic are subnormal there (the root's
  // scale 1/unit would overflow), and the walk must find the fronts of the unscaled walk: the
  // same bands, with levels and weights equal to the subnormals' precision (2^-34 relative).
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  const double tiny = 0x1p-1040, delta = f * kappa;
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> zeta(0.3, 1.0), d(-0.5, 0.5);
  dynamic_vector_state unit, scaled;
  vec2 xi{};
  double zeta1 = 1.0;
  for (int k = 0; k < 200; ++k) {
    INFO("step " << k);
    if (k % 3 != 0) zeta1 = zeta(rng);  // every third step tangential, at constant ζ
    xi += delta * vec2{d(rng), d(rng)};
    vector.step(unit, zeta1, xi);
    vector.step(scaled, tiny * zeta1, tiny * xi);
    REQUIRE(scaled.bands.size() == unit.bands.size());
    for (std::size_t j = 0; j < unit.bands.size(); ++j) {
      INFO("band " << j);
      CHECK(std::abs(scaled.bands[j].level / tiny - unit.bands[j].level) <= 1e-7);
      CHECK(norm(scaled.bands[j].weight - unit.bands[j].weight) <= 1e-7 * f);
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

TEST_CASE("Vector engine: separation independent of the cut") {
  // A segment from contact to apart (ζ1 < 0) moves the contact only until ζ = 0: the same
  // dissipation as with a vertex where it crosses ζ = 0, in a direction off the axes.
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa, true);
  for (const vec2 xi1 : {vec2{0.3, -0.1}, vec2{0.02, 0.04}, vec2{-0.2, 0.25}}) {
    dynamic_vector_state straight, cut;
    for (auto* st : {&straight, &cut}) {
      vector.step(*st, 0.5, vec2{0.1, 0.05});
      vector.step(*st, 0.7, vec2{0.02, -0.03});
    }
    vector.step(straight, -0.2, xi1);
    vector.step(cut, 0.0, vec2{0.02, -0.03} + (0.7 / 0.9) * (xi1 - vec2{0.02, -0.03}));
    vector.step(cut, -0.2, xi1);
    INFO("xi1 = " << xi1.x << ", " << xi1.y);
    CHECK(std::abs(straight.dissipation - cut.dissipation) <= 1e-12 * cut.dissipation);
  }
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
  // The inputs are tested together (detail::all_finite); the refusal names the bad one.
  const auto named = [&](double zeta, vec2 xi) -> std::string {
    try {
      vector.step(st, zeta, xi);
    } catch (const invalid_parameter& e) {
      return e.parameter();
    }
    return "accepted";
  };
  CHECK(named(nan, {nan, nan}) == "zeta");
  CHECK(named(0.5, {-1e308, nan}) == "xi_x");
  CHECK(named(0.5, {0, -inf}) == "xi_y");
  CHECK(named(0.5, {0, 1e308}) == "accepted");
  CHECK(named(0.5, {0, -1e308}) == "xi_y");  // Δξ_y overflows
}

// ---- force control (history/vector_force_control.hpp) -------------------------------------

namespace {
/// The scalar coincidence program (tests/engine/test_coincidence.cpp), (F_z/P0, F_x/(f P0)):
/// a turning point at +0.5 reached three times, F_x = 0, repeated vertices (zero steps), F_z
/// away and back to the same value, +0.5 again after a normal excursion; then apart and back.
const std::vector<std::pair<double, double>> coincidence_forces = {
    {1, 0},   {1, 0.5},   {1, -0.5}, {1, 0.5},  {1, 0.2},    {1, 0.5},  {1, 0.5},  {1, 0},
    {1, 0},   {0.7, 0.3}, {1, 0.3},  {1, -0.5}, {1.3, -0.5}, {1, -0.5}, {1, 0.5},  {1, -0.5},
    {0.7, 0}, {1, 0.5},   {0.7, 0},  {1, 0.5},  {1, 0.2},    {1, 0.5},  {0, 0},    {1, 0.4}};

template <class L, class ScalarState, class VectorState>
void collinear_force_run(const L& law, int axis) {
  const tangential_law scalar(law, f, kappa);
  const vector_tangential_law vector(law, f, kappa);
  const double p0 = law.force(zeta_scale(law));
  ScalarState sc;
  VectorState ve;
  std::vector<std::pair<double, double>> program = coincidence_forces;
  program.push_back({1, 2});  // the sliding limit from inside: the largest double below fF_z
  program.push_back({1, -2});
  for (const auto& [fz_share, fx_share] : program) {
    const double fz = fz_share * p0;
    const double fx = std::abs(fx_share) == 2 ? std::copysign(std::nextafter(f * fz, 0.0), fx_share) : fx_share * f * fz;
    INFO(law.name() << ", force control to (" << fz << ", " << fx << ") along " << (axis == 0 ? "x" : "y"));
    const step_result rs = scalar.step_force(sc, fz, fx);
    const vector_step_result rv = vector.step_force(ve, fz, axis == 0 ? vec2{fx, 0} : vec2{0, fx});
    REQUIRE(rv.regime == rs.regime);
    REQUIRE(along(ve.xi, axis) == sc.xi);
    REQUIRE(across(ve.xi, axis) == 0);
    require_same(sc, ve, axis);
  }
}

/// The end force of every step of a random 2D displacement walk (ζ > 0, no gross slip), fed
/// back as force control from the same start state: the worst |Δξ_force − Δξ_displacement|/δ
/// and |F_force − F_displacement|/(fF_z) where |F| < (1 − 1e-4) fF_z, and the worst Δξ error
/// nearer the limit (down to 1e-7 of it; there dξ/dF grows without bound).
struct round_trip_errors {
  double xi, force, xi_near_limit;
};
template <class L, class S>
round_trip_errors round_trip(const L& law, std::uint64_t seed) {
  const vector_tangential_law vector(law, f, kappa);
  const double zeta_max = zeta_scale(law), delta = f * kappa * zeta_max;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> zeta(0.05, 1.0), d(-0.4, 0.4), u(0, 1);
  S st;
  vec2 xi{};
  double z = 0.5, worst_xi = 0, worst_f = 0, worst_near = 0;
  for (int k = 0; k < 300; ++k) {
    xi += delta * vec2{d(rng), d(rng)};
    if (u(rng) < 0.6) z = zeta(rng);  // else a tangential step
    S by_force = st;
    const vector_step_result r = vector.step(st, z * zeta_max, xi);
    const double fz = law.force(z * zeta_max);
    if (r.regime == step_regime::gross_slip || !(norm(st.tangential_force) < (1 - 1e-7) * f * fz)) continue;
    const vec2 xi0 = by_force.xi;
    vector.step_force(by_force, fz, st.tangential_force);
    INFO(law.name() << ", step " << k);
    REQUIRE(std::abs(by_force.lambda - st.lambda) <= 1e-14 * st.lambda);  // approach(F_z(ζ)) is ζ to rounding
    const double xi_error = norm((by_force.xi - xi0) - (st.xi - xi0)) / delta;
    if (norm(st.tangential_force) < (1 - 1e-4) * f * fz) {
      worst_xi = std::max(worst_xi, xi_error);
      worst_f = std::max(worst_f, norm(by_force.tangential_force - st.tangential_force) / (f * fz));
    } else {
      worst_near = std::max(worst_near, xi_error);
    }
  }
  return {worst_xi, worst_f, worst_near};
}

/// Force orbits F = f F_z(t) (a cos t, b sin t) with F_z(t) = P0 (1 + c sin 3t): three cycles
/// of 64 vertices after a straight load; F reached to 1e-12 fF_z, |F| <= fF_z(1 + 1e-12), no
/// step dissipates a negative amount.
template <class L, class S>
void force_orbit(const L& law, double a, double b, double c) {
  const vector_tangential_law vector(law, f, kappa);
  const double p0 = law.force(zeta_scale(law));
  S st;
  vector.step_force(st, p0, {});
  for (int k = 0; k <= 3 * 64; ++k) {
    const double t = 2 * M_PI * k / 64, fz = p0 * (1 + c * std::sin(3 * t));
    const vec2 target = f * fz * vec2{a * std::cos(t), b * std::sin(t)};
    const double d0 = st.dissipation;
    vector.step_force(st, fz, target);
    INFO(law.name() << ", orbit " << a << " x " << b << ", vertex " << k);
    REQUIRE(norm(st.tangential_force - target) <= 1e-12 * f * fz);
    REQUIRE(norm(st.tangential_force) <= f * fz * (1 + 1e-12));
    REQUIRE(st.dissipation >= d0);
  }
}
}  // namespace

TEMPLATE_LIST_TEST_CASE("Vector force: collinear", "[vector][force]", test::all_laws) {
  // Force control with every force along x (or along y) is the scalar step_force to the last
  // bit on the scalar coincidence program (a turning point reached exactly three times, F_z
  // back to the same value, zero steps, F = 0, apart at F_z = 0 and back, the sliding limit
  // from inside): regime, ξ, λ, F, every band and the dissipation, for every law with a
  // finite approach, dynamic storage and 4 fixed bands (merging).
  using L = TestType;
  if constexpr (L::has_finite_approach) {
    for (const L& law : test::law_samples<L>::make()) {
      collinear_force_run<L, dynamic_state, dynamic_vector_state>(law, 0);
      collinear_force_run<L, fixed_state<4>, fixed_vector_state<4>>(law, 0);
      collinear_force_run<L, dynamic_state, dynamic_vector_state>(law, 1);
      collinear_force_run<L, fixed_state<4>, fixed_vector_state<4>>(law, 1);
    }
  }
}

TEMPLATE_LIST_TEST_CASE("Vector force: round trip", "[vector][force]", test::all_laws) {
  // The end force of each step of a random 2D displacement walk, fed back as force control
  // from the same start, gives that step's Δξ to 1e-12 δ and its force to 1e-12 fF_z where
  // |F| < (1 − 1e-4) fF_z; within 1e-4 of sliding (down to 1e-7) Δξ to 1e-10 δ: there dξ/dF
  // grows without bound (the front nears ζ = 0) and the force's rounding is amplified.
  using L = TestType;
  if constexpr (L::has_finite_approach) {
    for (const L& law : test::law_samples<L>::make()) {
      for (std::uint64_t seed : {3u, 4u}) {
        for (const round_trip_errors& e : {round_trip<L, dynamic_vector_state>(law, seed),
                                           round_trip<L, fixed_vector_state<16>>(law, seed)}) {
          INFO(law.name() << ", seed " << seed << ": xi " << e.xi << ", F " << e.force << ", xi near the limit "
                          << e.xi_near_limit);
          CHECK(e.xi <= 1e-12);
          CHECK(e.force <= 1e-12);
          CHECK(e.xi_near_limit <= 1e-10);
        }
      }
    }
  }
}

TEMPLATE_LIST_TEST_CASE("Vector force: orbits", "[vector][force]", test::all_laws) {
  // Circular and elliptic force orbits inside the cone (radius 0.3 and 0.9 of fF_z, ellipse
  // 0.8 × 0.3 with F_z varying by ±20 %): the target reached, Coulomb, no negative step
  // dissipation, dynamic storage and 6 fixed bands.
  using L = TestType;
  if constexpr (L::has_finite_approach) {
    for (const L& law : test::law_samples<L>::make()) {
      force_orbit<L, dynamic_vector_state>(law, 0.3, 0.3, 0);
      force_orbit<L, dynamic_vector_state>(law, 0.9, 0.9, 0);
      force_orbit<L, dynamic_vector_state>(law, 0.8, 0.3, 0.2);
      force_orbit<L, fixed_vector_state<6>>(law, 0.9, 0.9, 0);
      force_orbit<L, fixed_vector_state<6>>(law, 0.8, 0.3, 0.2);
    }
  }
}

TEST_CASE("Vector force: Walton loops") {
  // After rotating slip, a closed force loop inside Walton's no-slip regime — F_z up with
  // |dF| <= 0.8 f dF_z along a curve, then back down the same force vertices — returns the
  // start ξ to 1e-14 δ and the start force to 1e-15 fF_z, and dissipates nothing.
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  const double delta = f * kappa, p0 = law.force(0.6);
  for (int storage = 0; storage < 2; ++storage) {
    dynamic_vector_state dynamic;
    fixed_vector_state<16> fixed;
    const auto run = [&](auto& st) {
      vector.step_force(st, p0, {});
      vector.step_force(st, p0, {0.5 * f * p0, 0});
      vector.step_force(st, p0, {0.4 * f * p0, 0.6 * f * p0});
      vector.step_force(st, p0, {-0.1 * f * p0, 0.3 * f * p0});
      const vec2 start = st.tangential_force, x0 = st.xi;
      const double d0 = st.dissipation;
      std::vector<std::pair<double, vec2>> up{{p0, start}};
      vec2 force = start;
      for (int k = 1; k <= 10; ++k) {
        const double fz = law.force(0.6 + 0.03 * k);
        force += 0.8 * f * (fz - up.back().first) * vec2{std::cos(0.5 * k), std::sin(0.5 * k)};
        up.push_back({fz, force});
      }
      for (std::size_t k = 1; k < up.size(); ++k)
        REQUIRE(vector.step_force(st, up[k].first, up[k].second).regime == step_regime::stuck);
      for (std::size_t k = up.size() - 1; k-- > 0;) vector.step_force(st, up[k].first, up[k].second);
      INFO("force error " << norm(st.tangential_force - start) / (f * p0) << " fFz");
      CHECK(norm(st.tangential_force - start) <= 1e-15 * f * p0);
      CHECK(norm(st.xi - x0) <= 1e-14 * delta);
      CHECK(st.dissipation == d0);
    };
    if (storage == 0) run(dynamic);
    else run(fixed);
  }
}

TEST_CASE("Vector force: refused input") {
  // Non-finite or negative F_z and non-finite F are invalid_parameter; |F| >= fF_z, F != 0
  // at F_z = 0 and a ξ beyond the range of double are model_error; each leaves the state
  // unchanged byte for byte.
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  fixed_vector_state<8> st;
  vector.step(st, 0.5, {0.01, 0.02});
  vector.step(st, 0.4, {-0.02, 0.03});
  const double p = law.force(0.4), nan = std::numeric_limits<double>::quiet_NaN(),
               inf = std::numeric_limits<double>::infinity();
  const auto before = st;
  CHECK_THROWS_AS(vector.step_force(st, nan, {0, 0}), invalid_parameter);
  CHECK_THROWS_AS(vector.step_force(st, inf, {0, 0}), invalid_parameter);
  CHECK_THROWS_AS(vector.step_force(st, -1.0, {0, 0}), invalid_parameter);
  CHECK_THROWS_AS(vector.step_force(st, p, {nan, 0}), invalid_parameter);
  CHECK_THROWS_AS(vector.step_force(st, p, {0, -inf}), invalid_parameter);
  CHECK_THROWS_AS(vector.step_force(st, p, {0.6 * f * p, 0.8 * f * p}), model_error);  // |F| = fF_z
  CHECK_THROWS_AS(vector.step_force(st, p, {0.7 * f * p, 0.8 * f * p}), model_error);
  CHECK_THROWS_AS(vector.step_force(st, 0.0, {0, 1e-300}), model_error);  // apart
  CHECK_THROWS_AS(vector.step_proportional(st, 2 * p, {f, 0.6}), model_error);  // ends outside the cone
  CHECK(std::memcmp(&before, &st, sizeof st) == 0);
  // from far apart (ζ0 = -1e308) the segment's Δξ exceeds any double
  vector.step(st, -1e308, {0, 0});
  const auto apart = st;
  CHECK_THROWS_AS(vector.step_force(st, p, {0.1 * f * p, 0.1 * f * p}), model_error);
  CHECK(std::memcmp(&apart, &st, sizeof st) == 0);
  try {
    vector.step_force(st, p, {f * p, 0.5 * f * p});
  } catch (const model_error& e) {
    CHECK_THAT(e.what(), Catch::Contains("the contact slides"));
  }
}

TEST_CASE("Vector force: proportional") {
  // step_proportional(F_z1, tanβ) is step_force to F + tanβ (F_z1 − F_z): with |tanβ| < f on
  // a rising load from a virgin state nothing slips (Mindlin–Deresiewicz' proportional loading).
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  dynamic_vector_state st;
  const vec2 tan_beta{0.6 * f, -0.5 * f};
  for (int k = 1; k <= 10; ++k) {
    const double fz = law.force(0.1 * k);
    CHECK(vector.step_proportional(st, fz, tan_beta).regime == step_regime::stuck);
    CHECK(norm(st.tangential_force - fz * tan_beta) <= 1e-15 * f * fz);
  }
  CHECK(st.dissipation == 0);
}

TEST_CASE("Vector force: not monotone") {
  // Δξ ↦ F at a step's end is one-to-one (the round trip above) but not monotone: from the
  // states of a random 2D walk (Hertz, 40 pairs of nearby Δξ at each), the least of
  // (F_a − F_b)·(Δξ_a − Δξ_b) / ((fF_z/δ) |Δξ_a − Δξ_b|²/δ) is >= 0 while both forces stay
  // below 0.5 fF_z, but below −0.1 below 0.9 fF_z and below −10 near sliding (docs/vector.md,
  // "Force control": −0.12 and −19 measured).
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law vector(law, f, kappa);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> zeta(0.2, 1.0), d(-0.6, 0.6), u(0, 1);
  const double delta = f * kappa;
  dynamic_vector_state st;
  vec2 xi{};
  double least_05 = 0, least_09 = 0, least = 0;
  int states = 0;
  for (int k = 0; k < 3000; ++k) {
    xi += delta * vec2{d(rng), d(rng)};
    const double z = u(rng) < 0.6 ? zeta(rng) : st.lambda > 0 ? st.lambda : 0.5;
    const dynamic_vector_state start = st;
    const auto r = vector.step(st, z, xi);
    const double fz = law.force(z);
    if (r.regime == step_regime::gross_slip || norm(st.tangential_force) > (1 - 1e-9) * f * fz) continue;
    ++states;
    for (int m = 0; m < 40; ++m) {
      const double scale = std::pow(10.0, -3 * u(rng));
      const vec2 a = start.xi + scale * delta * vec2{d(rng), d(rng)};
      const vec2 b = a + 0.1 * scale * delta * vec2{d(rng), d(rng)};
      auto sa = start, sb = start;
      vector.step(sa, z, a);
      vector.step(sb, z, b);
      const double gap = norm(a - b) / delta;
      const double product = dot(sa.tangential_force - sb.tangential_force, a - b) / (f * fz * delta) / (gap * gap);
      const double reach = std::max(norm(sa.tangential_force), norm(sb.tangential_force)) / (f * fz);
      if (reach <= 0.5) least_05 = std::min(least_05, product);
      if (reach <= 0.9) least_09 = std::min(least_09, product);
      least = std::min(least, product);
    }
  }
  INFO(states << " states; least " << least_05 << " below 0.5 fFz, " << least_09 << " below 0.9, " << least);
  CHECK(least_05 >= 0);
  CHECK(least_09 < -0.1);
  CHECK(least < -10);
}
