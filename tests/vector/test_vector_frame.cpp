// SPDX-License-Identifier: MIT
// Objectivity of the two-component engine in a turning contact frame: a rigid rotation of the pair rotates the forces and leaves the dissipation unchanged.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include <elfric/history/vector_frame.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

using namespace elfric;

namespace {
constexpr double f = 0.3, kappa = 1.2;

struct vertex {
  double zeta;
  vec2 xi;
};

/// A random 2D walk in the pair's own frame, in units of ζ_max = 1 and fκ.
std::vector<vertex> body_path() {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> zeta(0.3, 1.0), d(-0.4, 0.4);
  std::vector<vertex> out;
  vec2 xi{};
  for (int k = 0; k < 200; ++k) {
    xi += f * kappa * vec2{d(rng), d(rng)};
    out.push_back({zeta(rng), xi});
  }
  return out;
}

vec3 combine(double a, const vec3& u, double b, const vec3& v) {
  return {a * u[0] + b * v[0], a * u[1] + b * v[1], a * u[2] + b * v[2]};
}
double length(const vec3& u) { return std::sqrt(u[0] * u[0] + u[1] * u[1] + u[2] * u[2]); }
}  // namespace

TEST_CASE("Frame: spin is objective") {
  // The pair spins about the normal at a varying rate (0.3 rad per step and accelerating);
  // the host twists the memory by each step's spin and feeds ξ in its own fixed basis. Its
  // forces are the pair-frame forces rotated, to 3e-13 fF_z (measured 7e-14), and its dissipation the same to
  // 1e-12 relative.
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law engine(law, f, kappa);
  fixed_vector_state<16> body, host;
  double angle = 0, worst = 0;
  for (const vertex& p : body_path()) {
    const double spin = 0.3 + 0.002 * angle;
    angle += spin;
    twist_memory(host, spin);
    const vec2 e{std::cos(angle), std::sin(angle)}, e_perp{-e.y, e.x};
    engine.step(body, p.zeta, p.xi);
    engine.step(host, p.zeta, p.xi.x * e + p.xi.y * e_perp);
    const vec2 expected = body.tangential_force.x * e + body.tangential_force.y * e_perp;
    worst = std::max(worst, norm(host.tangential_force - expected) / (f * law.force(p.zeta)));
  }
  CHECK(worst <= 3e-13);
  CHECK(body.dissipation > 0);
  CHECK(std::abs(host.dissipation - body.dissipation) <= 1e-12 * body.dissipation);
}

TEST_CASE("Frame: tilt is objective") {
  // The pair tilts about an axis in the tangent plane (the normal turns 0.05 rad per step
  // about y), and the host's tangent basis follows its own convention (t1 from a fixed lab
  // vector by Gram–Schmidt), so its basis also spins relative to the pair's. tilt_memory with
  // the minimal rotation n → n′ keeps the lab-frame force equal to the rotated pair-frame force
  // to 3e-13 fF_z (measured 1e-14) and the dissipation to 1e-12 relative.
  const hertz_law law(1.0, 1.0);
  const vector_tangential_law engine(law, f, kappa);
  dynamic_vector_state body, host;
  const auto host_frame = [](double phi) {
    const vec3 n{std::sin(phi), 0, std::cos(phi)}, a{0.6, 0.8, 0};
    const double an = a[0] * n[0] + a[1] * n[1] + a[2] * n[2];
    vec3 t1 = combine(1, a, -an, n);
    const double l = length(t1);
    t1 = {t1[0] / l, t1[1] / l, t1[2] / l};
    const vec3 t2{n[1] * t1[2] - n[2] * t1[1], n[2] * t1[0] - n[0] * t1[2], n[0] * t1[1] - n[1] * t1[0]};
    return contact_frame{t1, t2, n};
  };
  // the pair's own axes after turning by φ about y
  const auto pair_x = [](double phi) { return vec3{std::cos(phi), 0, -std::sin(phi)}; };
  const vec3 pair_y{0, 1, 0};
  double phi = 0, worst = 0;
  contact_frame frame = host_frame(phi);
  for (const vertex& p : body_path()) {
    phi += 0.05;
    const contact_frame next = host_frame(phi);
    tilt_memory(host, frame, next);
    frame = next;
    const vec3 xi3 = combine(p.xi.x, pair_x(phi), p.xi.y, pair_y);
    const auto in_frame = [&](const vec3& u) {
      return vec2{u[0] * frame.t1[0] + u[1] * frame.t1[1] + u[2] * frame.t1[2],
                  u[0] * frame.t2[0] + u[1] * frame.t2[1] + u[2] * frame.t2[2]};
    };
    engine.step(body, p.zeta, p.xi);
    engine.step(host, p.zeta, in_frame(xi3));
    const vec2 expected = in_frame(combine(body.tangential_force.x, pair_x(phi), body.tangential_force.y, pair_y));
    worst = std::max(worst, norm(host.tangential_force - expected) / (f * law.force(p.zeta)));
  }
  CHECK(worst <= 3e-13);
  CHECK(std::abs(host.dissipation - body.dissipation) <= 1e-12 * body.dissipation);
}

TEST_CASE("Frame: refused input") {
  // A non-finite twist and a normal that flips are refused (invalid_parameter, model_error).
  fixed_vector_state<4> st;
  CHECK_THROWS_AS(twist_memory(st, std::nan("")), invalid_parameter);
  const contact_frame up{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, down{{1, 0, 0}, {0, -1, 0}, {0, 0, -1}};
  CHECK_THROWS_AS(tilt_memory(st, up, down), model_error);
  // Frames that are not orthonormal and right-handed are refused, naming which frame; a rounded
  // frame (1e-16 off) passes.
  const double nan = std::nan("");
  const contact_frame stretched{{1.001, 0, 0}, {0, 1, 0}, {0, 0, 1}}, left{{1, 0, 0}, {0, 1, 0}, {0, 0, -1}},
      skew{{1, 0, 0}, {0.01, 1, 0}, {0, 0, 1}}, broken{{nan, 0, 0}, {0, 1, 0}, {0, 0, 1}},
      rounded{{1 + 1e-16, 0, 0}, {0, 1, 1e-16}, {0, -1e-16, 1}};
  for (const auto& bad : {stretched, left, skew, broken}) {
    CHECK_THROWS_WITH(tilt_memory(st, bad, up), Catch::Contains("from frame"));
    CHECK_THROWS_AS(tilt_memory(st, up, bad), invalid_parameter);
  }
  CHECK_NOTHROW(tilt_memory(st, rounded, up));
}
