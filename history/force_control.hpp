// SPDX-License-Identifier: MIT
// Force control: the displacement of the straight segment that ends with a given F_x, solved on the state without changing it.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <optional>

#include <boost/math/tools/roots.hpp>
#include <fmt/format.h>

#include <elfric/history/contact_state.hpp>
#include <elfric/history/segment_step.hpp>
#include <elfric/history/tangential_parameters.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/law_access.hpp>

namespace elfric::detail {

/// The depth d in [0, extent] below `upper` with F(upper) − F(upper − d) = need. The
/// bracket is checked with the values the law gives, so no rounding sign can invert it.
template <NormalLaw Law>
double front_depth(const tangential_parameters<Law>& p, double upper, double extent, double need) {
  if (!(need > 0) || !(extent > 0)) return 0;
  const double at_extent = force_drop(p.law, upper, extent) - need;
  if (!(at_extent > 0)) return extent;
  std::uintmax_t iters = 100;
  try {
    const auto [lo, hi] = boost::math::tools::toms748_solve(
        [&](double depth) { return force_drop(p.law, upper, depth) - need; }, 0.0, extent, -need, at_extent,
        boost::math::tools::eps_tolerance<double>(50), iters);
    return 0.5 * (lo + hi);
  } catch (const std::exception& e) {  // Boost's errors are not the library's: translate
    throw model_error(fmt::format("force control: no slip front for Fx (law {}): {}", p.law.name(), e.what()));
  }
}

/// Slip (ξ units) that raises F_x by `change` by overwriting bands [0, count) from
/// `upper`; the first of them has the given extent and force span. A change equal to the
/// force at a band boundary (within walk_rounding) puts the front exactly there.
template <NormalLaw Law, class S>
double slip_for_force(const tangential_parameters<Law>& p, const contact_state<S>& st, std::size_t count,
                      double upper, double extent,
                      double span, double change, double normal_force) {
  if (change == 0) return 0;
  const double s = change > 0 ? 1.0 : -1.0;
  const double tol = walk_rounding * std::abs(change);
  double remaining = std::abs(change), slip = 0;
  for (std::size_t j = count; j-- > 0;) {
    const band& b = st.bands[j];
    if (j + 1 != count) extent = upper - b.level, span = b.force_span;
    const double room = p.f - s * b.weight;
    const double capacity = room * span;
    if (capacity > remaining + tol)
      return s * (slip + p.kappa * room * front_depth(p, upper, extent, remaining / room));
    remaining -= capacity;
    slip += p.kappa * room * extent;
    if (remaining <= tol) return s * slip;  // the front at this band's bottom, exactly
    upper = b.level;
  }
  // The whole stack rewritten: the target is the sliding limit to within the rounding of
  // the cached spans against F_z (the caller checked |F_x| < f F_z); a larger gap means the
  // law's inverse disagrees with its force.
  if (remaining > 1e-9 * p.f * normal_force)
    throw model_error(fmt::format("force control: Fx change {} exceeds the contact's sliding limit by {} "
                                  "(the law's approach(Fz) disagrees with its force)", change, remaining));
  return s * slip;
}

/// The Δξ of the straight segment to λ1 that ends with F_x = target (force control);
/// reads the state only, mirroring step_segment(p, ). |target| < f·F_z was checked by the caller.
template <NormalLaw Law, class S>
double displacement_for_force(const tangential_parameters<Law>& p, const contact_state<S>& st, double lambda1,
                              double target, double normal_force) {
  const auto& bands = st.bands;
  const double lambda0 = bands.empty() ? 0.0 : st.lambda;
  if (lambda1 > lambda0) {
    const double width = lambda1 - lambda0;
    const double span = force_drop(p.law, lambda1, width);
    const double w = (target - st.tangential_force) / span;
    if (std::abs(w) <= p.f) return p.kappa * w * width;
    const double s = w > 0 ? 1.0 : -1.0;
    const double left = target - (st.tangential_force + s * p.f * span);
    const double limit_slip = p.kappa * s * p.f * width;
    if (!(s * left > 0)) return limit_slip;  // |w| > f by rounding only
    return limit_slip + slip_for_force(p, st, bands.size(), lambda0, st.top_width, st.top_span, left, normal_force);
  }
  std::size_t j = bands.size();
  double carried, extent;
  if (bands[j - 1].level < lambda1) {
    carried = p.kappa * bands[j - 1].weight * (st.lambda - lambda1);
    extent = st.top_width - (st.lambda - lambda1);
  } else {
    carried = p.kappa * bands[j - 1].weight * st.top_width;
    double upper = bands[--j].level;
    while (bands[j - 1].level >= lambda1) {
      carried += p.kappa * bands[j - 1].weight * (upper - bands[j - 1].level);
      upper = bands[--j].level;
    }
    carried += p.kappa * bands[j - 1].weight * (upper - lambda1);
    extent = lambda1 - bands[j - 1].level;
  }
  const band& b = bands[j - 1];
  const double span = force_drop(p.law, lambda1, extent);
  const double fx_cut = b.force_below + b.weight * span;
  return slip_for_force(p, st, j, lambda1, extent, span, target - fx_cut, normal_force) - carried;
}

/// Force control to (F_z1, F_x1): λ1 from the inverse law, then the ξ1 at which the
/// straight segment ends with F_x1 (unique while |F_x1| < f F_z1). For 2D laws the
/// segment is straight in the law's own parameter and ξ is not defined.
/// Throws model_error at or beyond sliding or when the ξ it needs overflows, invalid_parameter for non-finite input.
template <NormalLaw Law, class S>
step_result step_force(const tangential_parameters<Law>& p, contact_state<S>& st, double normal_force,
                       double tangential_force) {
  if (!std::isfinite(normal_force) || normal_force < 0)
    throw invalid_parameter("force control", "Fz", normal_force, "finite and >= 0");
  if (!std::isfinite(tangential_force))
    throw invalid_parameter("force control", "Fx", tangential_force, "finite");
  if (normal_force == 0) {
    if (tangential_force != 0)
      throw model_error(fmt::format("force control: Fx = {} with Fz = 0: the bodies are apart", tangential_force));
    return step_segment(p, st, 0.0, st.xi, 0.0);
  }
  // The documented test, exactly: |F_x| < f F_z is accepted, however close to the limit.
  if (!(std::abs(tangential_force) < p.f * normal_force))
    throw model_error(fmt::format(
        "force control: |Fx| = {} >= f*Fz = {}: the contact slides; use displacement control",
        std::abs(tangential_force), p.f * normal_force));
  const double lambda1 = approach(p.law, normal_force);
  if (!(lambda1 > 0) || !std::isfinite(lambda1))
    throw model_error(fmt::format("force control: the law {} gives no approach for Fz = {}", p.law.name(), normal_force));
  // merge_rule::force_relative: a merge moves F_x, so a full stack merges before the solve,
  // not during the step (on a copy until the solve succeeds: a refused step leaves the state alone).
  std::optional<contact_state<S>> merged;
  if (p.force_relative && st.bands.full()) make_room(p, merged.emplace(st));
  // Δξ is solved and applied relative to the segment: ξ may be far larger than the slip.
  const double dxi = displacement_for_force(p, merged ? *merged : st, lambda1, tangential_force, normal_force);
  // From apart (a stored ζ0 < 0) only the part of the segment beyond ζ = 0 moves the contact
  // (in_contact_part): the segment's own Δξ is larger, so that a displacement replay agrees.
  const bool from_apart = st.bands.empty() && st.lambda < 0;
  const double segment_dxi = from_apart && dxi != 0 ? dxi * ((lambda1 - st.lambda) / lambda1) : dxi;
  const double xi1 = st.xi + segment_dxi;
  // From far apart (ζ0 = -1e300) the segment's Δξ can exceed any double: refuse, state unchanged.
  if (!std::isfinite(xi1))
    throw model_error(fmt::format("force control: the segment from zeta = {}, xi = {} to Fz = {}, Fx = {} needs a "
                                  "displacement xi beyond the range of double",
                                  st.lambda, st.xi, normal_force, tangential_force));
  if (!merged) return step_segment(p, st, lambda1, xi1, dxi);
  const step_result result = step_segment(p, *merged, lambda1, xi1, dxi);
  st = *merged;
  return result;
}

}  // namespace elfric::detail
