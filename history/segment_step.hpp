// SPDX-License-Identifier: MIT
// The exact end state of a straight segment in (λ, ξ): new material, the cut when λ falls, the slip that overwrites the top (docs/theory.md).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>

#include <elfric/history/band_merging.hpp>
#include <elfric/history/contact_state.hpp>
#include <elfric/history/engine_invariants.hpp>
#include <elfric/history/segment_dissipation.hpp>
#include <elfric/history/tangential_parameters.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/law_access.hpp>

namespace elfric::detail {

/// The finalised top band is narrower than the spacing of doubles at its level (its width
/// was kept exactly, e.g. 1e-300 at λ = 1): a band above it would share its level. Its force
/// span is below the rounding of F there (≲ ε·λF'(λ)), so it joins the band below with the
/// span-weighted weight: F_x is unchanged to rounding, and the levels stay strictly increasing.
template <NormalLaw Law, class S>
void absorb_unresolved_top(const tangential_parameters<Law>& p, contact_state<S>& st) noexcept {
  auto& bands = st.bands;
  const band top = bands.back();
  bands.pop_back();
  band& below = bands.back();
  below.weight = merged_weight(p.f, below.weight, below.force_span, top.weight, top.force_span);
  below.force_span += top.force_span;
  below.merge_error += top.merge_error;
}

/// Pushes the top band [level, level + width) above the (finalised) current top. Inlined
/// into its two callers on the hot path (a slip, new material): the call and its spills
/// cost as much as its common case.
template <NormalLaw Law, class S>
[[gnu::always_inline]] inline void push_top(const tangential_parameters<Law>& p, contact_state<S>& st, double level, double weight, double width,
              double span) noexcept {
  auto& bands = st.bands;
  if (level <= bands.back().level) {  // the top band is narrower than the spacing of doubles there
    if (bands.size() == 1) {  // ... and it is the bottom band: the new band takes its place
      bands.back().weight = weight;
      st.top_width = width;
      st.top_span = span;
      return;
    }
    absorb_unresolved_top(p, st);
  }
  if (bands.full()) {
    if (p.force_relative) merge_force_relative(p, st, level, bands.size());  // not reached: make_room came first
    else merge_cheapest(p, st, level);
  }
  const band& below = bands.back();
  bands.push_back({level, weight, 0, below.force_below + below.weight * below.force_span, 0});
  st.top_width = width;
  st.top_span = span;
}

/// New material of the given width above the current λ, with weight w. A full fixed
/// stack first merges its cheapest pair; with δ > 0 a band close in weight to the top is
/// merged into it.
template <NormalLaw Law, class S>
void add_band(const tangential_parameters<Law>& p, contact_state<S>& st, double weight, double width,
              double span_new) noexcept {
  auto& bands = st.bands;
  if (bands.empty()) {
    bands.push_back({0, weight, 0, 0, 0});
    st.top_width = width;
    st.top_span = span_new;
    return;
  }
  band& top = bands.back();
  if (top.weight == weight) {  // the top band simply extends
    st.top_width += width;
    st.top_span += span_new;
    return;
  }
  top.force_span = st.top_span;
  if (p.delta > 0 && std::abs(top.weight - weight) <= p.delta * p.f && std::abs(weight) < p.f) {
    const double w = merged_weight(p.f, top.weight, top.force_span, weight, span_new);
    book_merge(st, top, merge_error(p, top.level, top.weight, st.top_width, top.force_span, weight, width, span_new, w));
    top.weight = w;
    st.top_width += width;
    st.top_span += span_new;
    return;
  }
  push_top(p, st, st.lambda, weight, width, span_new);
}

/// Drops the memory above λ1 (< λ); returns what it carried, κ ∫_{λ1}^{λ} w. Inlined into
/// step_segment, its one caller (as overwrite_top): g++ otherwise keeps one of them out of line.
template <NormalLaw Law, class S>
[[gnu::always_inline]] inline double cut_memory(const tangential_parameters<Law>& p, contact_state<S>& st, double lambda1) noexcept {
  auto& bands = st.bands;
  if (bands.back().level < lambda1) {  // within the top band: its width shrinks by the fall
    const double fall = st.lambda - lambda1;
    if (fall == 0) return 0;  // a pure tangential step: nothing to cut
    // A fall of at most half of λ is exact (Sterbenz), and so is the width it leaves; a larger
    // fall carries ulp(λ), which can exceed the new width itself: measure it from the level.
    st.top_width = lambda1 >= 0.5 * st.lambda ? st.top_width - fall : lambda1 - bands.back().level;
    st.top_span = force_drop(p.law, lambda1, st.top_width);
    return p.kappa * bands.back().weight * fall;
  }
  double carried = p.kappa * bands.back().weight * st.top_width, upper = bands.back().level;
  bands.pop_back();
  while (bands.back().level >= lambda1) {
    carried += p.kappa * bands.back().weight * (upper - bands.back().level);
    upper = bands.back().level;
    bands.pop_back();
  }
  st.top_width = lambda1 - bands.back().level;
  st.top_span = force_drop(p.law, lambda1, st.top_width);
  return carried + p.kappa * bands.back().weight * (upper - lambda1);
}

/// Rounding allowance of a walk down the stack: remainders within this fraction of the
/// amount walked are zero (the target is the value at a band boundary, e.g. a turning point).
inline constexpr double walk_rounding = 64 * std::numeric_limits<double>::epsilon();

/// Rewrites the top of the memory with w = s·f until the slip |rest| is taken up; returns
/// the part left over when the whole contact slides (gross slip), else 0.
template <NormalLaw Law, class S>
[[gnu::always_inline]] inline double overwrite_top(const tangential_parameters<Law>& p, contact_state<S>& st, double rest) noexcept {
  auto& bands = st.bands;
  const double s = rest > 0 ? 1.0 : -1.0;
  // above, above_span: width and force span popped so far
  double remaining = std::abs(rest), upper = st.lambda, above = 0, above_span = 0;
  const double tol = walk_rounding * std::abs(rest);
  // The merge error of the bands popped: kept in the new top band, except where the slip
  // exceeds the bound at their bottom by more than any spring's error (then exact again).
  double carried_error = 0;
  bool top_band = true;
  if (bands.back().weight == s * p.f) {  // a slip that continues: the top band is on the cone already,
    band& t = bands.back();              // has no room, and the walk passes it (as the loop would)
    if (remaining < st.slip_error) carried_error += t.merge_error;
    above = st.top_width;
    above_span = st.top_span;
    upper = t.level;
    bands.pop_back();
    top_band = false;
  }
  for (; !bands.empty(); top_band = false) {
    band& t = bands.back();
    const double room = p.kappa * (p.f - s * t.weight);
    const double extent = top_band ? st.top_width : upper - t.level;
    const double span = top_band ? st.top_span : t.force_span;
    if (room * extent > remaining + tol) {
      const double depth = remaining / room;  // of the new front below `upper`
      if (!(depth > 0) && above == 0) return 0;  // a slip below the smallest double: nothing moves
      if (depth < extent) {
        const double rewritten = force_drop(p.law, upper, depth);
        t.force_span = std::max(0.0, span - rewritten);  // a span is >= 0 but for rounding
        push_top(p, st, upper - depth, s * p.f, above + depth, above_span + rewritten);
        st.bands.back().merge_error += carried_error;  // a new band's is 0; a bottom band taken over keeps its own
        return 0;
      }
    }
    remaining = std::max(0.0, remaining - room * extent);
    if (remaining <= tol) remaining = 0;  // the slip ends at this band's bottom (a turning point)
    if (remaining < st.slip_error) carried_error += t.merge_error;
    above += extent;
    above_span += span;
    upper = t.level;
    bands.pop_back();
  }
  if (!(remaining < st.slip_error)) st.slip_error = 0;  // slid further than any spring's error
  bands.push_back({0, s * p.f, 0, 0, carried_error});
  st.top_width = st.lambda;
  st.top_span = p.law.force(st.lambda);
  return remaining;
}

/// The share of a segment from ζ0 to ζ1 that is in contact, where it crosses ζ = 0: from apart
/// (ζ0 < 0, no memory) into contact, its part beyond ζ = 0; from contact into separation
/// (ζ1 < 0), its part until ζ = 0. Only that part moves the contact, so the result (the new
/// band, the dissipation of the springs leaving) does not depend on a vertex inserted where the
/// segment crosses ζ = 0. 1 for a segment that does not cross.
inline double in_contact_share(bool in_contact, double zeta0, double zeta1) noexcept {
  if (in_contact) return zeta1 < 0 ? zeta0 / (zeta0 - zeta1) : 1.0;
  return zeta0 < 0 && zeta1 > 0 ? zeta1 / (zeta1 - zeta0) : 1.0;
}
template <class S>
double in_contact_part(const contact_state<S>& st, double zeta1, double dxi) noexcept {
  return dxi * in_contact_share(!st.bands.empty(), st.lambda, zeta1);  // exactly dxi when the share is 1
}

// The rare outcomes of a step, out of line: the common step's code stays compact.

/// A displacement-control target with a non-finite ζ1, ξ1 or Δξ, named.
[[noreturn, gnu::noinline, gnu::cold]] inline void refuse_displacement(double zeta1, double xi1) {
  if (!std::isfinite(zeta1)) throw invalid_parameter("displacement control", "zeta", zeta1, "finite");
  throw invalid_parameter("displacement control", "xi", xi1, "finite, and finitely far from the current xi");
}

[[noreturn, gnu::noinline, gnu::cold]] inline void refuse_segment(std::string_view law_name, double lambda1) {
  throw invalid_parameter(law_name, "lambda", lambda1, "a load parameter with a finite force and slip");
}

/// λ1 <= 0: every spring leaves, and with the memory any merge error is gone.
template <class S>
[[gnu::noinline]] step_result separate(contact_state<S>& st, double lambda1, double xi1) noexcept {
  st.bands.clear();
  st.top_width = st.top_span = st.slip_error = st.error_bound = 0;
  st.lambda = lambda1;
  st.xi = xi1;
  st.tangential_force = 0;
  return {step_regime::separated, 0};
}

/// f = 0 and a slip: nothing sticks, the memory is a zero band. Every spring slides, the
/// exact ones too: nothing of a merge is left.
template <NormalLaw Law, class S>
[[gnu::noinline]] step_result slide_frictionless(const tangential_parameters<Law>& p, contact_state<S>& st,
                                                 double rest) {
  st.bands.clear();
  st.bands.push_back({0, 0, 0, 0, 0});
  st.slip_error = 0;
  st.top_width = st.lambda;
  st.top_span = p.law.force(st.lambda);
  return {step_regime::gross_slip, rest};
}

/// The segment to (λ1, ξ1); dξ = ξ1 − ξ0 as the caller knows it (force control solves for
/// dξ itself, which ξ1 − ξ0 would round to an ulp of ξ).
template <NormalLaw Law, class S>
step_result step_segment(const tangential_parameters<Law>& p, contact_state<S>& st, double lambda1, double xi1,
                         double dxi) {
  const double lambda0 = st.bands.empty() ? 0.0 : st.lambda;
  const double span_new = lambda1 > lambda0 ? force_drop(p.law, lambda1, lambda1 - lambda0) : 0.0;
  if (!all_finite(span_new, dxi)) refuse_segment(p.law.name(), lambda1);
  if (p.track) add_dissipation(st, segment_dissipation(p, st, lambda1, dxi), p.law.name(), lambda1);
  if (!(lambda1 > 0)) return separate(st, lambda1, xi1);
  if (p.force_relative && st.bands.full()) make_room(p, st);  // before the step (force control: before its solve)
  double rest;  // the part of Δξ the memory must take up by slip
  if (lambda1 > lambda0) {
    const double width = lambda1 - lambda0;
    const double limit = p.f * p.kappa * width;
    // the clamp removes the rounding of κ·width where it is subnormal (ζ = 1e-310)
    const double w = std::abs(dxi) <= limit ? std::clamp(dxi / (p.kappa * width), -p.f, p.f) : std::copysign(p.f, dxi);
    rest = std::abs(dxi) <= limit ? 0.0 : dxi - std::copysign(limit, dxi);
    st.lambda = lambda0;  // after a separation λ may be stored negative; contact restarts at 0
    add_band(p, st, w, width, span_new);
  } else {
    rest = dxi + cut_memory(p, st, lambda1);
  }
  st.lambda = lambda1;
  st.xi = xi1;
  step_result result{step_regime::stuck, 0};
  if (rest != 0 && p.f > 0) {
    const double sliding = overwrite_top(p, st, rest);
    result = {sliding > 0 ? step_regime::gross_slip : step_regime::partial_slip, std::copysign(sliding, rest)};
  } else if (rest != 0) {
    result = slide_frictionless(p, st, rest);
  }
  const band& top = st.bands.back();
  st.tangential_force = top.force_below + top.weight * st.top_span;
  st.error_bound = present_error_bound(p, st);
  check_invariants(p, st);
  return result;
}

}  // namespace elfric::detail
