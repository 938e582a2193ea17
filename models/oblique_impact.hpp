// SPDX-License-Identifier: MIT
// The oblique impact of elastic bodies with friction: normal law + the history engine, integrated in time (Maw, Barber & Fawcett 1976, Wear 38:101; 1981, J. Lubr. Technol. 103:74).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>
#include <elfric/models/normal_impact.hpp>

namespace elfric {

/// The masses the contact sees. Normal: M_n (the body's mass on a fixed base, m/2 for two
/// equal bodies). Tangential, at the contact point: 1/M_t = Σ(1/mᵢ + ρᵢ²/Iᵢ), ρ the lever arm
/// from the centre to the contact point and I = g m ρ² (g = 2/5 for a solid sphere).
struct impact_masses {
  double normal, tangential;
  /// One body (mass m, gyration ratio g = I/(mρ²)) on a fixed, equally elastic half-space.
  static impact_masses body_on_base(double mass, double gyration) {
    check(mass, gyration);
    return {mass, mass * gyration / (1 + gyration)};
  }
  /// Two equal bodies, each of mass m and gyration ratio g, meeting head on.
  static impact_masses equal_bodies(double mass, double gyration) {
    check(mass, gyration);
    return {mass / 2, mass * gyration / (2 * (1 + gyration))};
  }

 private:
  static void check(double mass, double gyration) {
    detail::require_positive("oblique impact", "mass", mass);
    detail::require_positive("oblique impact", "gyration ratio I/(m rho^2)", gyration);
  }
};

/// The mass of a solid sphere, ρ(4/3)πR³.
inline double solid_sphere_mass(double density, double radius) {
  detail::require_positive("oblique impact", "density", density);
  detail::require_positive("oblique impact", "radius", radius);
  return density * 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
}

/// Rigid Coulomb's ψ_out: sliding throughout (ψ_out = ψ_in − 4χ) while |ψ_in| > 4χ, else the
/// contact point stops and the body rolls off (ψ_out = 0).
inline double rigid_coulomb_psi_out(double psi_in, double chi) noexcept {
  return std::abs(psi_in) > 4 * chi ? psi_in - std::copysign(4 * chi, psi_in) : 0.0;
}

/// Approach speed v_n > 0 and tangential speed v_t of the contact point (sliding + spin) at first touch.
struct impact_velocities {
  double normal, tangential;
};

struct impact_options {
  int steps = 2000;    ///< time steps over the frictionless contact duration
  bool trace = false;  ///< keep every step (t, ζ, ξ, F_z, F_x, regime)
  merge_rule full_stack_merge = merge_rule::least_bound;  ///< fixed_state<N> only (docs/history.md, "merging")
};

struct impact_trace_row {
  double time, zeta, xi, normal_force, tangential_force;
  step_regime regime;
};

/// Outcome of one impact. Dimensionless as in Maw, Barber & Fawcett: χ = M_n/(2κM_t),
/// ψ = v_t/(fκ v_n,in) before (psi_in) and after (psi_out). A rigid Coulomb model gives
/// ψ_out = ψ_in − 4χ (sliding throughout, ψ_in >= 4χ) or 0 (rolling off); with elastic
/// compliance the contact slides throughout from ψ_in = 4χ − 1 on, and below that the
/// tangential oscillation can reverse the contact point (ψ_out < 0; docs/impact.md).
struct oblique_impact_result {
  double chi, psi_in, psi_out;
  double normal_velocity_out, tangential_velocity_out;  ///< v_n,out < 0: rebound
  double duration;                                      ///< time in contact
  double frictionless_duration, max_approach, max_normal_force;
  /// Impulses on the body from the base (or the other body): J_n = M_n(v_n,in − v_n,out) and
  /// J_t = M_t(v_t,in − v_t,out). A body's centre and spin follow: Δv_x = −J_t/m, Δω = −J_tρ/I.
  double normal_impulse, tangential_impulse;
  double dissipation;      ///< friction work (the engine's exact per-step dissipation)
  double energy_residual;  ///< kinetic energy in − out − dissipation (the integrator's error)
  int steps;
  std::vector<impact_trace_row> trace;
};

/// Velocity Verlet over straight (ζ, ξ) segments, M_n ζ'' = −F_z, M_t ξ'' = −F_x, from first
/// touch to separation. `contact(ζ, ξ)` moves the contact along the segment to (ζ, ξ) and
/// returns {F_z, F_x, regime}; the history is exact along each segment, so the only
/// discretisation is the integrator's (second order in dt). Returns the step count.
template <class Contact, class Record>
int integrate_impact(const impact_masses& m, const impact_velocities& v0, double dt, int max_steps,
                     Contact&& contact, Record&& record, impact_velocities& v_out) {
  double zeta = 0, xi = 0, vz = v0.normal, vx = v0.tangential, az = 0, ax = 0;
  for (int n = 1; n <= max_steps; ++n) {
    zeta += dt * (vz + 0.5 * dt * az);
    xi += dt * (vx + 0.5 * dt * ax);
    const auto [fz, fx, regime] = contact(zeta, xi);
    const double az1 = -fz / m.normal, ax1 = -fx / m.tangential;
    vz += 0.5 * dt * (az + az1);
    vx += 0.5 * dt * (ax + ax1);
    az = az1, ax = ax1;
    record(impact_trace_row{n * dt, zeta, xi, fz, fx, regime});
    if (!(zeta > 0)) {
      v_out = {vz, vx};
      return n;
    }
  }
  throw model_error(fmt::format("oblique impact: no separation within {} steps", max_steps));
}

/// Time steps over the frictionless duration T: the caller's, or more when the stuck
/// tangential mode is stiffer. Velocity Verlet is stable for ω dt < 2 and accurate for
/// ω dt ≪ 1; the tangential mode ω_t = √(F'(ζ_max)/(κ M_t)) (the stuck stiffness 8G*a = F'/κ: Mindlin
/// 1949, J. Appl. Mech. 16, 259–268) exceeds the normal one by √(2χ), which a small gyration
/// ratio (M_t ≪ M_n) makes large. ω_t dt is kept <= 0.05; beyond 1e7 steps the input is refused.
template <NormalLaw Law>
int impact_steps(const Law& law, double kappa, const impact_masses& masses, const normal_impact& normal, int steps) {
  constexpr double max_phase_per_step = 0.05;
  const double omega_t = std::sqrt(law.stiffness(normal.max_approach) / (kappa * masses.tangential));
  const double needed = std::ceil(normal.duration * omega_t / max_phase_per_step);
  if (!(needed <= 1e7))
    throw model_error(fmt::format(
        "oblique impact: the stuck tangential mode (M_t = {:.3g}, kappa = {:.3g}) turns {:.3g} radians during the "
        "impact and would need {:.3g} time steps (more than 1e7): raise the gyration ratio or kappa",
        masses.tangential, kappa, omega_t * normal.duration, needed));
  return std::max(steps, static_cast<int>(needed));
}

struct impact_contact_force {
  double normal, tangential;
  step_regime regime;
};

/// The engine keeps its memory in `State`: dynamic_state (exact) or fixed_state<N> (merges
/// its cheapest pair when full, as a DEM host with a fixed per-contact budget would).
template <NormalLaw Law, class State = dynamic_state>
  requires Law::has_finite_approach
oblique_impact_result oblique_impact(const Law& law, double friction, double kappa, const impact_masses& masses,
                                     const impact_velocities& v0, const impact_options& options = {}) {
  detail::require_positive("oblique impact", "friction f (psi = v_t/(f kappa v_n))", friction);
  detail::require_positive("oblique impact", "normal velocity", v0.normal);
  if (!std::isfinite(v0.tangential))
    throw invalid_parameter("oblique impact", "tangential velocity", v0.tangential, "finite");
  if (options.steps < 10 || options.steps > 10'000'000)  // the trace keeps 48 bytes a step
    throw invalid_parameter("oblique impact", "steps", options.steps, "in [10, 1e7]");
  const normal_impact normal = frictionless_impact(law, masses.normal, v0.normal);
  if (!(std::isfinite(normal.duration) && std::isfinite(normal.max_force) && normal.duration > 0))
    throw model_error(fmt::format("oblique impact: normal velocity = {} with mass M_n = {} gives an impact beyond the "
                                  "range of a double (max F_z = {}, duration = {})",
                                  v0.normal, masses.normal, normal.max_force, normal.duration));
  const int steps = impact_steps(law, kappa, masses, normal, options.steps);
  const double dt = normal.duration / steps;

  // dissipation tracked; the merge rule matters only for fixed_state<N>
  const tangential_law<Law> engine(law, friction, kappa, {.full_stack_merge = options.full_stack_merge});
  State st;
  auto contact = [&](double zeta, double xi) {
    const step_result r = engine.step(st, zeta, xi);
    return impact_contact_force{law.force(zeta), st.tangential_force, r.regime};
  };
  oblique_impact_result out{};
  auto record = [&](const impact_trace_row& row) {
    if (options.trace) out.trace.push_back(row);
  };
  impact_velocities v1{};
  out.steps = integrate_impact(masses, v0, dt, 2 * steps + 10, contact, record, v1);
  const double scale = friction * kappa * v0.normal;
  out.chi = masses.normal / (2 * kappa * masses.tangential);
  out.psi_in = v0.tangential / scale;
  out.psi_out = v1.tangential / scale;
  out.normal_velocity_out = v1.normal;
  out.tangential_velocity_out = v1.tangential;
  out.duration = out.steps * dt;
  out.frictionless_duration = normal.duration;
  out.max_approach = normal.max_approach;
  out.max_normal_force = normal.max_force;
  out.normal_impulse = masses.normal * (v0.normal - v1.normal);
  out.tangential_impulse = masses.tangential * (v0.tangential - v1.tangential);
  out.dissipation = st.dissipation;
  const auto kinetic = [&](const impact_velocities& v) {
    return 0.5 * (masses.normal * v.normal * v.normal + masses.tangential * v.tangential * v.tangential);
  };
  out.energy_residual = kinetic(v0) - kinetic(v1) - st.dissipation;
  return out;
}

}  // namespace elfric
