// SPDX-License-Identifier: MIT
// The history engine: any NormalLaw becomes a tangential law with memory (Jäger's reduced friction model; docs/theory.md).
//
// The state is a stack of bands of constant traction weight w(λ), |w| <= f; then
//   F_x = Σ w_j [F(λ_{j+1}) − F(λ_j)],   q(x) = Σ w_j [p(x;λ_{j+1}) − p(x;λ_j)],
//   ξ − ξ_slid = κ Σ w_j (λ_{j+1} − λ_j).
// A step is a straight segment in (λ, ξ); its end state is exact with no sub-stepping:
// material touching during the step gets w = clamp(Δξ/(κΔλ), ±f); when λ falls the bands
// above are cut and what they carried joins Δξ; the rest of Δξ overwrites the top of the
// stack with w = ±f down to the level where it is taken up (the paper's no / partial /
// complete overlap). Each step pops some bands, rewrites one and pushes at most two:
// amortised O(1) law evaluations, no allocation with fixed storage, no virtual calls.
//
// One concept per file, each a set of functions of (tangential_parameters, state):
//   tangential_parameters.hpp  the law, f, κ and the options, checked once
//   contact_state.hpp          the caller-owned state; band_stack.hpp its storage
//   segment_step.hpp           the exact end state of a segment (new material, cut, overwrite)
//   band_merging.hpp           merges of a full stack and their rigorous bound
//   segment_dissipation.hpp    the exact frictional work of a segment
//   force_control.hpp          the segment that ends with a given F_x
//   contact_queries.hpp        slip zone, traction, tangent stiffness, stored energy
//   engine_invariants.hpp      the stack's invariants (ELFRIC_CHECKED builds)
// This class binds them to one law; the two-component engine reuses the same pieces.
#pragma once
#include <cmath>
#include <utility>

#include <elfric/history/contact_queries.hpp>
#include <elfric/history/contact_state.hpp>
#include <elfric/history/force_control.hpp>
#include <elfric/history/segment_step.hpp>
#include <elfric/history/tangential_parameters.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

template <NormalLaw Law>
class tangential_law {
 public:
  /// Throws invalid_parameter for f < 0 (or not finite), κ <= 0 or a negative merge tolerance.
  tangential_law(Law law, double friction_coefficient, double compliance_ratio, history_options options = {})
      : p_(std::move(law), friction_coefficient, compliance_ratio, options) {}

  [[nodiscard]] const Law& law() const noexcept { return p_.law; }
  [[nodiscard]] double friction_coefficient() const noexcept { return p_.f; }
  [[nodiscard]] double compliance_ratio() const noexcept { return p_.kappa; }
  [[nodiscard]] const tangential_parameters<Law>& parameters() const noexcept { return p_; }

  // ---- steps ---------------------------------------------------------------------------

  /// Displacement control: the straight segment from the current (ζ, ξ) to (ζ1, ξ1).
  /// Throws invalid_parameter for a non-finite ζ1 or ξ1 (or one whose F_z or Δξ overflows);
  /// a refused step leaves the state alone.
  template <class S>
  step_result step(contact_state<S>& st, double zeta1, double xi1) const
    requires(Law::has_finite_approach)
  {
    const double dxi = xi1 - st.xi;
    if (!detail::all_finite(zeta1, dxi)) detail::refuse_displacement(zeta1, xi1);  // ξ0 is finite
    return detail::step_segment(p_, st, zeta1, xi1, detail::in_contact_part(st, zeta1, dxi));
  }
  /// Normal step at constant ξ; tangential step at constant ζ.
  template <class S>
  step_result step_normal(contact_state<S>& st, double zeta1) const
    requires(Law::has_finite_approach)
  {
    return step(st, zeta1, st.xi);
  }
  template <class S>
  step_result step_tangential(contact_state<S>& st, double xi1) const
    requires(Law::has_finite_approach)
  {
    return step(st, st.lambda, xi1);
  }

  /// Force control to (F_z1, F_x1): λ1 from the inverse law, then the ξ1 at which the
  /// straight segment ends with F_x1 (unique while |F_x1| < f F_z1). For 2D laws the
  /// segment is straight in the law's own parameter and ξ is not defined.
  /// Throws model_error at or beyond sliding or when the ξ it needs overflows, invalid_parameter
  /// for non-finite input; a refused step leaves the state alone.
  template <class S>
  step_result step_force(contact_state<S>& st, double normal_force, double tangential_force) const {
    return detail::step_force(p_, st, normal_force, tangential_force);
  }

  /// Proportional loading dF_x = tanβ dF_z from the current state to F_z1 (the paper's
  /// eqs. 12–13): no slip while |tanβ| < f on a rising load.
  template <class S>
  step_result step_proportional(contact_state<S>& st, double normal_force, double tan_beta) const {
    const double fz0 = p_.law.force(st.lambda);
    return step_force(st, normal_force, st.tangential_force + tan_beta * (normal_force - fz0));
  }

  // ---- queries (no side effects) ---------------------------------------------------------

  template <class S>
  [[nodiscard]] double normal_force(const contact_state<S>& st) const noexcept { return p_.law.force(st.lambda); }
  template <class S>
  [[nodiscard]] slip_zone slip(const contact_state<S>& st) const noexcept { return detail::slip_zone_of(p_, st); }
  /// q(x) = Σ w_j [p(x;λ_{j+1}) − p(x;λ_j)]; O(bands that x lies in).
  template <class S>
  [[nodiscard]] double traction(const contact_state<S>& st, double x) const noexcept {
    return detail::traction_at(p_, st, x);
  }
  template <class S>
  [[nodiscard]] double pressure(const contact_state<S>& st, double x) const noexcept {
    return p_.law.pressure(x, st.lambda);
  }
  template <class S>
  [[nodiscard]] tangent_stiffness stiffness(const contact_state<S>& st) const noexcept {
    return detail::stiffness_of(p_, st);
  }
  /// Stored tangential energy E_t = ∫ w(h) u(h) F'(h) dh with u(h) = κ ∫_h^λ w (docs/theory.md).
  template <class S>
  [[nodiscard]] double stored_energy(const contact_state<S>& st) const noexcept
    requires(Law::has_finite_approach)
  {
    return detail::stored_energy_of(p_, st);
  }

 private:
  tangential_parameters<Law> p_;
};

}  // namespace elfric
