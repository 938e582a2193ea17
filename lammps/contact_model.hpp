// SPDX-License-Identifier: MIT
// The elfric side of the LAMMPS pair style: one Hertz contact with memory (2D: the scalar engine, exact; 3D: the two-component engine and its contact frame), behind an interface free of elfric and LAMMPS headers.
//
// The pair style's translation unit includes LAMMPS's headers, which bring LAMMPS's bundled fmt 7;
// elfric's headers bring the system's fmt 9. The two never meet in one translation unit: this
// header is all the pair style sees of elfric, and contact_model.cpp is all that includes elfric.
#pragma once
#include <cstddef>
#include <string>

namespace elfric::lammps {

/// What one type pair of `pair_style elfric` fixes: equal bodies of modulus E and Poisson's
/// ratio ν (E* and κ follow), or one such body against a rigid plane, Coulomb's f, and the
/// memory capacity (bands per contact).
struct contact_material {
  double effective_modulus;  ///< E* = E/(2(1 − ν²)) of two equal bodies, E/(1 − ν²) against a rigid plane
  double friction;           ///< f
  double kappa;              ///< compliance ratio κ (default (2 − ν)/(2(1 − ν)) of the bodies)
  int capacity;              ///< bands kept per contact: 4, 8, 16, 32 or 64
  bool track_dissipation;    ///< the engine's exact friction work per step (about 2x the cost of a step)
  double restitution = 1;    ///< the prescribed normal restitution e (1: elastic, no damping)
  double damping_alpha = 0;  ///< Tsuji's α for e, from elfric's exact e(α) (models/restitution.hpp)
  bool clip_tension = false;  ///< the total normal force is max(0, F_e + F_d)
  int plane_type = 0;         ///< the host's type whose atoms are rigid planes in this pair (0: none)
};

/// Equal bodies (E, ν), or with against_plane a body (E, ν) against a rigid plane: E* and κ from
/// elfric's material model (contact_pair::equal or ::rigid); κ overridden when kappa > 0.
/// Throws std::invalid_argument with a sentence naming the bad parameter and its value.
contact_material make_material(double young_modulus, double poisson_ratio, double friction, double kappa,
                               int capacity, bool track_dissipation, bool against_plane = false);

/// Adds Tsuji's normal damping for the restitution e of a binary Hertz impact (α solved from
/// elfric's exact e(α); e = 1: none) and, with clip_tension, the no-pull variant of that e(α).
/// Throws std::invalid_argument with a sentence naming e and its value.
void set_restitution(contact_material& m, double restitution, bool clip_tension);

/// The total normal force on a contact of approach ζ whose elastic (Hertz) force is `elastic`:
/// F_e + α√(M_n K)ζ^{1/4}ζ̇ (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71:239), K = (4/3)E*√R,
/// M_n the normal mass, ζ̇ the approach rate; clipped at 0 with clip_tension. The Coulomb limit
/// of the tangential law stays f·F_e (docs/chung_ooi.md: why the damping does not enter it).
double normal_force(const contact_material& m, double relative_radius, double zeta, double elastic,
                    double normal_mass, double approach_rate) noexcept;

/// Doubles a contact's state occupies in the host's per-contact storage (sizeof rounded up).
std::size_t state_doubles(int capacity);

/// Writes a virgin state (no contact, no memory) into `slot` (state_doubles(capacity) doubles).
void reset_state(const contact_material& m, double* slot);

/// The Hertz contact of spheres of relative radius R moved along the straight segment from its
/// state to approach ζ and tangential displacement ξ + Δξ. Returns F_z and the tangential force
/// F_x (resisting ξ: the force on the body displaced by +ξ is −F_x along the tangent), and the
/// friction work of the step (the engine's exact dissipation along the segment).
struct contact_force {
  double normal, tangential, dissipation;
};
contact_force step_contact(const contact_material& m, double relative_radius, double* slot, double zeta,
                           double xi_increment) noexcept;

// ---- 3D: two tangential components (history/vector_tangential_law.hpp, history/vector_frame.hpp) ----
//
// A 3D contact's slot holds fixed_vector_state<capacity> (rounded up to doubles) and the contact
// frame of its last step, t1 and n (t2 = n × t1): the memory's vectors are components in (t1, t2).
// Every vector below is in the host's global frame and seen from the contact's first body a
// (n points from b to a); the host keeps one order per pair, so the state never changes hands.

/// Doubles a 3D contact occupies: the vector state and the frame (6 doubles).
std::size_t state_doubles_3d(int capacity);

/// Writes a virgin 3D contact into `slot` (state_doubles_3d(capacity) doubles): no memory, and
/// the frame of the unit normal n (t2 along ẑ projected on the tangent plane, or x̂ when n is
/// within 25° of ±ẑ; t1 = t2 × n, so that for n ⟂ ẑ t1 = ẑ × n, the 2D contact's t). While the
/// contact has no memory, each step with a slip takes t1 along it instead (objective, and a path
/// of fixed direction then reaches the engine along t1).
void reset_state_3d(const contact_material& m, double* slot, const double* normal);

/// One step of a 3D contact. `normal`: the new unit normal n′ (from b to a); `slip`: the
/// displacement of a's contact point relative to b's over the step (v_rel·dt, any part along n′
/// is ignored); `spin`: the rotation vector of the pair over the step (the mean spin
/// ½(ω_a + ω_b)·dt). The frame is turned by the rotation `spin`, then carried onto n′ by the
/// minimal rotation (tilt_memory, which re-expresses the memory in the new basis); Δξ = the slip's
/// components on the new (t1, t2); the engine steps to (ζ, ξ + Δξ).
struct contact_motion {
  const double* normal;
  const double* slip;
  const double* spin;
};
/// F_z, the tangential force on a (global: −(F_x t1 + F_y t2), F the engine's force resisting ξ),
/// and the step's friction work. Throws std::invalid_argument (a non-finite step, a frame that is
/// not orthonormal) or std::domain_error (the normal turned by about 180° in one step).
struct contact_force_3d {
  double normal;
  double tangential[3];
  double dissipation;
};
contact_force_3d step_contact_3d(const contact_material& m, double relative_radius, double* slot, double zeta,
                                 const contact_motion& motion);

/// What the compute reports for one contact. stored_energy: the tangential elastic energy the
/// memory holds (2D: the engine's stored_energy, docs/theory.md; 3D: −1, not available).
struct contact_report {
  double tangential_force, stick_level, bands, dissipation, error_bound, stored_energy;
};
contact_report report_contact(const contact_material& m, double relative_radius, const double* slot) noexcept;
/// A 3D contact: |F|, bands, dissipation; the vector engine keeps neither a stick level nor a
/// merge error bound, and both are reported as −1 (not available), as is the stored energy.
contact_report report_contact_3d(const contact_material& m, const double* slot) noexcept;

}  // namespace elfric::lammps
