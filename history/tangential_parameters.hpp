// SPDX-License-Identifier: MIT
// What every step of the tangential law reads: the normal law, f, κ and the options, checked once.
#pragma once
#include <utility>

#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Which pair a full fixed-capacity stack merges, and how (docs/history.md, "merging").
enum class merge_rule {
  least_bound,     ///< the least Σ|Δw|·span, span-weighted weight, during the step: F_x unchanged now
  force_relative,  ///< the least error over F at the pair's level, width-weighted, when a step starts (impacts)
};

struct history_options {
  double merge_tolerance = 0;    ///< δ: merge bands whose weights differ by <= δ·f (0: never)
  bool track_dissipation = true; ///< exact dissipation per step (about 2× the cost of a step)
  merge_rule full_stack_merge = merge_rule::least_bound;  ///< fixed capacity only
};

/// The parameters of a tangential law, shared by the scalar and the two-component engine.
/// Immutable once built; the constructor throws invalid_parameter naming a bad value.
template <NormalLaw Law>
struct tangential_parameters {
  tangential_parameters(Law normal_law, double friction_coefficient, double compliance_ratio, history_options options)
      : law(std::move(normal_law)),
        f(detail::require_zero_or_normal("tangential law", "friction coefficient f", friction_coefficient)),
        kappa(detail::require_normal_positive("tangential law", "kappa", compliance_ratio)),
        delta(detail::require_nonnegative("tangential law", "merge tolerance", options.merge_tolerance)),
        track(options.track_dissipation && Law::has_finite_approach),
        force_relative(options.full_stack_merge == merge_rule::force_relative) {}

  Law law;
  double f;              ///< Coulomb coefficient
  double kappa;          ///< compliance ratio κ = E*/(4G*) (Johnson 1985 §7.2), or a local law's k_z/k_x
  double delta;          ///< merge tolerance δ
  bool track;            ///< exact dissipation per step
  bool force_relative;   ///< merge_rule::force_relative for a full fixed stack
};

}  // namespace elfric
