// SPDX-License-Identifier: MIT
// The usual 3D DEM shortcut, for comparison: one tangential force vector, stiffness 8G*a, rescaled when a shrinks, clipped.
// One copy for the table of docs/vector.md (tests/vector/vector_table.cpp) and elfric-bench's vector section.
#pragma once
#include <cmath>

#include <elfric/history/vec2.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric::bench {

/// LAMMPS GRANULAR `tangential mindlin_rescale/force` (gran_sub_mod_tangential.cpp), no
/// damping, contact frame fixed: F ← F·a/a_prev when a < a_prev; F ← F + k_t Δξ with
/// k_t = F_z'(ζ)/κ (= 8G*a for equal bodies); |F| ≤ f F_z by radial clipping. Its
/// dissipation is what it implies: the work ∫ F·dξ (trapezoid over the steps) less the
/// energy |F|²/(2k_t) it holds now.
template <NormalLaw Law>
class dem_shortcut_3d {
 public:
  dem_shortcut_3d(Law law, double friction, double kappa) : law_(law), f_(friction), kappa_(kappa) {}

  void step(double zeta1, vec2 xi1) noexcept {
    const vec2 before = force_;
    if (!(zeta1 > 0)) {
      force_ = {};
      a_prev_ = 0;
    } else {
      const double a = law_.contact_radius(zeta1);
      if (a < a_prev_) force_ *= a / a_prev_;
      force_ += (law_.stiffness(zeta1) / kappa_) * (xi1 - xi_);
      a_prev_ = a;
      k_prev_ = law_.stiffness(zeta1) / kappa_;
      const double cap = f_ * law_.force(zeta1), n = norm(force_);
      if (n > cap) force_ *= cap / n;
    }
    work_ += dot(0.5 * (before + force_), xi1 - xi_);
    xi_ = xi1;
  }
  [[nodiscard]] vec2 tangential_force() const noexcept { return force_; }
  [[nodiscard]] double dissipation() const noexcept {
    return a_prev_ > 0 ? work_ - dot(force_, force_) / (2 * k_prev_) : work_;
  }

 private:
  Law law_;
  double f_, kappa_;
  vec2 xi_{}, force_{};
  double a_prev_ = 0, k_prev_ = 0, work_ = 0;
};

}  // namespace elfric::bench
