// SPDX-License-Identifier: MIT
// Tsuji's nonlinear viscous damping for a Hertz impact and its exact restitution relation (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71:239: the damping of their Hertz contact).
#pragma once
#include <array>
#include <cmath>

#include <boost/numeric/odeint.hpp>

#include <elfric/laws/detail/numerics.hpp>
#include <elfric/laws/errors.hpp>

namespace elfric {

/// The damping force F_d = −α √(M K) ζ^{1/4} ζ̇ added to the Hertz force F_e = K ζ^{3/2}
/// (K = (4/3)E*√R, M the normal mass). With ζ = ζ₀x, t = (ζ₀/V)s and ζ₀ = (MV²/K)^{2/5}
/// the impact M ζ̈ = −F_e − F_d becomes
///   x'' = −x^{3/2} − α x^{1/4} x',  x(0) = 0, x'(0) = 1,
/// free of M, K and V: the restitution e = −x'(s_end) depends on α alone (and on whether the
/// total force may pull, below). `clip_tension`: the total force is max(0, F_e + F_d), so the
/// bodies part when it vanishes (no viscous "glue" at the end of restitution).
struct tsuji_damping {
  double alpha = 0;
  bool clip_tension = false;
};

namespace detail {

/// e(α) by integrating the dimensionless impact (Dormand–Prince 5(4), dense output) to the
/// first return to x = 0, located by TOMS 748 on the dense output.
inline double tsuji_restitution_of(double alpha, bool clip_tension) {
  using state = std::array<double, 2>;
  namespace ode = boost::numeric::odeint;
  auto rhs = [&](const state& y, state& dy, double) {
    const double x = y[0] > 0 ? y[0] : 0.0;
    double force = x * std::sqrt(x) + alpha * std::sqrt(std::sqrt(x)) * y[1];
    if (clip_tension && force < 0) force = 0;
    dy[0] = y[1];
    dy[1] = -force;
  };
  auto stepper = ode::make_dense_output(1e-14, 1e-14, ode::runge_kutta_dopri5<state>());
  stepper.initialize(state{0.0, 1.0}, 0.0, 1e-4);
  for (int n = 0; n < 1'000'000; ++n) {
    const auto [t0, t1] = stepper.do_step(rhs);
    if (stepper.current_state()[0] > 0) continue;
    state y;
    const double end = bracketed_root(
        [&](double t) {
          stepper.calc_state(t, y);
          return y[0];
        },
        t0, t1);
    stepper.calc_state(end, y);
    return -y[1];
  }
  throw model_error(fmt::format("tsuji damping: alpha = {} gives no rebound", alpha));
}

}  // namespace detail

/// The viscosity c(ζ) = α√(M K) ζ^{1/4} of Tsuji's damping force F_d = c ζ̇ (ζ̇ > 0 approaching), for
/// the Hertz stiffness K of F_e = K ζ^{3/2} and the normal mass M; 0 out of contact (ζ <= 0).
inline double tsuji_viscosity(const tsuji_damping& d, double normal_mass, double stiffness, double zeta) noexcept {
  return zeta > 0 ? d.alpha * std::sqrt(normal_mass * stiffness) * std::sqrt(std::sqrt(zeta)) : 0.0;
}

/// The total normal force F_e + F_d, or max(0, F_e + F_d) with clip_tension (no viscous pull).
inline double tsuji_normal_force(const tsuji_damping& d, double elastic, double viscous) noexcept {
  const double total = elastic + viscous;
  return d.clip_tension && total < 0 ? 0.0 : total;
}

/// The restitution e of a Hertz impact with Tsuji damping α >= 0 (exact to ~1e-12: the ODE's tolerance).
inline double tsuji_restitution(const tsuji_damping& d) {
  detail::require_nonnegative("tsuji damping", "alpha", d.alpha);
  return d.alpha == 0 ? 1.0 : detail::tsuji_restitution_of(d.alpha, d.clip_tension);
}

/// The α that gives restitution e in (0, 1] (e = 1: α = 0): e(α) decreases monotonically,
/// so α is the root of e(α) − e, bracketed by doubling from 1.
inline tsuji_damping tsuji_damping_for(double restitution, bool clip_tension = false) {
  if (!(restitution > 0.01 && restitution <= 1))
    throw invalid_parameter("tsuji damping", "restitution e", restitution, "in (0.01, 1] (e -> 0 needs alpha -> infinity)");
  if (restitution == 1) return {0, clip_tension};
  auto excess = [&](double a) { return detail::tsuji_restitution_of(a, clip_tension) - restitution; };
  double lo = 0, hi = 1;
  while (excess(hi) > 0) {
    if (!(hi < 1e6)) throw model_error(fmt::format("tsuji damping: no alpha below 1e6 gives e = {}", restitution));
    lo = hi, hi *= 2;
  }
  return {detail::bracketed_root(excess, lo, hi), clip_tension};
}

}  // namespace elfric
