// SPDX-License-Identifier: MIT
// The elfric side of the LAMMPS pair style: one contact with memory (normal law Hertz or Winkler on the pair's paraboloid gap) (2D: the scalar engine, exact; 3D: the two-component engine and its contact frame), behind an interface free of elfric and LAMMPS headers.
//
// The pair style's translation unit includes LAMMPS's headers, which bring LAMMPS's bundled fmt 7;
// elfric's headers bring the system's fmt 9. The two never meet in one translation unit: this
// header is all the pair style sees of elfric, and contact_model.cpp is all that includes elfric.
#pragma once
#include <cstddef>
#include <memory>
#include <string>

namespace elfric::lammps {

/// The normal law of a type pair (pair_coeff's law word), both on the gap r²/(2R) of the two
/// spheres, R = r_i r_j/(r_i + r_j) (against a plane atom, R = r): hertz, the elastic half-spaces
/// of modulus E*; winkler, an elastic foundation of stiffnesses k_z, k_x per unit area (a thin
/// coating: docs/lammps.md, "Normal laws").
enum class normal_law : int { hertz = 0, winkler = 1 };

/// What one type pair of `pair_style elfric` fixes: equal bodies of modulus E and Poisson's
/// ratio ν (E* and κ follow), or one such body against a rigid plane, Coulomb's f, and the
/// memory capacity (bands per contact).
struct contact_material {
  double effective_modulus;  ///< E* = E/(2(1 − ν²)) of two equal bodies, E/(1 − ν²) against a rigid plane
  double friction;           ///< f
  double kappa;              ///< compliance ratio κ (default (2 − ν)/(2(1 − ν)) of the bodies)
  int capacity;              ///< bands kept per contact: 4, 8, 16, 32 or 64; exact_capacity: unbounded
  bool track_dissipation;    ///< the engine's exact friction work per step (about 2x the cost of a step)
  /// How a full fixed stack merges (2D only): false, merge_rule::least_bound (the default);
  /// true, merge_rule::force_relative, for impacts (docs/history.md, "Accuracy against speed: merging").
  bool force_relative_merge = false;
  double restitution = 1;    ///< the prescribed normal restitution e (1: elastic, no damping)
  double damping_alpha = 0;  ///< Tsuji's α for e, from elfric's exact e(α) (models/restitution.hpp)
  bool clip_tension = false;  ///< the total normal force is max(0, F_e + F_d)
  int plane_type = 0;         ///< the host's type whose atoms are rigid planes in this pair (0: none)
  normal_law law = normal_law::hertz;
  double normal_stiffness = 0;      ///< winkler: k_z [force/length³] (kappa = k_z/k_x)
  double tangential_stiffness = 0;  ///< winkler: k_x [force/length³]
};

/// pair_coeff's law word: "hertz" or "winkler". Throws std::invalid_argument naming the word:
/// for the registry's other laws (elfric laws) with the reason pair_style elfric refuses them,
/// otherwise as not a law.
normal_law parse_law(const std::string& word);

/// `capacity exact`: unbounded memory that never merges (2D: the scalar engine's dynamic_state;
/// 3D: the two-component engine's dynamic_vector_state).
constexpr int exact_capacity = 0;

/// The value of `capacity`: "4", "8", "16", "32", "64" or "exact" (exact_capacity). Throws
/// std::invalid_argument naming the value otherwise.
int parse_capacity(const std::string& word);

/// Equal bodies (E, ν), or with against_plane a body (E, ν) against a rigid plane: E* and κ from
/// elfric's material model (contact_pair::equal or ::rigid); κ overridden when kappa > 0.
/// Throws std::invalid_argument with a sentence naming the bad parameter and its value.
contact_material make_material(double young_modulus, double poisson_ratio, double friction, double kappa,
                               int capacity, bool track_dissipation, bool against_plane = false);

/// A Winkler foundation p = k_z(ζ − r²/(2R))_+ of normal and tangential stiffness per unit area
/// k_z, k_x (F_z = πk_zRζ², κ = k_z/k_x: elfric's winkler_law with profile=paraboloid), the same
/// k_z, k_x against a plane atom. kappa must be 0: κ is the law's own. Throws
/// std::invalid_argument with a sentence naming the bad parameter and its value.
contact_material make_winkler_material(double normal_stiffness, double tangential_stiffness, double friction,
                                       double kappa, int capacity, bool track_dissipation);

/// Adds Tsuji's normal damping for the restitution e of a binary Hertz impact (α solved from
/// elfric's exact e(α); e = 1: none) and, with clip_tension, the no-pull variant of that e(α).
/// Throws std::invalid_argument with a sentence naming e and its value, and for a law other
/// than Hertz any e < 1 or clip_tension (Tsuji's α(e) is Hertz's).
void set_restitution(contact_material& m, double restitution, bool clip_tension);

/// The total normal force on a contact of approach ζ whose elastic (Hertz) force is `elastic`:
/// F_e + α√(M_n K)ζ^{1/4}ζ̇ (Tsuji, Tanaka & Ishida 1992, Powder Technol. 71:239), K = (4/3)E*√R,
/// M_n the normal mass, ζ̇ the approach rate; clipped at 0 with clip_tension. The Coulomb limit
/// of the tangential law stays f·F_e (docs/chung_ooi.md: why the damping does not enter it).
/// Other laws have no damping (set_restitution): F_e.
double normal_force(const contact_material& m, double relative_radius, double zeta, double elastic,
                    double normal_mass, double approach_rate) noexcept;

/// What pair_style elfric's restart data starts with: the ints that must match for the file's
/// settings, materials and contact states to mean what this build reads them as. `format`
/// covers the pair style's own settings and contact_material; the layouts are elfric's
/// state_layout_version and vector_state_layout_version (the bytes in the history fix).
struct restart_stamp {
  int magic, format, state_layout, vector_state_layout, material_bytes;
};
restart_stamp current_restart_stamp() noexcept;

/// Doubles a contact's state occupies in the host's per-contact storage (sizeof rounded up;
/// exact_capacity: one, the handle of the state in an exact_store; also in 3D).
std::size_t state_doubles(int capacity);

/// Writes a virgin state (no contact, no memory) into `slot` (state_doubles(capacity) doubles).
void reset_state(const contact_material& m, double* slot);

/// The contact (m's normal law) of spheres of relative radius R moved along the straight segment from its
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

// ---- exact memory (capacity exact): states of variable size, held by handle ----
//
// LAMMPS's per-contact storage is a fixed number of doubles, so an exact contact keeps only a
// handle there (one double, > 0); the state itself (2D: elfric's dynamic_state; 3D: a
// dynamic_vector_state and its frame t1, n) lives in the rank's exact_store. Whenever the contact
// crosses a rank boundary or goes to a restart file the host packs the state into doubles (pack)
// and creates a new one from them on the other side (unpack). Packed, a state of n bands is
//   2D: [n, λ, ξ, F_x, error bound, dissipation, top width, top span, slip error,
//        n × (level, weight, force span, force below, merge error)]: 9 + 5n doubles;
//   3D: [n, λ, ξ (2), F (2), dissipation, top width, top span, t1 (3), n (3),
//        n × (level, weight (2), force span, force below (2))]: 15 + 6n doubles.
// A released state keeps its band storage for the next contact, so a warmed-up rank does not
// allocate per step (nor, once its pool is large enough, per contact).
class exact_store {
 public:
  /// States of 2D (scalar) or 3D (two-component, with a frame) contacts; throws otherwise.
  explicit exact_store(int dimension);
  ~exact_store();
  exact_store(const exact_store&) = delete;
  exact_store& operator=(const exact_store&) = delete;
  int dimension() const noexcept;

  /// A virgin 2D state (no contact, no memory).
  double acquire();
  /// A virgin 3D state whose frame is that of the unit normal n (as reset_state_3d).
  double acquire_3d(const double* normal);
  /// The state is free for reuse; the handle must not be used again.
  void release(double handle);
  /// A new state equal to that of `handle`.
  double clone(double handle);
  /// Doubles pack(handle, ...) writes.
  std::size_t packed_doubles(double handle) const;
  /// Doubles of the packed state that starts at `packed` (from its band count).
  std::size_t packed_size(const double* packed) const;
  /// Writes the state into out (packed_doubles(handle) doubles); returns their number.
  std::size_t pack(double handle, double* out) const;
  /// A new state read from in (a pack's doubles); *used is set to their number. Throws
  /// std::invalid_argument for doubles that are not a packed state.
  double unpack(const double* in, std::size_t* used);
  /// The sweep after the host rebuilt its contact lists: claim every live handle (false when
  /// it is claimed a second time: the caller clones it, so that no two contacts share a state),
  /// then end_sweep releases every state nobody claimed.
  void begin_sweep();
  bool claim(double handle);
  void end_sweep();
  /// States held (live or free for reuse) and the bytes of them and their bands.
  std::size_t states() const noexcept;
  std::size_t bytes() const noexcept;

  struct impl;  // defined in contact_model.cpp (elfric's states)
  impl& pool() noexcept { return *impl_; }
  const impl& pool() const noexcept { return *impl_; }

 private:
  std::unique_ptr<impl> impl_;
};

/// step_contact on the 2D exact state `handle` of `store`; with scratch, on a copy of it (the
/// host's setup force calls, which must not move the memory). Throws std::invalid_argument for a
/// handle the store does not hold.
contact_force step_exact(const contact_material& m, double relative_radius, exact_store& store, double handle,
                         double zeta, double xi_increment, bool scratch = false);

/// What the compute reports for one contact. stored_energy: the tangential elastic energy the
/// memory holds (2D: the engine's stored_energy, docs/theory.md; 3D: −1, not available).
struct contact_report {
  double tangential_force, stick_level, bands, dissipation, error_bound, stored_energy;
};
contact_report report_contact(const contact_material& m, double relative_radius, const double* slot) noexcept;
/// A 2D exact contact (its error bound is 0: the memory never merges).
contact_report report_exact(const contact_material& m, double relative_radius, const exact_store& store, double handle);
/// A 3D contact: |F|, bands, dissipation; the vector engine keeps neither a stick level nor a
/// merge error bound, and both are reported as −1 (not available), as is the stored energy.
contact_report report_contact_3d(const contact_material& m, const double* slot) noexcept;

/// step_contact_3d on the 3D exact state `handle` of `store` (scratch: on a copy), and its report.
contact_force_3d step_exact_3d(const contact_material& m, double relative_radius, exact_store& store, double handle,
                               double zeta, const contact_motion& motion, bool scratch = false);
contact_report report_exact_3d(const exact_store& store, double handle);

}  // namespace elfric::lammps
