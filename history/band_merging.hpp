// SPDX-License-Identifier: MIT
// Merging bands of a full fixed stack (or within δ), with the rigorous bound on what a merge can change later (docs/history.md, "merging").
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include <elfric/history/contact_state.hpp>
#include <elfric/history/tangential_parameters.hpp>
#include <elfric/laws/law_access.hpp>

namespace elfric::detail {

/// Merging keeps F_x now (span-weighted weight); the bound Σ|Δw_j|·span_j holds for every
/// later state too, because shift-and-clip is non-expansive spring by spring (docs/history.md).
/// The mean of two weights |w| <= f stays in [−f, f]; the clamp removes its rounding.
inline double merged_weight(double f, double w1, double s1, double w2, double s2) noexcept {
  return s1 + s2 > 0 ? std::clamp((w1 * s1 + w2 * s2) / (s1 + s2), -f, f) : w1;
}
/// The adjacent pair (i, i + 1) of a stack whose merge bound 2|Δw| s_i s_{i+1}/(s_i + s_{i+1}) is
/// least (the first of equal bounds); |Δw| = gap(i), the scalar difference or the norm of the
/// vector one. Ordered so that s_i·s_{i+1} cannot underflow at tiny force scales.
template <class Bands, class Gap>
std::size_t cheapest_pair(const Bands& bands, Gap gap) noexcept {
  std::size_t best = 0;
  double best_bound = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < bands.size(); ++i) {
    const double s1 = bands[i].force_span, s2 = bands[i + 1].force_span;
    const double bound = s1 + s2 > 0 ? gap(i) * 2 * s1 * (s2 / (s1 + s2)) : 0.0;
    if (bound < best_bound) best_bound = bound, best = i;
  }
  return best;
}

/// What a merge of bands (w1 over [α, α + L1], span S1) and (w2 over the next L2, span S2)
/// into weight w can change in any later F_x (docs/history.md, "merging"): `inside` from
/// the springs of the merged band, `below` from the constant shift c of the springs below α,
/// `slip` = max |Δu| over all springs (ξ units).
struct merge_cost {
  double inside, below, slip;
};
template <NormalLaw Law>
merge_cost merge_error(const tangential_parameters<Law>& p, double alpha, double w1, double l1, double s1, double w2,
                       double l2, double s2,
                       double w) noexcept {
  const double k = alpha > 0 ? p.law.stiffness(alpha) : 0.0;  // F'(α): the springs below α
  const double d1 = w - w1, d2 = w - w2;
  // ∫(top − h) dF' over each band is S − L·F'(α) >= 0; a rounding allowance keeps it a bound
  const double rounding = 8 * std::numeric_limits<double>::epsilon() * std::abs(w1 - w2) * (s1 + s2);
  const double inside = std::abs(d1) * std::max(0.0, s1 - l1 * k) + std::abs(d2) * std::max(0.0, s2 - l2 * k) + rounding;
  const double shift = d1 * l1 + d2 * l2;  // c/κ
  return {inside, std::abs(shift) * k, p.kappa * std::max(std::abs(shift), std::abs(d2) * l2)};
}
/// Books a merge's cost: the merged band keeps what its springs carry, the bottom band what
/// the springs below carry (it goes last), the state the largest spring error.
template <class S>
void book_merge(contact_state<S>& st, band& merged, const merge_cost& cost) noexcept {
  merged.merge_error += cost.inside;
  st.bands[0].merge_error += cost.below;
  st.slip_error += cost.slip;
}
/// min(Σ_j merge_error_j, 2 f F_z): |F_x| and |F_x,exact| are both <= f F_z.
template <NormalLaw Law, class S>
double present_error_bound(const tangential_parameters<Law>& p, const contact_state<S>& st) noexcept {
  if (!(st.slip_error > 0)) return 0;
  double sum = 0;
  for (std::size_t j = 0; j < st.bands.size(); ++j) sum += st.bands[j].merge_error;
  return std::min(sum, 2 * p.f * p.law.force(st.lambda));
}

/// merge_rule::least_bound: a full stack merges the adjacent pair whose merge bound Σ|Δw|·span
/// is least, with the span-weighted weight (F_x unchanged now); merge_error books what it can
/// change later. top_end: the top of the current top band (the level of the band about to be pushed).
template <NormalLaw Law, class S>
void merge_cheapest(const tangential_parameters<Law>& p, contact_state<S>& st, double top_end) noexcept {
  auto& bands = st.bands;
  const std::size_t best =
      cheapest_pair(bands, [&](std::size_t i) { return std::abs(bands[i].weight - bands[i + 1].weight); });
  band& lo = bands[best];
  const band& hi = bands[best + 1];
  const double hi_top = best + 2 < bands.size() ? bands[best + 2].level : top_end;
  const double w = merged_weight(p.f, lo.weight, lo.force_span, hi.weight, hi.force_span);
  const merge_cost cost = merge_error(p, lo.level, lo.weight, hi.level - lo.level, lo.force_span, hi.weight,
                                      hi_top - hi.level, hi.force_span, w);
  lo.merge_error += hi.merge_error;
  lo.weight = w;
  lo.force_span += hi.force_span;
  bands.erase_above(best);
  book_merge(st, lo, cost);
}

/// merge_rule::force_relative: merges the adjacent pair among the first `count` bands whose
/// error is least relative to the normal force at which it can show (docs/history.md,
/// "merging"); make_room calls it when a step starts. The merged weight is the width-weighted
/// mean, which keeps what the pair's springs carry below it (c = 0): once λ falls below the
/// pair, the springs below are exact with respect to this merge, so an error made high in an
/// impact is not left on the bottom springs, where unloading meets it at a small F_z. The
/// merge moves F_x by J = Σ(w̄ − w_k)·span_k (second order), which merge_error's `inside`
/// bounds (the exact springs' force is the pair's); the bands above absorb J in force_below.
/// Candidate i (bands i, i + 1, the lower at level α) costs its `inside`, with F'(α)
/// extrapolated from the pair's mean slopes, over F(α): the smallest F_z at which any of it is
/// visible (for the bottom pair, F(0) = 0, over F at its middle boundary). O(size), two
/// divisions, one law evaluation (merge_error's for the pair chosen).
/// top_end: the top of the current top band (the level of the band about to be pushed).
template <NormalLaw Law, class S>
void merge_force_relative(const tangential_parameters<Law>& p, contact_state<S>& st, double top_end,
                          std::size_t count) noexcept {
  auto& bands = st.bands;
  const std::size_t n = bands.size();
  // Levels in units of top_end and forces in units of F(top_end) = Σ spans: the cross products
  // below are of numbers <= 1, which neither overflow nor underflow at extreme scales.
  double total = 0;
  for (std::size_t i = 0; i < n; ++i) total += bands[i].force_span;
  const double rl = 1 / top_end, rf = total > 0 ? 1 / total : 0.0;
  // cost_i = num_i / den_i, compared as num_i·den_best < num_best·den_i (no division per pair);
  // 1/0 is the infinite cost of the start (and of a pair with error but no force below it).
  std::size_t best = 0;
  double best_num = 1, best_den = 0;
  double force_level = 0;  // F(level_i) / total: the spans telescope
  for (std::size_t i = 0; i + 1 < count; ++i) {
    const band& lo = bands[i];
    const band& hi = bands[i + 1];
    const double l1 = (hi.level - lo.level) * rl;
    const double l2 = ((i + 2 < n ? bands[i + 2].level : top_end) - hi.level) * rl;
    const double s1 = lo.force_span * rf, s2 = hi.force_span * rf;
    const double dw = std::abs(lo.weight - hi.weight);
    const double l = l1 + l2;
    double num, den;
    if (i == 0) {  // K = F'(0) = 0: inside = |Δw|(L2 S1 + L1 S2)/(L1 + L2)
      num = dw * (l2 * s1 + l1 * s2) * l;
      den = l * l * s1;
    } else {
      // S1 − L1 K and S2 − L2 K with K = F'(α) extrapolated linearly from the mean slopes
      // S1/L1 and S2/L2: (S2 L1 − S1 L2)·L1/(L2 L), (S2 L1 − S1 L2)(2L1 + L2)/(L1 L); then
      // inside = |Δw|(S2 L1 − S1 L2)(3L1 + L2)/L².
      num = dw * std::max(0.0, s2 * l1 - s1 * l2) * (3 * l1 + l2);
      den = l * l * force_level;
    }
    if (!(num > 0)) num = 0, den = 1;  // nothing to lose (zero-width bands, a linear F)
    if (num * best_den < best_num * den) best_num = num, best_den = den, best = i;
    force_level += s1;
  }
  band& lo = bands[best];
  const band& hi = bands[best + 1];
  const double l1 = hi.level - lo.level;
  const double l2 = (best + 2 < n ? bands[best + 2].level : top_end) - hi.level;
  // The mean of two weights |w| <= f stays in [−f, f]; the clamp removes its rounding.
  const double w = l1 + l2 > 0 ? std::clamp((lo.weight * l1 + hi.weight * l2) / (l1 + l2), -p.f, p.f)
                               : merged_weight(p.f, lo.weight, lo.force_span, hi.weight, hi.force_span);
  const merge_cost cost = merge_error(p, lo.level, lo.weight, l1, lo.force_span, hi.weight, l2, hi.force_span, w);
  const double jump = (w - lo.weight) * lo.force_span + (w - hi.weight) * hi.force_span;
  lo.merge_error += hi.merge_error;
  lo.weight = w;
  lo.force_span += hi.force_span;
  bands.erase_above(best);
  for (std::size_t k = best + 1; k < bands.size(); ++k) bands[k].force_below += jump;
  book_merge(st, lo, cost);
}

/// A full stack merges when a step starts, not during it: force control solves for the Δξ
/// that ends with the target F_x on the state it starts from, and a merge moves F_x (by J), so
/// a displacement replay of a force-controlled path must merge at the same point. A step that
/// starts with a free place pushes at most one band net (a push after a slip follows a pop):
/// push_top's merge is then never needed (it stays as a guard).
template <NormalLaw Law, class S>
[[gnu::noinline]] void make_room(const tangential_parameters<Law>& p, contact_state<S>& st) noexcept {
  auto& bands = st.bands;
  if (!bands.full()) return;
  band& top = bands.back();
  top.force_span = st.top_span;  // final for the merge; the top band's own is otherwise unused
  const double top_level = top.level;
  // The top band is still open (the step may extend, cut or slip into it): it merges only
  // when it must (two places)
  merge_force_relative(p, st, st.lambda, bands.size() > 2 ? bands.size() - 1 : bands.size());
  const band& now = bands.back();
  if (now.level != top_level) {  // the top pair merged: the merged band is the top band
    st.top_width += top_level - now.level;
    st.top_span = now.force_span;
  }
  st.tangential_force = now.force_below + now.weight * st.top_span;
}

}  // namespace elfric::detail
