// SPDX-License-Identifier: MIT
// The vector spring bed: N springs with two-component elongations, each moved exactly along each segment (vector_spring.hpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <elfric/history/spring_cells.hpp>
#include <elfric/history/vec2.hpp>
#include <elfric/history/vector_spring.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// The springs of spring_cells with two-component elongations, each with tangential stiffness
/// k_i/κ. A model of the two-component problem (docs/vector.md): exact for collinear paths and
/// in the no-slip regime as N grows, not for rotating slip.
class vector_spring_bed {
 public:
  template <NormalLaw L>
  vector_spring_bed(const L& law, double friction, double kappa, double max_level, std::size_t springs)
      : f_(detail::require_nonnegative("vector spring bed", "friction coefficient f", friction)),
        kappa_(detail::require_positive("vector spring bed", "kappa", kappa)),
        cells_("vector spring bed", law, max_level, springs),
        u_(springs) {}

  /// The straight segment to (ζ1, ξ1).
  void step(double zeta1, vec2 xi1) noexcept {
    const double dz = zeta1 - zeta_;
    const vec2 dxi = xi1 - xi_;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const spring_segment seg = spring_step(cells_.level[i], u_[i], zeta_, dz, dxi, f_ * kappa_);
      u_[i] = seg.elongation;
      dissipation_ += cells_.stiffness[i] * seg.work / kappa_;
    }
    zeta_ = zeta1;
    xi_ = xi1;
  }

  [[nodiscard]] vec2 tangential_force() const noexcept {
    vec2 sum{};
    for (std::size_t i = 0; i < cells_.size(); ++i) sum += cells_.stiffness[i] * u_[i];
    return (1 / kappa_) * sum;
  }
  /// The springs' own normal force Σ k_i (ζ − h_i)₊: F_z up to the bed's discretisation.
  [[nodiscard]] double normal_force() const noexcept { return cells_.normal_force(zeta_); }
  [[nodiscard]] double stored_energy() const noexcept {
    double e = 0;
    for (std::size_t i = 0; i < cells_.size(); ++i) e += cells_.stiffness[i] * dot(u_[i], u_[i]);
    return e / (2 * kappa_);
  }
  [[nodiscard]] double dissipation() const noexcept { return dissipation_; }
  [[nodiscard]] double zeta() const noexcept { return zeta_; }
  [[nodiscard]] vec2 xi() const noexcept { return xi_; }
  [[nodiscard]] std::size_t springs() const noexcept { return cells_.size(); }
  [[nodiscard]] double level(std::size_t i) const noexcept { return cells_.level[i]; }
  [[nodiscard]] vec2 elongation(std::size_t i) const noexcept { return u_[i]; }

 private:
  double f_, kappa_;
  double zeta_ = 0, dissipation_ = 0;
  vec2 xi_{};
  spring_cells cells_;
  std::vector<vec2> u_;
};

}  // namespace elfric
