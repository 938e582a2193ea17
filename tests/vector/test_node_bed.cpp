// SPDX-License-Identifier: MIT
// The node bed: the scalar engine along x (closer as M grows), Walton's no-slip regime, Coulomb and D >= 0 on random 2D walks, stick loops, coincidences, refused input.
#include <catch2/catch.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <vector>

#include <elfric/history/tangential_law.hpp>
#include <elfric/history/vector_node_bed.hpp>

#include "../law_samples.hpp"
#include "named_paths.hpp"

using namespace elfric;

namespace {
constexpr double f = 0.3, kappa = 1.2, delta = f * kappa;  // ζ_max = 1: displacements in fκζ_max

static_assert(sizeof(node_bed_state<16>) == 600 && sizeof(node_bed_state<32>) == 1112);  // as docs/vector.md says

/// (ζ, ξ_x) vertices: random steps (ζ in [0.05, 1]), with every fourth step back to the vertex two
/// before (a segment retraced exactly) and every seventh a repeat.
std::vector<std::pair<double, double>> axis_walk(std::uint64_t seed, int steps) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> zeta(0.05, 1.0), d(-0.5, 0.5);
  std::vector<std::pair<double, double>> out{{0.7, 0}};
  for (int k = 1; k < steps; ++k) {
    if (k % 7 == 0) out.push_back(out.back());
    else if (k % 4 == 0 && out.size() >= 2) out.push_back(out[out.size() - 2]);
    else out.push_back({std::min(zeta(rng), 1.0), out.back().second + delta * d(rng)});
  }
  return out;
}

/// Cycles of shrinking amplitude with ζ varying: every turning point stays in the memory (the
/// scalar engine's bands pile up), so a small node bed has to drop some.
std::vector<std::pair<double, double>> nested_cycles(int steps) {
  std::vector<std::pair<double, double>> out;
  for (int k = 0; k < steps; ++k) out.push_back({0.75 + 0.2 * std::sin(0.7 * k), delta * 0.9 * std::pow(-0.93, k)});
  return out;
}

struct axis_error {
  double force = 0;        ///< max |F − F_scalar| / (f F_z(1))
  double dissipation = 0;  ///< |D − D_scalar| / D_scalar at the end
};

/// The node bed of capacity M against the exact scalar engine (dynamic storage) along x.
template <std::size_t M>
axis_error against_scalar(const std::vector<std::pair<double, double>>& path) {
  const hertz_law law(1.0, 1.0);
  const tangential_law scalar(law, f, kappa);
  dynamic_state st;
  vector_node_bed<hertz_law, M> bed(law, f, kappa);
  axis_error e;
  for (const auto& [z, x] : path) {
    scalar.step(st, z, x);
    bed.step(z, {x, 0});
    e.force = std::max(e.force, norm(bed.tangential_force() - vec2{st.tangential_force, 0}) / (f * law.force(1.0)));
  }
  e.dissipation = std::abs(bed.dissipation() / st.dissipation - 1);
  return e;
}

/// Levels strictly ascending from 0, at most M nodes, the top at ζ with u = 0.
template <class Bed>
void check_nodes(const Bed& bed, std::size_t capacity) {
  REQUIRE(bed.nodes() <= capacity);
  if (bed.nodes() == 0) return;
  REQUIRE(bed.node(0).level == 0);
  for (std::size_t k = 1; k <= bed.nodes(); ++k) REQUIRE(bed.node(k).level > bed.node(k - 1).level);
  REQUIRE(bed.node(bed.nodes()).level == bed.zeta());
  REQUIRE(bed.node(bed.nodes()).elongation == vec2{});
}
}  // namespace

TEST_CASE("Node bed: the scalar engine along x") {
  // Along x the end state of a segment is linear in h between the slip fronts (stuck: u + Δξ;
  // slid: ±fκ(ζ1 − h)), and the fronts are nodes: with room for every front the node bed holds
  // the scalar engine's state exactly (force to rounding); with fewer nodes it drops memory
  // and the force error grows as M shrinks. Dissipation is the model's quadrature of the nodes'
  // works: its error shrinks about as 1/M². Two paths: nested cycles (deep memory) and a random
  // walk with retraced segments and repeats (no separation: on separating steps the scalar
  // engine's dissipation is not the spring model's, see docs/vector.md).
  // Measured (force / fF_z; dissipation relative) at M = 4, 8, 16, 32, 64, 256, refinement M/4:
  //   nested cycles: force 3.4e-2, 7.8e-3, then 1e-15; dissipation 8.6e-2, 2.3e-2, 7.6e-3, 1.7e-3, 2.1e-4, 3.8e-6
  //   random walk:   force 2.4e-2, then 1e-15;       dissipation 6.7e-3, 4.0e-3, 1.4e-3, 4.6e-4, 1.2e-4, 5.6e-6
  // The bounds below are about twice those.
  struct bound {
    double force, dissipation;
  };
  const auto check = [](const std::vector<std::pair<double, double>>& path, const std::array<bound, 6>& b) {
    const std::array<axis_error, 6> e{against_scalar<4>(path),  against_scalar<8>(path),  against_scalar<16>(path),
                                      against_scalar<32>(path), against_scalar<64>(path), against_scalar<256>(path)};
    for (std::size_t i = 0; i < e.size(); ++i) {
      INFO("M = " << (4 << (i < 5 ? i : 6)) << ": force " << e[i].force << ", dissipation " << e[i].dissipation);
      CHECK(e[i].force <= b[i].force);
      CHECK(e[i].dissipation <= b[i].dissipation);
      if (i > 0) CHECK(e[i].dissipation < e[i - 1].dissipation);
    }
  };
  check(nested_cycles(60), {{{0.07, 0.2}, {0.02, 0.05}, {1e-14, 0.015}, {1e-14, 4e-3}, {1e-14, 5e-4}, {1e-14, 1e-5}}});
  check(axis_walk(3, 300), {{{0.05, 0.015}, {1e-14, 8e-3}, {1e-14, 3e-3}, {1e-14, 1e-3}, {1e-14, 3e-4}, {1e-14, 1.2e-5}}});
}

TEST_CASE("Node bed: Walton no slip") {
  // The table's no-slip arc (|Δξ| = 0.8 fκΔζ on a rising ζ, named_paths.hpp): no spring slides,
  // every step adds one node at its start level, and with room for all of them F is Walton's
  // closed form Σ_k Δξ_k [F_z(ζ_k+1) − F_z(ζ_k)]/(κΔζ_k) with no dissipation.
  const hertz_law law(1.0, 1.0);
  const auto paths = test::named_paths();
  const auto arc = std::find_if(paths.begin(), paths.end(), [](const auto& p) { return p.name.starts_with("no slip"); });
  REQUIRE(arc != paths.end());
  vector_node_bed<hertz_law, 32> bed(law, f, kappa);
  vec2 exact{}, xi{};
  double zeta = 0;
  for (const auto& v : arc->vertices) {
    const vec2 dxi = delta * v.xi - xi;
    bed.step(v.zeta, delta * v.xi);
    exact += ((law.force(v.zeta) - law.force(zeta)) / (kappa * (v.zeta - zeta))) * dxi;
    zeta = v.zeta, xi = delta * v.xi;
    REQUIRE(norm(bed.tangential_force() - exact) <= 1e-14 * f * law.force(zeta));
    check_nodes(bed, 32);
  }
  CHECK(bed.nodes() == arc->vertices.size());
  CHECK(bed.dissipation() == 0);
}

TEMPLATE_TEST_CASE("Node bed: Coulomb, D >= 0", "", hertz_law, power_law, cone_law, flat_punch_law, rounded_punch_law) {
  // Every axisymmetric law with a finite approach, random 2D walks that also part the bodies,
  // 4 nodes (dropping on most steps) and 16: |F| <= f F_z(ζ)(1 + 1e-12), no step dissipates a
  // negative amount (to rounding), and the nodes stay ordered under the top.
  for (const auto& law : test::law_samples<TestType>::make()) {
    const double z_max = test::sample_lambdas(law)[test::sample_lambdas(law).size() / 2];
    vector_node_bed<TestType, 4> small(law, f, kappa);
    vector_node_bed<TestType, 16> large(law, f, kappa);
    std::mt19937_64 rng(17);
    std::uniform_real_distribution<double> zeta(-0.1, 1.0), d(-0.6, 0.6);
    vec2 xi{};
    for (int k = 0; k < 200; ++k) {
      xi += delta * z_max * vec2{d(rng), d(rng)};
      const double z = std::min(zeta(rng), 1.0) * z_max;
      const auto check = [&](auto& bed, std::size_t capacity) {
        const double before = bed.dissipation();
        bed.step(z, xi);
        REQUIRE(norm(bed.tangential_force()) <= f * law.force(std::max(z, 0.0)) * (1 + 1e-12) + 1e-300);
        REQUIRE(bed.dissipation() >= before - 1e-15 * std::abs(before));
        check_nodes(bed, capacity);
      };
      check(small, 4);
      check(large, 16);
    }
  }
}

TEST_CASE("Node bed: stick loops") {
  // After rotating slip, a closed loop inside the stick limit — up in ζ along a curve with
  // |dξ| <= 0.8 fκ dζ, then back down the same vertices — returns the start force to
  // 1e-14 fF_z and dissipates nothing (< 1e-15 fF_z δ). One node spread per step keeps the count
  // below the capacity: no node is dropped during the loop, which would change the memory.
  const hertz_law law(1.0, 1.0);
  vector_node_bed<hertz_law, 64> bed(law, f, kappa, 1);
  bed.step(0.6, {0, 0});
  bed.step(0.6, {0.3 * delta, 0});
  bed.step(0.6, {0.3 * delta, 0.3 * delta});
  bed.step(0.6, {0.1 * delta, 0.35 * delta});
  const vec2 start = bed.tangential_force(), x0 = bed.xi();
  const double d0 = bed.dissipation();
  std::vector<std::pair<double, vec2>> up;
  vec2 xi = x0;
  for (int k = 1; k <= 10; ++k) {
    xi += 0.8 * delta * 0.03 * vec2{std::cos(0.5 * k), std::sin(0.5 * k)};
    up.push_back({0.6 + 0.03 * k, xi});
  }
  for (const auto& [z, x] : up) bed.step(z, x);
  REQUIRE(bed.nodes() < 64);
  for (std::size_t k = up.size() - 1; k-- > 0;) bed.step(up[k].first, up[k].second);
  bed.step(0.6, x0);
  CHECK(norm(bed.tangential_force() - start) <= 1e-14 * f * law.force(0.6));
  CHECK(bed.dissipation() - d0 <= 1e-15 * f * law.force(0.6) * delta);
}

TEST_CASE("Node bed: coincidences") {
  // A zero step changes nothing, byte for byte; steps back to an earlier vertex exactly (ζ to
  // a level that is a node, ξ to a turning point), apart and back: the nodes stay ordered and,
  // along x with room for every front, F is the scalar engine's to rounding.
  const hertz_law law(1.0, 1.0);
  const tangential_law scalar(law, f, kappa);
  dynamic_state st;
  vector_node_bed<hertz_law, 256> bed(law, f, kappa);
  const std::vector<std::pair<double, double>> program = {
      {0.8, 0},   {1.0, 0.3}, {1.0, 0.3}, {0.8, -0.2}, {1.0, 0.3}, {0.8, 0.3}, {0.8, -0.2}, {1.0, -0.2},
      {1.0, 0.3}, {0.5, 0.3}, {0.8, 0.1}, {0.8, 0.1},  {-0.1, 0},  {0.8, 0.1}, {0.8, 0.4},  {0.8, 0.1}};
  for (const auto& [z, x] : program) {
    const auto before = bed.state();
    const bool repeat = z == bed.zeta() && delta * x == bed.xi().x;
    scalar.step(st, z, delta * x);
    bed.step(z, {delta * x, 0});
    if (repeat) REQUIRE(std::memcmp(&before, &bed.state(), sizeof before) == 0);
    check_nodes(bed, 256);
    REQUIRE(norm(bed.tangential_force() - vec2{st.tangential_force, 0}) <= 1e-13 * f * law.force(1.0));
  }
}

TEST_CASE("Node bed: refused input") {
  // Non-finite ζ or ξ, a ξ infinitely far from the current one, a refinement beyond the capacity
  // or a bad f or κ: invalid_parameter naming the parameter, and a refused step leaves the
  // state unchanged byte for byte.
  const hertz_law law(1.0, 1.0);
  vector_node_bed<hertz_law, 8> bed(law, f, kappa);
  bed.step(0.5, {0.01, 0.02});
  bed.step(0.4, {-0.02, 0.03});
  bed.step(0.4, {1e308, 0.03});
  const auto before = bed.state();
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  const auto refused = [&](double z, vec2 xi, const char* parameter) {
    try {
      bed.step(z, xi);
      FAIL("accepted");
    } catch (const invalid_parameter& e) {
      CHECK(e.parameter() == parameter);
    }
    CHECK(std::memcmp(&before, &bed.state(), sizeof before) == 0);
  };
  refused(nan, {0, 0}, "zeta");
  refused(inf, {0, 0}, "zeta");
  refused(0.5, {nan, 0}, "xi_x");
  refused(0.5, {0, inf}, "xi_y");
  refused(0.5, {-1e308, 0}, "xi_x");  // Δξ overflows
  using bed8 = vector_node_bed<hertz_law, 8>;
  CHECK_THROWS_AS(bed8(law, f, kappa, 9), invalid_parameter);
  CHECK_THROWS_AS(bed8(law, -0.1, kappa), invalid_parameter);
  CHECK_THROWS_AS(bed8(law, f, 0.0), invalid_parameter);
}
