// SPDX-License-Identifier: MIT
// A brute-force reference: N independent springs, each clipped by Coulomb's law (docs/theory.md; Popov & Heß 2015 MDR bed).
#pragma once
#include <algorithm>
#include <cmath>
#include <vector>

#include <elfric/history/spring_cells.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// The springs of spring_cells, each with tangential stiffness k_i/κ. It knows nothing of bands: each spring is moved and clipped on
/// its own, exactly along each straight segment, so it converges to the exact engine as N grows.
class spring_bed {
 public:
  template <NormalLaw L>
  spring_bed(const L& law, double friction, double kappa, double max_level, std::size_t springs)
      : f_(detail::require_nonnegative("spring bed", "friction coefficient f", friction)),
        kappa_(detail::require_positive("spring bed", "kappa", kappa)),
        cells_("spring bed", law, max_level, springs),
        u_(springs, 0.0) {}

  /// The straight segment to (ζ1, ξ1).
  void step(double zeta1, double xi1) {
    const double z0 = zeta_, dz = zeta1 - z0, dxi = xi1 - xi_;
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const double h = cells_.level[i];
      const bool was_in = z0 > h, is_in = zeta1 > h;
      if (!was_in && !is_in) continue;
      const double t_in = was_in ? 0.0 : (h - z0) / dz;
      const double t_out = is_in ? 1.0 : (z0 - h) / -dz;
      const double u0 = was_in ? u_[i] : 0.0;
      dissipation_ += cells_.stiffness[i] * spring_work(h, u0, t_in, t_out, z0, dz, dxi);
      if (!is_in) {
        u_[i] = 0;
        continue;
      }
      const double bound = f_ * kappa_ * (zeta1 - h);
      u_[i] = std::clamp(u0 + (1 - t_in) * dxi, -bound, bound);
    }
    zeta_ = zeta1;
    xi_ = xi1;
  }

  [[nodiscard]] double tangential_force() const {
    double fx = 0;
    for (std::size_t i = 0; i < cells_.size(); ++i)
      if (zeta_ > cells_.level[i]) fx += cells_.stiffness[i] * u_[i];
    return fx / kappa_;
  }
  [[nodiscard]] double normal_force() const { return cells_.normal_force(zeta_); }
  [[nodiscard]] double stored_energy() const {
    double e = 0;
    for (std::size_t i = 0; i < cells_.size(); ++i) e += cells_.stiffness[i] * u_[i] * u_[i];
    return e / (2 * kappa_);
  }
  [[nodiscard]] double dissipation() const { return dissipation_; }
  [[nodiscard]] std::size_t bytes() const { return cells_.size() * 3 * sizeof(double); }

 private:
  /// Friction work of one spring (per unit stiffness) while it rides a bound during the segment.
  double spring_work(double h, double u0, double t_in, double t_out, double z0, double dz, double dxi) const {
    if (f_ == 0) return 0;
    for (double s : {1.0, -1.0}) {
      const auto gap = [&](double t) { return f_ * kappa_ * (z0 + t * dz - h) - s * (u0 + (t - t_in) * dxi); };
      const double g_in = gap(t_in), g_out = gap(t_out);
      if (!(g_out < 0)) continue;
      const double t_hit = t_in + (t_out - t_in) * g_in / (g_in - g_out);
      const double rate = s * dxi - f_ * kappa_ * dz;
      const double depth_hit = z0 + t_hit * dz - h, depth_out = z0 + t_out * dz - h;
      return f_ * rate * (t_out - t_hit) * 0.5 * (depth_hit + depth_out);
    }
    return 0;
  }

  double f_, kappa_;
  spring_cells cells_;
  double zeta_ = 0, xi_ = 0, dissipation_ = 0;
  std::vector<double> u_;
};

}  // namespace elfric
