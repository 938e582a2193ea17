// SPDX-License-Identifier: MIT
// The history engine: any NormalLaw becomes a tangential law with memory (Jäger's reduced friction model; docs/theory.md).
//
// The state is a stack of bands of constant traction weight w(λ), |w| <= f; then
//   F_x = Σ w_j [F(λ_{j+1}) − F(λ_j)],   q(x) = Σ w_j [p(x;λ_{j+1}) − p(x;λ_j)],
//   ξ − ξ_slid = κ Σ w_j (λ_{j+1} − λ_j).
// A step is a straight segment in (λ, ξ); its end state is exact with no sub-stepping:
// material touching during the step gets w = clamp(Δξ/(κΔλ), ±f); when λ falls the bands
// above are cut and what they carried joins Δξ; the rest of Δξ overwrites the top of the
// stack with w = ±f down to the level where it is taken up (the paper's no / partial /
// complete overlap). Each step pops some bands, rewrites one and pushes at most two:
// amortised O(1) law evaluations, no allocation with fixed storage, no virtual calls.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <optional>
#include <utility>

#include <boost/math/tools/roots.hpp>
#include <fmt/format.h>

#include <elfric/history/contact_state.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Where the contact slips now: the stick zone is the contact area at stick_level.
struct slip_zone {
  double stick_level;     ///< λ* (ζ* for 3D laws); equals λ when fully stuck, 0 in gross slip
  double stick_radius;    ///< c = a(λ*)
  double contact_radius;  ///< a = a(λ)
  int direction;          ///< sign of the slip traction in the slip zone (0 when fully stuck)
};

/// One-sided tangent stiffnesses for implicit codes.
struct tangent_stiffness {
  double dfx_dxi_forward;   ///< ∂F_x/∂ξ for increasing ξ
  double dfx_dxi_backward;  ///< ∂F_x/∂ξ for decreasing ξ
  double dfx_dzeta_loading;    ///< ∂F_x/∂ζ at fixed ξ for increasing ζ
  double dfx_dzeta_unloading;  ///< ∂F_x/∂ζ at fixed ξ for decreasing ζ
};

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

template <NormalLaw Law>
class vector_tangential_law;

template <NormalLaw Law>
class tangential_law {
  // The two-component engine reuses the walk, merge and dissipation algebra (vector_tangential_law.hpp).
  template <NormalLaw L>
  friend class vector_tangential_law;

 public:
  tangential_law(Law law, double friction_coefficient, double compliance_ratio,
                 history_options options = {})
      : law_(std::move(law)),
        f_(detail::require_zero_or_normal("tangential law", "friction coefficient f", friction_coefficient)),
        kappa_(detail::require_normal_positive("tangential law", "kappa", compliance_ratio)),
        delta_(detail::require_nonnegative("tangential law", "merge tolerance", options.merge_tolerance)),
        track_(options.track_dissipation && Law::has_finite_approach),
        force_relative_(options.full_stack_merge == merge_rule::force_relative) {}

  [[nodiscard]] const Law& law() const noexcept { return law_; }
  [[nodiscard]] double friction_coefficient() const noexcept { return f_; }
  [[nodiscard]] double compliance_ratio() const noexcept { return kappa_; }

  // ---- steps ---------------------------------------------------------------------------

  /// Displacement control: the straight segment from the current (ζ, ξ) to (ζ1, ξ1).
  /// Throws invalid_parameter for a non-finite ζ1 or ξ1 (or one whose F_z or Δξ overflows);
  /// a refused step leaves the state alone.
  template <class S>
  step_result step(contact_state<S>& st, double zeta1, double xi1) const
    requires(Law::has_finite_approach)
  {
    if (!std::isfinite(zeta1)) throw invalid_parameter("displacement control", "zeta", zeta1, "finite");
    if (!std::isfinite(xi1) || !std::isfinite(xi1 - st.xi))
      throw invalid_parameter("displacement control", "xi", xi1, "finite, and finitely far from the current xi");
    return advance(st, zeta1, xi1, in_contact_part(st, zeta1, xi1 - st.xi));
  }
  /// Normal step at constant ξ; tangential step at constant ζ.
  template <class S>
  step_result step_normal(contact_state<S>& st, double zeta1) const
    requires(Law::has_finite_approach)
  {
    return step(st, zeta1, st.xi);
  }
  template <class S>
  step_result step_tangential(contact_state<S>& st, double xi1) const
    requires(Law::has_finite_approach)
  {
    return step(st, st.lambda, xi1);
  }

  /// Force control to (F_z1, F_x1): λ1 from the inverse law, then the ξ1 at which the
  /// straight segment ends with F_x1 (unique while |F_x1| < f F_z1). For 2D laws the
  /// segment is straight in the law's own parameter and ξ is not defined.
  /// Throws model_error at or beyond sliding or when the ξ it needs overflows, invalid_parameter for non-finite input.
  template <class S>
  step_result step_force(contact_state<S>& st, double normal_force, double tangential_force) const {
    if (!std::isfinite(normal_force) || normal_force < 0)
      throw invalid_parameter("force control", "Fz", normal_force, "finite and >= 0");
    if (!std::isfinite(tangential_force))
      throw invalid_parameter("force control", "Fx", tangential_force, "finite");
    if (normal_force == 0) {
      if (tangential_force != 0)
        throw model_error(fmt::format("force control: Fx = {} with Fz = 0: the bodies are apart", tangential_force));
      return advance(st, 0.0, st.xi, 0.0);
    }
    // The documented test, exactly: |F_x| < f F_z is accepted, however close to the limit.
    if (!(std::abs(tangential_force) < f_ * normal_force))
      throw model_error(fmt::format(
          "force control: |Fx| = {} >= f*Fz = {}: the contact slides; use displacement control",
          std::abs(tangential_force), f_ * normal_force));
    const double lambda1 = approach(law_, normal_force);
    if (!(lambda1 > 0) || !std::isfinite(lambda1))
      throw model_error(fmt::format("force control: the law {} gives no approach for Fz = {}", law_.name(), normal_force));
    // merge_rule::force_relative: a merge moves F_x, so a full stack merges before the solve,
    // not during the step (on a copy until the solve succeeds: a refused step leaves the state alone).
    std::optional<contact_state<S>> merged;
    if (force_relative_ && st.bands.full()) make_room(merged.emplace(st));
    // Δξ is solved and applied relative to the segment: ξ may be far larger than the slip.
    const double dxi = displacement_for_force(merged ? *merged : st, lambda1, tangential_force, normal_force);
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
    if (!merged) return advance(st, lambda1, xi1, dxi);
    const step_result result = advance(*merged, lambda1, xi1, dxi);
    st = *merged;
    return result;
  }

  /// Proportional loading dF_x = tanβ dF_z from the current state to F_z1 (the paper's
  /// eqs. 12–13): no slip while |tanβ| < f on a rising load.
  template <class S>
  step_result step_proportional(contact_state<S>& st, double normal_force, double tan_beta) const {
    const double fz0 = law_.force(st.lambda);
    return step_force(st, normal_force, st.tangential_force + tan_beta * (normal_force - fz0));
  }

  // ---- queries (no side effects) ---------------------------------------------------------

  template <class S>
  [[nodiscard]] double normal_force(const contact_state<S>& st) const noexcept { return law_.force(st.lambda); }

  template <class S>
  [[nodiscard]] slip_zone slip(const contact_state<S>& st) const noexcept {
    const double a = law_.contact_radius(st.lambda);
    if (st.bands.empty()) return {st.lambda, a, a, 0};
    const band& top = st.bands.back();
    if (f_ == 0) return {0, 0, a, 0};  // nothing can stick: the whole contact slips (with zero traction)
    if (std::abs(top.weight) < f_) return {st.lambda, a, a, 0};
    // the bottom band slipping is gross slip: no stick zone, even where a(0+) > 0 (flat punch)
    const double c = top.level > 0 ? law_.contact_radius(top.level) : 0.0;
    return {top.level, c, a, top.weight > 0 ? 1 : -1};
  }

  /// q(x) = Σ w_j [p(x;λ_{j+1}) − p(x;λ_j)]; O(bands that x lies in).
  template <class S>
  [[nodiscard]] double traction(const contact_state<S>& st, double x) const noexcept {
    double q = 0, upper = st.lambda;
    for (std::size_t j = st.bands.size(); j-- > 0;) {
      const band& b = st.bands[j];
      if (law_.pressure(x, upper) == 0 && law_.contact_radius(upper) <= std::abs(x)) break;
      q += b.weight * pressure_difference(law_, x, upper, b.level);
      upper = b.level;
    }
    return q;
  }
  template <class S>
  [[nodiscard]] double pressure(const contact_state<S>& st, double x) const noexcept {
    return law_.pressure(x, st.lambda);
  }

  template <class S>
  [[nodiscard]] tangent_stiffness stiffness(const contact_state<S>& st) const noexcept {
    if (st.bands.empty() || !(st.lambda > 0)) return {0, 0, 0, 0};
    const double k_top = law_.stiffness(st.lambda);
    const band& top = st.bands.back();
    double unloading = 0;
    if (f_ > 0 && std::abs(top.weight) >= f_) {
      const int s = top.weight > 0 ? 1 : -1;
      unloading = s * f_ * (k_top - front_stiffness(st, s));
    }
    return {front_stiffness(st, +1) / kappa_, front_stiffness(st, -1) / kappa_, 0.0, unloading};
  }

  /// Stored tangential energy E_t = ∫ w(h) u(h) F'(h) dh with u(h) = κ ∫_h^λ w (docs/theory.md).
  template <class S>
  [[nodiscard]] double stored_energy(const contact_state<S>& st) const noexcept
    requires(Law::has_finite_approach)
  {
    double energy = 0, u_upper = 0, upper = st.lambda;
    for (std::size_t j = st.bands.size(); j-- > 0;) {
      const band& b = st.bands[j];
      const bool top = j + 1 == st.bands.size();
      const double span = top ? st.top_span : b.force_span;
      const double width = top ? st.top_width : upper - b.level;
      const double tail = force_integral(law_, upper) - force_integral(law_, b.level) - width * law_.force(b.level);
      energy += b.weight * u_upper * span + kappa_ * b.weight * b.weight * tail;
      u_upper += kappa_ * b.weight * width;
      upper = b.level;
    }
    return energy;
  }

 private:
  // ---- the segment ----------------------------------------------------------------------

  /// A segment from apart (ζ0 < 0) into contact: only its part beyond ζ = 0 moves the
  /// contact, so the result does not depend on a vertex inserted where it crosses ζ = 0.
  template <class S>
  static double in_contact_part(const contact_state<S>& st, double zeta1, double dxi) noexcept {
    if (!st.bands.empty() || !(st.lambda < 0) || !(zeta1 > 0)) return dxi;
    return dxi * (zeta1 / (zeta1 - st.lambda));
  }

  /// The segment to (λ1, ξ1); dξ = ξ1 − ξ0 as the caller knows it (force control solves for
  /// dξ itself, which ξ1 − ξ0 would round to an ulp of ξ).
  template <class S>
  step_result advance(contact_state<S>& st, double lambda1, double xi1, double dxi) const {
    const double lambda0 = st.bands.empty() ? 0.0 : st.lambda;
    const double span_new = lambda1 > lambda0 ? force_drop(law_, lambda1, lambda1 - lambda0) : 0.0;
    if (!std::isfinite(span_new) || !std::isfinite(dxi))
      throw invalid_parameter(law_.name(), "lambda", lambda1, "a load parameter with a finite force and slip");
    // The work of every spring is >= 0; rounding of the moments (a flat punch's are 0 − 0) is not.
    const double work = track_ ? std::max(0.0, segment_dissipation(st, lambda1, dxi)) : 0.0;
    if (!std::isfinite(st.dissipation + work))
      throw model_error(fmt::format("{}: the dissipation of the step to lambda = {} overflows", law_.name(), lambda1));
    st.dissipation += work;
    if (!(lambda1 > 0)) {  // every spring leaves: the memory, and with it any merge error, is gone
      st.bands.clear();
      st.top_width = st.top_span = st.slip_error = st.error_bound = 0;
      st.lambda = lambda1;
      st.xi = xi1;
      st.tangential_force = 0;
      return {step_regime::separated, 0};
    }
    if (force_relative_ && st.bands.full()) make_room(st);  // before the step (force control: before its solve)
    double rest;  // the part of Δξ the memory must take up by slip
    if (lambda1 > lambda0) {
      const double width = lambda1 - lambda0;
      const double limit = f_ * kappa_ * width;
      // the clamp removes the rounding of κ·width where it is subnormal (ζ = 1e-310)
      const double w = std::abs(dxi) <= limit ? std::clamp(dxi / (kappa_ * width), -f_, f_) : std::copysign(f_, dxi);
      rest = std::abs(dxi) <= limit ? 0.0 : dxi - std::copysign(limit, dxi);
      st.lambda = lambda0;  // after a separation λ may be stored negative; contact restarts at 0
      add_band(st, w, width, span_new);
    } else {
      rest = dxi + cut(st, lambda1);
    }
    st.lambda = lambda1;
    st.xi = xi1;
    step_result result{step_regime::stuck, 0};
    if (rest != 0 && f_ > 0) {
      const double sliding = overwrite(st, rest);
      result = {sliding > 0 ? step_regime::gross_slip : step_regime::partial_slip, std::copysign(sliding, rest)};
    } else if (rest != 0) {  // f = 0: nothing sticks; the memory is a zero band
      st.bands.clear();  // every spring slides, the exact ones too: nothing of a merge is left
      st.bands.push_back({0, 0, 0, 0, 0});
      st.slip_error = 0;
      st.top_width = st.lambda;
      st.top_span = law_.force(st.lambda);
      result = {step_regime::gross_slip, rest};
    }
    const band& top = st.bands.back();
    st.tangential_force = top.force_below + top.weight * st.top_span;
    st.error_bound = present_error_bound(st);
    check_invariants(st);
    return result;
  }

  /// New material of the given width above the current λ, with weight w. A full fixed
  /// stack first merges its cheapest pair; with δ > 0 a band close in weight to the top is
  /// merged into it.
  template <class S>
  void add_band(contact_state<S>& st, double weight, double width, double span_new) const noexcept {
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
    if (delta_ > 0 && std::abs(top.weight - weight) <= delta_ * f_ && std::abs(weight) < f_) {
      const double w = merged_weight(top.weight, top.force_span, weight, span_new);
      book_merge(st, top, merge_error(top.level, top.weight, st.top_width, top.force_span, weight, width, span_new, w));
      top.weight = w;
      st.top_width += width;
      st.top_span += span_new;
      return;
    }
    push_top(st, st.lambda, weight, width, span_new);
  }

  /// Pushes the top band [level, level + width) above the (finalised) current top.
  template <class S>
  void push_top(contact_state<S>& st, double level, double weight, double width, double span) const noexcept {
    auto& bands = st.bands;
    if (level <= bands.back().level) {  // the top band is narrower than the spacing of doubles there
      if (bands.size() == 1) {  // ... and it is the bottom band: the new band takes its place
        bands.back().weight = weight;
        st.top_width = width;
        st.top_span = span;
        return;
      }
      absorb_unresolved_top(st);
    }
    if (bands.full()) {
      if (force_relative_) merge_force_relative(st, level, bands.size());  // not reached: make_room came first
      else merge_cheapest(st, level);
    }
    const band& below = bands.back();
    bands.push_back({level, weight, 0, below.force_below + below.weight * below.force_span, 0});
    st.top_width = width;
    st.top_span = span;
  }

  /// The finalised top band is narrower than the spacing of doubles at its level (its width
  /// was kept exactly, e.g. 1e-300 at λ = 1): a band above it would share its level. Its force
  /// span is below the rounding of F there (≲ ε·λF'(λ)), so it joins the band below with the
  /// span-weighted weight: F_x is unchanged to rounding, and the levels stay strictly increasing.
  template <class S>
  void absorb_unresolved_top(contact_state<S>& st) const noexcept {
    auto& bands = st.bands;
    const band top = bands.back();
    bands.pop_back();
    band& below = bands.back();
    below.weight = merged_weight(below.weight, below.force_span, top.weight, top.force_span);
    below.force_span += top.force_span;
    below.merge_error += top.merge_error;
  }

  /// Merging keeps F_x now (span-weighted weight); the bound Σ|Δw_j|·span_j holds for every
  /// later state too, because shift-and-clip is non-expansive spring by spring (docs/history.md).
  /// The mean of two weights |w| <= f stays in [−f, f]; the clamp removes its rounding.
  double merged_weight(double w1, double s1, double w2, double s2) const noexcept {
    return s1 + s2 > 0 ? std::clamp((w1 * s1 + w2 * s2) / (s1 + s2), -f_, f_) : w1;
  }
  /// 2|w1 − w2| s1 s2/(s1 + s2), ordered so that s1·s2 cannot underflow at tiny force scales.
  static double merge_bound(double w1, double s1, double w2, double s2) noexcept {
    return s1 + s2 > 0 ? std::abs(w1 - w2) * 2 * s1 * (s2 / (s1 + s2)) : 0.0;
  }

  /// What a merge of bands (w1 over [α, α + L1], span S1) and (w2 over the next L2, span S2)
  /// into weight w can change in any later F_x (docs/history.md, "merging"): `inside` from
  /// the springs of the merged band, `below` from the constant shift c of the springs below α,
  /// `slip` = max |Δu| over all springs (ξ units).
  struct merge_cost {
    double inside, below, slip;
  };
  merge_cost merge_error(double alpha, double w1, double l1, double s1, double w2, double l2, double s2,
                         double w) const noexcept {
    const double k = alpha > 0 ? law_.stiffness(alpha) : 0.0;  // F'(α): the springs below α
    const double d1 = w - w1, d2 = w - w2;
    // ∫(top − h) dF' over each band is S − L·F'(α) >= 0; a rounding allowance keeps it a bound
    const double rounding = 8 * std::numeric_limits<double>::epsilon() * std::abs(w1 - w2) * (s1 + s2);
    const double inside = std::abs(d1) * std::max(0.0, s1 - l1 * k) + std::abs(d2) * std::max(0.0, s2 - l2 * k) + rounding;
    const double shift = d1 * l1 + d2 * l2;  // c/κ
    return {inside, std::abs(shift) * k, kappa_ * std::max(std::abs(shift), std::abs(d2) * l2)};
  }
  /// Books a merge's cost: the merged band keeps what its springs carry, the bottom band what
  /// the springs below carry (it goes last), the state the largest spring error.
  template <class S>
  static void book_merge(contact_state<S>& st, band& merged, const merge_cost& cost) noexcept {
    merged.merge_error += cost.inside;
    st.bands[0].merge_error += cost.below;
    st.slip_error += cost.slip;
  }
  /// min(Σ_j merge_error_j, 2 f F_z): |F_x| and |F_x,exact| are both <= f F_z.
  template <class S>
  double present_error_bound(const contact_state<S>& st) const noexcept {
    if (!(st.slip_error > 0)) return 0;
    double sum = 0;
    for (std::size_t j = 0; j < st.bands.size(); ++j) sum += st.bands[j].merge_error;
    return std::min(sum, 2 * f_ * law_.force(st.lambda));
  }

  /// merge_rule::least_bound: a full stack merges the adjacent pair whose merge bound Σ|Δw|·span
  /// is least, with the span-weighted weight (F_x unchanged now); merge_error books what it can
  /// change later. top_end: the top of the current top band (the level of the band about to be pushed).
  template <class S>
  void merge_cheapest(contact_state<S>& st, double top_end) const noexcept {
    auto& bands = st.bands;
    std::size_t best = 0;
    double best_bound = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i + 1 < bands.size(); ++i) {
      const double bound = merge_bound(bands[i].weight, bands[i].force_span, bands[i + 1].weight,
                                       bands[i + 1].force_span);
      if (bound < best_bound) best_bound = bound, best = i;
    }
    band& lo = bands[best];
    const band& hi = bands[best + 1];
    const double hi_top = best + 2 < bands.size() ? bands[best + 2].level : top_end;
    const double w = merged_weight(lo.weight, lo.force_span, hi.weight, hi.force_span);
    const merge_cost cost = merge_error(lo.level, lo.weight, hi.level - lo.level, lo.force_span, hi.weight,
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
  template <class S>
  void merge_force_relative(contact_state<S>& st, double top_end, std::size_t count) const noexcept {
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
    const double w = l1 + l2 > 0 ? std::clamp((lo.weight * l1 + hi.weight * l2) / (l1 + l2), -f_, f_)
                                 : merged_weight(lo.weight, lo.force_span, hi.weight, hi.force_span);
    const merge_cost cost = merge_error(lo.level, lo.weight, l1, lo.force_span, hi.weight, l2, hi.force_span, w);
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
  template <class S>
  [[gnu::noinline]] void make_room(contact_state<S>& st) const noexcept {
    auto& bands = st.bands;
    if (!bands.full()) return;
    band& top = bands.back();
    top.force_span = st.top_span;  // final for the merge; the top band's own is otherwise unused
    const double top_level = top.level;
    // The top band is still open (the step may extend, cut or slip into it): it merges only
    // when it must (two places)
    merge_force_relative(st, st.lambda, bands.size() > 2 ? bands.size() - 1 : bands.size());
    const band& now = bands.back();
    if (now.level != top_level) {  // the top pair merged: the merged band is the top band
      st.top_width += top_level - now.level;
      st.top_span = now.force_span;
    }
    st.tangential_force = now.force_below + now.weight * st.top_span;
  }

  /// Drops the memory above λ1 (< λ); returns what it carried, κ ∫_{λ1}^{λ} w.
  template <class S>
  double cut(contact_state<S>& st, double lambda1) const noexcept {
    auto& bands = st.bands;
    if (bands.back().level < lambda1) {  // within the top band: its width shrinks by the fall
      const double fall = st.lambda - lambda1;
      if (fall == 0) return 0;  // a pure tangential step: nothing to cut
      // A fall of at most half of λ is exact (Sterbenz), and so is the width it leaves; a larger
      // fall carries ulp(λ), which can exceed the new width itself: measure it from the level.
      st.top_width = lambda1 >= 0.5 * st.lambda ? st.top_width - fall : lambda1 - bands.back().level;
      st.top_span = force_drop(law_, lambda1, st.top_width);
      return kappa_ * bands.back().weight * fall;
    }
    double carried = kappa_ * bands.back().weight * st.top_width, upper = bands.back().level;
    bands.pop_back();
    while (bands.back().level >= lambda1) {
      carried += kappa_ * bands.back().weight * (upper - bands.back().level);
      upper = bands.back().level;
      bands.pop_back();
    }
    st.top_width = lambda1 - bands.back().level;
    st.top_span = force_drop(law_, lambda1, st.top_width);
    return carried + kappa_ * bands.back().weight * (upper - lambda1);
  }

  /// Rewrites the top of the memory with w = s·f until the slip |rest| is taken up; returns
  /// the part left over when the whole contact slides (gross slip), else 0.
  template <class S>
  double overwrite(contact_state<S>& st, double rest) const noexcept {
    auto& bands = st.bands;
    const double s = rest > 0 ? 1.0 : -1.0;
    // above, above_span: width and force span popped so far
    double remaining = std::abs(rest), upper = st.lambda, above = 0, above_span = 0;
    const double tol = walk_rounding * std::abs(rest);
    // The merge error of the bands popped: kept in the new top band, except where the slip
    // exceeds the bound at their bottom by more than any spring's error (then exact again).
    double carried_error = 0;
    for (bool top_band = true; !bands.empty(); top_band = false) {
      band& t = bands.back();
      const double room = kappa_ * (f_ - s * t.weight);
      const double extent = top_band ? st.top_width : upper - t.level;
      const double span = top_band ? st.top_span : t.force_span;
      if (room * extent > remaining + tol) {
        const double depth = remaining / room;  // of the new front below `upper`
        if (!(depth > 0) && above == 0) return 0;  // a slip below the smallest double: nothing moves
        if (depth < extent) {
          const double rewritten = force_drop(law_, upper, depth);
          t.force_span = std::max(0.0, span - rewritten);  // a span is >= 0 but for rounding
          push_top(st, upper - depth, s * f_, above + depth, above_span + rewritten);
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
    bands.push_back({0, s * f_, 0, 0, carried_error});
    st.top_width = st.lambda;
    st.top_span = law_.force(st.lambda);
    return remaining;
  }

  /// Rounding allowance of a walk down the stack: remainders within this fraction of the
  /// amount walked are zero (the target is the value at a band boundary, e.g. a turning point).
  static constexpr double walk_rounding = 64 * std::numeric_limits<double>::epsilon();

  /// The Δξ of the straight segment to λ1 that ends with F_x = target (force control);
  /// reads the state only, mirroring advance(). |target| < f·F_z was checked by the caller.
  template <class S>
  double displacement_for_force(const contact_state<S>& st, double lambda1, double target, double normal_force) const {
    const auto& bands = st.bands;
    const double lambda0 = bands.empty() ? 0.0 : st.lambda;
    if (lambda1 > lambda0) {
      const double width = lambda1 - lambda0;
      const double span = force_drop(law_, lambda1, width);
      const double w = (target - st.tangential_force) / span;
      if (std::abs(w) <= f_) return kappa_ * w * width;
      const double s = w > 0 ? 1.0 : -1.0;
      const double left = target - (st.tangential_force + s * f_ * span);
      const double limit_slip = kappa_ * s * f_ * width;
      if (!(s * left > 0)) return limit_slip;  // |w| > f by rounding only
      return limit_slip + slip_for_force(st, bands.size(), lambda0, st.top_width, st.top_span, left, normal_force);
    }
    std::size_t j = bands.size();
    double carried, extent;
    if (bands[j - 1].level < lambda1) {
      carried = kappa_ * bands[j - 1].weight * (st.lambda - lambda1);
      extent = st.top_width - (st.lambda - lambda1);
    } else {
      carried = kappa_ * bands[j - 1].weight * st.top_width;
      double upper = bands[--j].level;
      while (bands[j - 1].level >= lambda1) {
        carried += kappa_ * bands[j - 1].weight * (upper - bands[j - 1].level);
        upper = bands[--j].level;
      }
      carried += kappa_ * bands[j - 1].weight * (upper - lambda1);
      extent = lambda1 - bands[j - 1].level;
    }
    const band& b = bands[j - 1];
    const double span = force_drop(law_, lambda1, extent);
    const double fx_cut = b.force_below + b.weight * span;
    return slip_for_force(st, j, lambda1, extent, span, target - fx_cut, normal_force) - carried;
  }

  /// Slip (ξ units) that raises F_x by `change` by overwriting bands [0, count) from
  /// `upper`; the first of them has the given extent and force span. A change equal to the
  /// force at a band boundary (within walk_rounding) puts the front exactly there.
  template <class S>
  double slip_for_force(const contact_state<S>& st, std::size_t count, double upper, double extent,
                        double span, double change, double normal_force) const {
    if (change == 0) return 0;
    const double s = change > 0 ? 1.0 : -1.0;
    const double tol = walk_rounding * std::abs(change);
    double remaining = std::abs(change), slip = 0;
    for (std::size_t j = count; j-- > 0;) {
      const band& b = st.bands[j];
      if (j + 1 != count) extent = upper - b.level, span = b.force_span;
      const double room = f_ - s * b.weight;
      const double capacity = room * span;
      if (capacity > remaining + tol)
        return s * (slip + kappa_ * room * front_depth(upper, extent, remaining / room));
      remaining -= capacity;
      slip += kappa_ * room * extent;
      if (remaining <= tol) return s * slip;  // the front at this band's bottom, exactly
      upper = b.level;
    }
    // The whole stack rewritten: the target is the sliding limit to within the rounding of
    // the cached spans against F_z (the caller checked |F_x| < f F_z); a larger gap means the
    // law's inverse disagrees with its force.
    if (remaining > 1e-9 * f_ * normal_force)
      throw model_error(fmt::format("force control: Fx change {} exceeds the contact's sliding limit by {} "
                                    "(the law's approach(Fz) disagrees with its force)", change, remaining));
    return s * slip;
  }

  /// The depth d in [0, extent] below `upper` with F(upper) − F(upper − d) = need. The
  /// bracket is checked with the values the law gives, so no rounding sign can invert it.
  double front_depth(double upper, double extent, double need) const {
    if (!(need > 0) || !(extent > 0)) return 0;
    const double at_extent = force_drop(law_, upper, extent) - need;
    if (!(at_extent > 0)) return extent;
    std::uintmax_t iters = 100;
    try {
      const auto [lo, hi] = boost::math::tools::toms748_solve(
          [&](double depth) { return force_drop(law_, upper, depth) - need; }, 0.0, extent, -need, at_extent,
          boost::math::tools::eps_tolerance<double>(50), iters);
      return 0.5 * (lo + hi);
    } catch (const std::exception& e) {  // Boost's errors are not the library's: translate
      throw model_error(fmt::format("force control: no slip front for Fx (law {}): {}", law_.name(), e.what()));
    }
  }

  /// F'(U) at the top U of the highest band that can still take slip in direction s.
  template <class S>
  double front_stiffness(const contact_state<S>& st, int s) const noexcept {
    double upper = st.lambda;
    for (std::size_t j = st.bands.size(); j-- > 0;) {
      if (f_ - s * st.bands[j].weight > 0) return law_.stiffness(upper);
      upper = st.bands[j].level;
    }
    return 0;
  }

  // ---- exact dissipation of a straight segment (docs/history.md, "Dissipation") ----------
  //
  // Spring h (density dF'(h)) sticks until its free motion reaches a bound ±fκ(ζ(t) − h),
  // then rides it; friction work f·k(h)(ζ(t) − h)·ρ dt with slip rate ρ = sΔξ − fκΔζ.
  // Within a band every quantity is linear in h, so the work is a quadratic in y = b − h
  // integrated against dF': moments M_m = ∫_{[a,b]} (b − h)^m dF'(h) in closed form.

  struct moments {
    double m0, m1, m2;
  };
  moments spring_moments(double a, double b) const noexcept {
    const double ka = a > 0 ? law_.stiffness(a) : 0.0;  // the atom of dF' at 0 is included
    const double w = b - a;
    if (w > 1e-2 * b) {  // closed form: Taylor remainders of F and ∫F, fine while the piece is thick
      const double m1 = force_difference(law_, b, a) - w * ka;
      const double m2 = 2 * (force_integral(law_, b) - force_integral(law_, a) - w * law_.force(a)) - w * w * ka;
      // The remainders cancel where F'' is small (a flat punch: exactly 0 − 0 at any scale);
      // 0 <= M_m <= w^m M_0 holds for any law (b − h <= w), and M_0 has no cancellation.
      const double m0 = law_.stiffness(b) - ka;
      return {m0, std::clamp(m1, 0.0, w * m0), std::clamp(m2, 0.0, w * w * m0)};
    }
    // Thin piece: the remainders cancel to (w/b)² of their terms; integrate F''(h)(b − h)^m
    // by 3-point Gauss–Legendre instead, F'' the law's closed form where it has one (else a
    // central difference of the stiffness, relative error ~1e-11; law_access.hpp).
    const double half = 0.5 * w, mid = a + half, node = half * std::sqrt(0.6);
    moments m{law_.stiffness(b) - ka, 0, 0};
    for (const auto& [h, weight] : {std::pair{mid - node, 5.0 / 9}, std::pair{mid, 8.0 / 9}, std::pair{mid + node, 5.0 / 9}}) {
      const double k2 = curvature(law_, h);
      const double y = b - h;
      m.m1 += weight * half * k2 * y;
      m.m2 += weight * half * k2 * y * y;
    }
    return m;
  }
  double integrate_quadratic(double a, double b, double q0, double q1, double q2) const noexcept {
    const moments m = spring_moments(a, b);
    return q0 * m.m0 + q1 * m.m1 + q2 * m.m2;
  }

  template <class S>
  double segment_dissipation(const contact_state<S>& st, double lambda1, double dxi) const noexcept {
    if (f_ == 0) return 0;
    const double z0 = st.bands.empty() ? 0.0 : st.lambda;
    const double z1 = std::max(lambda1, 0.0);
    const double dz = z1 - z0;
    const double fk = f_ * kappa_;
    double total = 0;
    if (dz > 0 && std::abs(dxi) > fk * dz)  // springs touching during the step, slipping at once
      total += f_ * (std::abs(dxi) - fk * dz) * std::max(0.0, spring_moments(z0, z1).m2) / (2 * dz);
    double u_upper = 0, upper = z0;
    for (std::size_t j = st.bands.size(); j-- > 0;) {
      const band& b = st.bands[j];
      if (z1 < upper) total += leaving_work(std::max(b.level, z1), upper, u_upper, b.weight, z0, dz, dxi);
      if (b.level < z1) {
        const double top = std::min(upper, z1);
        const double u_top = u_upper + kappa_ * b.weight * (upper - top);
        bool below_hits = false;
        total += staying_work(b.level, top, u_top, b.weight, z0, z1, dz, dxi, below_hits);
        if (!below_hits) break;
      }
      u_upper += kappa_ * b.weight * (upper - b.level);
      upper = b.level;
    }
    return total;
  }

  /// Springs in [a, b] that stay in contact (t_out = 1); u_b = u_old(b). Sets more_below
  /// when the hitting region reaches a (the band below may hit too).
  double staying_work(double a, double b, double u_b, double w, double z0, double z1, double dz, double dxi,
                      bool& more_below) const noexcept {
    more_below = false;
    const double end_free = u_b + dxi;
    const double bound_b = f_ * kappa_ * (z1 - b);
    if (!(std::abs(end_free) > bound_b)) return 0;
    const double s = end_free > 0 ? 1.0 : -1.0;
    const double rho = s * dxi - f_ * kappa_ * dz;
    if (!(rho > 0)) return 0;
    const double gb = bound_b - s * end_free;         // < 0
    const double slope = kappa_ * (f_ - s * w);        // dg/dy
    double ymax = b - a;
    if (slope > 0 && -gb / slope < ymax) ymax = -gb / slope;
    else more_below = true;
    const double thb = (f_ * kappa_ * (z0 - b) - s * u_b) / rho;
    const double a1 = slope / rho;
    const double a0 = 1 - thb;
    const double c0 = z0 + z1 - 2 * b + thb * dz, c1 = 2 + a1 * dz;
    const double q0 = 0.5 * a0 * c0, q1 = 0.5 * (a0 * c1 - a1 * c0), q2 = -0.5 * a1 * c1;
    return std::max(0.0, f_ * rho * integrate_quadratic(b - ymax, b, q0, q1, q2));  // >= 0 but for rounding
  }

  /// Springs in [a, b] that leave contact during the step (λ falls below them).
  double leaving_work(double a, double b, double u_b, double w, double z0, double dz, double dxi) const noexcept {
    const double fall = -dz;  // > 0
    // free motion at the moment of leaving: V(y) = V_b + y·(κw + Δξ/|Δζ|), y = b − h
    const double v_b = u_b + (z0 - b) * dxi / fall;
    const double v_slope = kappa_ * w + dxi / fall;
    const double v_a = v_b + v_slope * (b - a);
    if ((v_b > 0 && v_a < 0) || (v_b < 0 && v_a > 0)) {
      const double y_root = -v_b / v_slope;
      const double h_root = b - y_root;
      return leaving_piece(h_root, b, u_b, w, z0, fall, dxi, v_b) +
             leaving_piece(a, h_root, u_b + kappa_ * w * y_root, w, z0, fall, dxi, v_a);
    }
    return leaving_piece(a, b, u_b, w, z0, fall, dxi, v_b != 0 ? v_b : v_a);
  }
  double leaving_piece(double a, double b, double u_b, double w, double z0, double fall, double dxi,
                       double v_sign) const noexcept {
    if (!(b > a) || v_sign == 0) return 0;
    const double s = v_sign > 0 ? 1.0 : -1.0;
    const double rho = s * dxi + f_ * kappa_ * fall;
    if (!(rho > 0)) return 0;
    const double thb = (f_ * kappa_ * (z0 - b) - s * u_b) / rho;
    const double e0 = (z0 - b) / fall - thb;
    const double e1 = 1 / fall - kappa_ * (f_ - s * w) / rho;
    const double q0 = 0.5 * fall * e0 * e0, q1 = fall * e0 * e1, q2 = 0.5 * fall * e1 * e1;
    return std::max(0.0, f_ * rho * integrate_quadratic(a, b, q0, q1, q2));  // >= 0 but for rounding
  }

  template <class S>
  void check_invariants([[maybe_unused]] const contact_state<S>& st) const noexcept {
#if defined(ELFRIC_CHECKED)
    const auto& bands = st.bands;
    const auto fail = [&](const char* what, std::size_t j) {
      std::fprintf(stderr, "elfric: engine invariant violated: %s (band %zu)\n", what, j);
      std::fprintf(stderr, "  lambda = %.17g, top_width = %.17g, top_span = %.17g (law: %.17g), F = %.17g\n", st.lambda,
                   st.top_width, st.top_span, force_drop(law_, st.lambda, st.top_width), law_.force(st.lambda));
      for (std::size_t i = 0; i < bands.size(); ++i)  // the whole state, to reproduce the step
        std::fprintf(stderr, "  band %zu: level = %.17g, weight = %.17g, force_span = %.17g\n", i, bands[i].level,
                     bands[i].weight, bands[i].force_span);
      std::abort();
    };
    if (bands.empty() || bands[0].level != 0) fail("the bottom band starts at 0", 0);
    for (std::size_t j = 0; j < bands.size(); ++j) {
      if (!(std::abs(bands[j].weight) <= f_ * (1 + 1e-15))) fail("|w| <= f", j);
      // the top band's width is kept exactly (top_width > 0, below): its level may round to λ
      if (j + 2 < bands.size() && !(bands[j].level < bands[j + 1].level)) fail("band levels increase strictly", j);
      if (j + 1 < bands.size() && !(bands[j].level <= bands[j + 1].level)) fail("band levels increase", j);
      if (!(bands[j].level <= st.lambda)) fail("band levels lie below lambda", j);
    }
    const double drift = std::abs(bands.back().level + st.top_width - st.lambda);
    if (!(st.top_width > 0) || drift > 1e-12 * st.lambda) fail("the top band's width matches its level", bands.size() - 1);
    const double span_drift = std::abs(st.top_span - force_drop(law_, st.lambda, st.top_width));
    if (span_drift > 1e-12 * law_.force(st.lambda)) fail("the top band's cached force span", bands.size() - 1);
#endif
  }

  Law law_;
  double f_, kappa_, delta_;
  bool track_;
  bool force_relative_;
};

}  // namespace elfric
