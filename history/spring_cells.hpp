// SPDX-License-Identifier: MIT
// The discretisation shared by the spring beds: N equal cells of [0, λ_max], one spring per cell (Popov & Heß 2015, MDR bed).
#pragma once
#include <algorithm>
#include <cstddef>
#include <string_view>
#include <vector>

#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Springs at the midpoints h_i of N equal cells of [0, λ_max], spring i carrying the normal
/// stiffness F'(e_{i+1}) − F'(e_i) of its cell (the first includes F'(0+)): a spring at level h
/// is in contact while ζ > h, and the bed's normal force is Σ k_i (ζ − h_i)₊.
struct spring_cells {
  std::vector<double> level, stiffness;

  template <NormalLaw L>
  spring_cells(std::string_view owner, const L& law, double max_level, std::size_t springs) {
    detail::require_positive(owner, "max level", max_level);
    if (springs == 0) throw invalid_parameter(owner, "springs", 0.0, ">= 1");
    const double cell = max_level / static_cast<double>(springs);
    double k_prev = 0;
    for (std::size_t i = 0; i < springs; ++i) {
      const double k_next = law.stiffness(cell * static_cast<double>(i + 1));
      level.push_back(cell * (static_cast<double>(i) + 0.5));
      stiffness.push_back(k_next - k_prev);
      k_prev = k_next;
    }
  }

  [[nodiscard]] std::size_t size() const noexcept { return level.size(); }
  /// Σ k_i (ζ − h_i)₊: F_z up to the bed's discretisation.
  [[nodiscard]] double normal_force(double zeta) const noexcept {
    double fz = 0;
    for (std::size_t i = 0; i < level.size(); ++i) fz += stiffness[i] * std::max(zeta - level[i], 0.0);
    return fz;
  }
};

}  // namespace elfric
