// SPDX-License-Identifier: MIT
// A collision of two spheres (or a sphere and a rigid plane) with spin, Tsuji damping and the history engine (Chung & Ooi 2011, Granular Matter 13:643; docs/chung_ooi.md).
#pragma once
#include <cmath>
#include <optional>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/restitution.hpp>

namespace elfric {

/// A sphere as the contact sees it: mass m, radius R, I = g m R² (g = 2/5 solid).
struct sphere_body {
  double mass, radius, gyration = 0.4;
};

/// The velocity of a body's centre along the contact normal n (pointing from body a to body b)
/// and in the tangential plane (along t), and its spin as the contact-point speed R ω that the
/// spin gives along t (the body's own contact point: +Rω for both bodies moves their contact points along +t).
struct body_motion {
  double normal = 0, tangential = 0, spin_speed = 0;
};

/// Body a against body b, or against an immovable rigid plane (b empty).
struct collision_bodies {
  sphere_body a;
  std::optional<sphere_body> b;
  /// M_n = m_a m_b/(m_a + m_b) (m_a on a plane).
  [[nodiscard]] double normal_mass() const { return b ? a.mass * b->mass / (a.mass + b->mass) : a.mass; }
  /// 1/M_t = Σ (1/mᵢ + Rᵢ²/Iᵢ) = Σ (1 + 1/gᵢ)/mᵢ.
  [[nodiscard]] double tangential_mass() const {
    double inv = (1 + 1 / a.gyration) / a.mass;
    if (b) inv += (1 + 1 / b->gyration) / b->mass;
    return 1 / inv;
  }
};

struct collision_options {
  int steps = 2000;  ///< time steps over the undamped contact duration
};

/// Outcome: both bodies after the contact, the impulses on body a (J_n along −n, J_t along −t),
/// the contact duration, and the largest approach and total normal force reached.
struct collision_result {
  body_motion a, b;
  double normal_impulse, tangential_impulse;
  double duration, max_approach, max_normal_force;
  double normal_restitution;  ///< −(relative normal speed after)/(before)
  double slip_in, slip_out;   ///< relative contact-point speed along t, before and after
  int steps;
};

namespace detail {
inline void check_body(const sphere_body& s, const char* which) {
  require_positive("sphere collision", fmt::format("mass of body {}", which), s.mass);
  require_positive("sphere collision", fmt::format("radius of body {}", which), s.radius);
  require_positive("sphere collision", fmt::format("gyration of body {}", which), s.gyration);
}
}  // namespace detail

/// The collision with the Hertz law `law` (E*, R* of the pair), friction f, compliance ratio κ
/// and Tsuji damping. Normal: M_n ζ̈ = −(F_e(ζ) + c(ζ)ζ̇), c = α√(M_n K)ζ^{1/4}, or its max(0, ·) (the
/// clip per `damping.clip_tension`); the velocity update is the trapezoidal (implicit in ζ̇,
/// linear, so solved exactly) form of velocity Verlet: second order in dt. Tangential:
/// M_t ξ̈ = −F_x, F_x from the history engine along each straight (ζ, ξ) step, whose Coulomb
/// limit is f F_e(ζ), the elastic force (docs/chung_ooi.md: why not the total force).
inline collision_result collide(const hertz_law& law, double friction, double kappa, const tsuji_damping& damping,
                                const collision_bodies& bodies, const body_motion& a0, const body_motion& b0,
                                const collision_options& options = {}) {
  detail::check_body(bodies.a, "a");
  if (bodies.b) detail::check_body(*bodies.b, "b");
  detail::require_nonnegative("sphere collision", "alpha", damping.alpha);
  if (options.steps < 10 || options.steps > 10'000'000)
    throw invalid_parameter("sphere collision", "steps", options.steps, "in [10, 1e7]");
  const body_motion b_in = bodies.b ? b0 : body_motion{};
  const double vn0 = a0.normal - b_in.normal;
  detail::require_positive("sphere collision", "approach speed (v_a - v_b along n)", vn0);
  const double vt0 = (a0.tangential + a0.spin_speed) - (b_in.tangential + b_in.spin_speed);
  if (!std::isfinite(vt0)) throw invalid_parameter("sphere collision", "tangential speed", vt0, "finite");

  const double mn = bodies.normal_mass(), mt = bodies.tangential_mass();
  const double stiffness = law.force(1.0);  // K of F_e = K ζ^{3/2}
  // the undamped duration ≈ 2.943 ζ₀/V (Johnson 1985 eq. 11.24) sets the step only
  const double zeta0 = std::pow(15 * mn * vn0 * vn0 / (16 * stiffness * 0.75), 0.4);
  const double dt = 2.943 * zeta0 / vn0 / options.steps;

  const tangential_law<hertz_law> engine(law, friction, kappa, {0, false});
  dynamic_state st;
  double zeta = 0, xi = 0, vz = vn0, vx = vt0, az = 0, ax = 0, max_zeta = 0, max_force = 0;
  const int max_steps = 4 * options.steps + 10;
  int n = 1;
  double previous = 0;
  for (;; ++n) {
    if (n > max_steps) throw model_error(fmt::format("sphere collision: no separation within {} steps", max_steps));
    previous = zeta;
    zeta += dt * (vz + 0.5 * dt * az);
    xi += dt * (vx + 0.5 * dt * ax);
    const double fe = law.force(zeta);
    const double c = tsuji_viscosity(damping, mn, stiffness, zeta);
    // v1 = vz + dt/2 (az − (fe + c v1)/M): linear in v1
    double v1 = (vz + 0.5 * dt * (az - fe / mn)) / (1 + 0.5 * dt * c / mn);
    double fn = fe + c * v1;
    if (damping.clip_tension && fn < 0) fn = 0, v1 = vz + 0.5 * dt * az;
    engine.step(st, zeta, xi);
    const double az1 = -fn / mn, ax1 = -st.tangential_force / mt;
    vz = v1;
    vx += 0.5 * dt * (ax + ax1);
    az = az1, ax = ax1;
    max_zeta = std::max(max_zeta, zeta), max_force = std::max(max_force, fn);
    if (!(zeta > 0)) break;
  }
  collision_result out{};
  out.steps = n;
  out.duration = (n - 1 + previous / (previous - zeta)) * dt;  // the crossing of ζ = 0 within the last step
  out.max_approach = max_zeta;
  out.max_normal_force = max_force;
  out.normal_impulse = mn * (vn0 - vz);
  out.tangential_impulse = mt * (vt0 - vx);
  out.normal_restitution = -vz / vn0;
  out.slip_in = vt0, out.slip_out = vx;
  // J acts on a along −n and −t, on b along +n and +t; spin: Δ(Rω) = J R²/I = J/(g m)
  const auto kick = [&](const sphere_body& s, body_motion m, double sign) {
    m.normal += sign * out.normal_impulse / s.mass;
    m.tangential += sign * out.tangential_impulse / s.mass;
    m.spin_speed += sign * out.tangential_impulse / (s.gyration * s.mass);
    return m;
  };
  out.a = kick(bodies.a, a0, -1);
  out.b = bodies.b ? kick(*bodies.b, b_in, +1) : body_motion{};
  return out;
}

}  // namespace elfric
