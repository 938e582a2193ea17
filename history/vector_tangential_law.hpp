// SPDX-License-Identifier: MIT
// The two-component history engine: a stack of vector bands, the scalar engine's step generalised to rotating slip (docs/vector.md, "The fast engine").
//
// Sources: Jäger 2003 IJSS 40 (the reduced model: F = Σ w_j [F_z(λ_{j+1}) − F_z(λ_j)]);
// Mindlin & Deresiewicz 1953 J. Appl. Mech. 20 (load histories, slip from the edge inwards);
// Walton 1993 Mech. Mater. 16 (no slip while |dξ| <= fκ dζ: F = ∫ k_t dξ, exact here).
//
// A step is a straight segment in (ζ, ξ), ξ ∈ R². Material touching during the step gets
// w = Δξ/(κΔλ) when |·| <= f (no slip: exact), else w = f Δξ/|Δξ| and the rest of Δξ goes to
// the top; when λ falls the bands above are cut and what they carried joins Δξ; the rest
// R of Δξ is taken up at the top: the springs above a level λ* are set on the Coulomb cone
// in one direction ê (weight f ê), with λ*, ê the first solution below λ of
//     R/κ + ∫_{λ*}^{λ} w_old = f (λ − λ*) ê,
// i.e. the spring at λ* moves rigidly with Δξ and just reaches the cone. Within a band the
// left side is linear in λ*, so λ* is a root of a quadratic; with every vector collinear
// the quadratic factorises and the walk is the scalar engine's overwrite, operation for
// operation, so that on paths along x or y the state, F and the dissipation are the scalar
// engine's to the last bit. Dissipation: the scalar engine's exact work of the segment for
// the memory and Δξ projected on the slip direction ê (>= 0 spring by spring; 0 when
// nothing slips; the work of the springs' slip along ê at their end force).
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/history/vec2.hpp>
#include <elfric/history/vector_bands.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// The laws a host drives with two tangential components: axisymmetric (3D) with a finite
/// approach, where ξ ∈ R² is a rigid shift in the contact plane (docs/vector.md). The engine
/// itself computes with any law that has a finite approach (its collinear tests use them all).
template <class Law>
inline constexpr bool two_component_law = Law::has_finite_approach && Law::dimension == law_dimension::three_d;

/// What a two-component step did.
struct vector_step_result {
  step_regime regime;
  vec2 sliding;  ///< rigid sliding of the whole contact in this step (ξ units), gross slip only
};

template <NormalLaw Law>
class vector_tangential_law {
 public:
  /// Same parameters and checks as tangential_law (no merge tolerance: a fixed stack merges
  /// its cheapest pair only when full, as the scalar engine does with δ = 0).
  vector_tangential_law(Law law, double friction_coefficient, double compliance_ratio, bool track_dissipation = true)
      : scalar_(std::move(law), friction_coefficient, compliance_ratio, history_options{0, track_dissipation}) {}

  [[nodiscard]] const Law& law() const noexcept { return scalar_.law(); }
  [[nodiscard]] double friction_coefficient() const noexcept { return scalar_.friction_coefficient(); }
  [[nodiscard]] double compliance_ratio() const noexcept { return scalar_.compliance_ratio(); }
  /// The scalar engine with the same law and coefficients (the collinear reference).
  [[nodiscard]] const tangential_law<Law>& scalar() const noexcept { return scalar_; }

  /// Displacement control: the straight segment from the current (ζ, ξ) to (ζ1, ξ1).
  /// Throws invalid_parameter for a non-finite ζ1 or ξ1 (or one whose F_z or Δξ overflows);
  /// a refused step leaves the state alone.
  template <class S>
  vector_step_result step(vector_contact_state<S>& st, double zeta1, vec2 xi1) const
    requires(Law::has_finite_approach)
  {
    const vec2 dxi = xi1 - st.xi;
    if (!detail::all_finite(zeta1, dxi.x, dxi.y)) refuse_displacement(zeta1, xi1, dxi);
    return advance(st, zeta1, xi1, in_contact_part(st, zeta1, dxi));
  }
  /// Force control to (F_z1, F1): ζ1 = approach(F_z1), then the ξ1 at which the straight
  /// segment ends with tangential force F1, in closed form (docs/vector.md, "Force control";
  /// vector_force_control.hpp). Refused as tangential_law::step_force refuses, state unchanged:
  /// invalid_parameter for a non-finite or negative F_z or a non-finite F, model_error for
  /// |F1| >= f F_z1, F1 != 0 at F_z1 = 0 (apart), or a ξ1 beyond the range of double. Along x
  /// or y (state and target collinear) it is the scalar step_force to the last bit.
  template <class S>
  vector_step_result step_force(vector_contact_state<S>& st, double normal_force, vec2 tangential_force) const
    requires(Law::has_finite_approach);
  /// Proportional loading dF = tanβ dF_z (tanβ ∈ R²) from the current state to F_z1.
  template <class S>
  vector_step_result step_proportional(vector_contact_state<S>& st, double normal_force, vec2 tan_beta) const
    requires(Law::has_finite_approach);

  template <class S>
  [[nodiscard]] double normal_force(const vector_contact_state<S>& st) const noexcept {
    return scalar_.parameters().law.force(st.lambda);
  }

 private:
  // ---- the walk down the stack -------------------------------------------------------------

  /// Where the rest of a step is taken up: the top `above` of the memory and band `index`
  /// down to `depth` below `upper` are rewritten with weight f·direction.
  struct front {
    enum kind_t { inside, whole, nothing } kind;
    std::size_t index;  ///< the band the front lies in (kind == inside)
    double upper;       ///< the top of that band
    double depth;       ///< the front's depth below `upper`
    double span;        ///< that band's force span before the rewrite
    double above, above_span;  ///< width and force span of the bands above `upper`
    vec2 direction;     ///< ê, |ê| = 1
    double sliding;     ///< gross slip (kind == whole)
  };

  /// Walks bands [0, count) from `upper` down; the first has the given extent and span, and
  /// a width `above` of force span `above_span` over it already slides with weight
  /// f·rest/|rest| (new material). Reads the state only.
  template <class S>
  front locate(const S& bands, std::size_t count, double upper, double first_extent, double first_span, double above,
               double above_span, vec2 rest) const noexcept {
    const double f = scalar_.parameters().f, kappa = scalar_.parameters().kappa;
    // P = R + κ ∫_{upper}^{λ} w_old = e (fκ·above + remaining) + e⊥ perp, e = R/|R|: in the
    // collinear case perp stays 0 and `remaining` is the scalar engine's.
    const double n = fast_norm(rest);
    const vec2 e{rest.x / n, rest.y / n}, e_perp{-e.y, e.x};
    double remaining = n, perp = 0;
    const double tol = detail::walk_rounding * n;
    for (std::size_t j = count; j-- > 0;) {
      const vector_band& t = bands[j];
      const bool first = j + 1 == count;
      const double extent = first ? first_extent : upper - t.level;
      const double span = first ? first_span : t.force_span;
      const double along = dot(e, t.weight), across = dot(e_perp, t.weight);
      const double room = kappa * (f - along);
      if (perp == 0 && across == 0) {  // collinear: the quadratic factorises; the scalar walk
        if (room * extent > remaining + tol) {
          const double depth = remaining / room;
          if (!(depth > 0) && above == 0) return {front::nothing, 0, 0, 0, 0, 0, 0, e, 0};
          if (depth < extent) return {front::inside, j, upper, depth, span, above, above_span, e, 0};
        }
        remaining = std::max(0.0, remaining - room * extent);
        if (remaining <= tol) remaining = 0;  // the slip ends at this band's bottom (a turning point)
      } else {
        const vec2 p = (f * kappa * above + remaining) * e + perp * e_perp;
        const vec2 slope = kappa * t.weight;
        const double r0 = f * kappa * above, rate = f * kappa;
        // g(x) = fκ(above + x) − |P + κw x| does not decrease with depth x (|w| <= f): the
        // front is the first x with g = 0, inside this band when g(extent) > 0
        if (r0 + rate * extent - fast_norm(p + extent * slope) > tol) {
          const double depth = std::min(root(p, slope, r0, rate, extent), extent);
          if (!(depth > 0) && above == 0) return {front::nothing, 0, 0, 0, 0, 0, 0, e, 0};
          if (depth < extent) {
            const vec2 l = p + depth * slope;
            const double ln = fast_norm(l);
            return {front::inside, j, upper, depth, span, above, above_span, ln > 0 ? vec2{l.x / ln, l.y / ln} : e, 0};
          }
        }
        remaining -= room * extent;
        perp += kappa * dot(e_perp, t.weight) * extent;
      }
      above += extent;
      above_span += span;
      upper = t.level;
    }
    if (perp == 0) return {front::whole, 0, 0, 0, 0, above, above_span, e, remaining};
    const vec2 p = (f * kappa * above + remaining) * e + perp * e_perp;
    const double pn = fast_norm(p);
    return {front::whole, 0, 0, 0, 0, above, above_span, vec2{p.x / pn, p.y / pn}, std::max(0.0, pn - f * kappa * above)};
  }

  /// The smallest x in [0, extent] with |p + slope·x| = r0 + rate·x, |slope| <= rate, |p| >= r0
  /// (but for rounding): the root of a quadratic, scaled to O(1) and in the stable form. The
  /// scalings divide by unit: a reciprocal 1/unit overflows below the normal range (NaN weights
  /// at subnormal scales off the axes), and one reciprocal for the six gained no measurable time
  /// (docs/vector.md, "Second pass").
  static double root(vec2 p, vec2 slope, double r0, double rate, double extent) noexcept {
    const double pn = fast_norm(p), sn = fast_norm(slope) * extent, rt = rate * extent;
    const double unit = std::max(pn, r0 + rt);
    const vec2 ps{p.x / unit, p.y / unit}, ss = (extent / unit) * slope;
    const double a = r0 / unit, b = rt / unit, psn = pn / unit, ssn = sn / unit;
    // h(t) = (a + bt)² − |ps + ss t|² = c2 t² + c1 t + c0, x = t·extent
    const double c2 = (b - ssn) * (b + ssn), c1 = 2 * (a * b - dot(ps, ss)), c0 = std::min(0.0, (a - psn) * (a + psn));
    const double disc = std::sqrt(std::max(0.0, c1 * c1 - 4 * c2 * c0));
    double t;
    if (c1 >= 0) t = c1 + disc > 0 ? -2 * c0 / (c1 + disc) : 0.0;
    else t = c2 > 0 ? (disc - c1) / (2 * c2) : 1.0;
    return std::clamp(t, 0.0, 1.0) * extent;
  }

  /// What cutting the memory at λ1 <= λ keeps: bands [0, count), the top one of the given
  /// extent and force span, and what the cut part carried, κ ∫_{λ1}^{λ} w. The scalar cut().
  struct cut_plan {
    std::size_t count;
    double extent, span;
    vec2 carried;
  };
  template <class S>
  cut_plan plan_cut(const vector_contact_state<S>& st, double lambda1) const noexcept {
    const Law& law = scalar_.parameters().law;
    const double kappa = scalar_.parameters().kappa;
    const auto& bands = st.bands;
    std::size_t j = bands.size();
    if (bands[j - 1].level < lambda1) {  // within the top band: its width shrinks by the fall
      const double fall = st.lambda - lambda1;
      if (fall == 0) return {j, st.top_width, st.top_span, {}};
      // the scalar cut's rule: a fall of more than half of λ carries ulp(λ); measure from the level
      const double extent = lambda1 >= 0.5 * st.lambda ? st.top_width - fall : lambda1 - bands[j - 1].level;
      return {j, extent, force_drop(law, lambda1, extent), kappa * bands[j - 1].weight * fall};
    }
    vec2 carried = kappa * bands[j - 1].weight * st.top_width;
    double upper = bands[j - 1].level;
    --j;
    while (bands[j - 1].level >= lambda1) {
      carried += kappa * bands[j - 1].weight * (upper - bands[j - 1].level);
      upper = bands[j - 1].level;
      --j;
    }
    const double extent = lambda1 - bands[j - 1].level;
    return {j, extent, force_drop(law, lambda1, extent), carried + kappa * bands[j - 1].weight * (upper - lambda1)};
  }
  template <class S>
  vec2 cut(vector_contact_state<S>& st, double lambda1) const noexcept {
    // a pure tangential step cuts nothing (plan_cut's first case, without its call: most steps of a host)
    if (lambda1 == st.lambda && st.bands.back().level < lambda1) return {};
    const cut_plan c = plan_cut(st, lambda1);
    while (st.bands.size() > c.count) st.bands.pop_back();
    st.top_width = c.extent;
    st.top_span = c.span;
    return c.carried;
  }

  /// The slip direction ê of the step to (λ1, Δξ) before it is taken (for the dissipation),
  /// turned into the half plane x > 0 (or y > 0 on the y axis): (1, 0) on paths along ±x.
  template <class S>
  vec2 slip_direction(const vector_contact_state<S>& st, double lambda1, vec2 dxi) const noexcept {
    const double f = scalar_.parameters().f, kappa = scalar_.parameters().kappa;
    vec2 d{1, 0};
    if (!st.bands.empty() && lambda1 > 0) {
      const double lambda0 = st.lambda;
      if (lambda1 > lambda0) {
        const double width = lambda1 - lambda0, n = fast_norm(dxi), limit = f * kappa * width;
        if (n > limit) {
          const vec2 e{dxi.x / n, dxi.y / n};
          d = locate(st.bands, st.bands.size(), lambda0, st.top_width, st.top_span, width, 0.0, (n - limit) * e).direction;
        }
      } else {
        const cut_plan c = plan_cut(st, lambda1);
        const vec2 rest = dxi + c.carried;
        if (rest.x != 0 || rest.y != 0) d = locate(st.bands, c.count, lambda1, c.extent, c.span, 0.0, 0.0, rest).direction;
      }
    } else if (dxi.x != 0 || dxi.y != 0) {
      const double n = fast_norm(dxi);
      d = {dxi.x / n, dxi.y / n};
    } else if (!st.bands.empty()) {  // apart at fixed ξ: the springs leave sliding back along what they carry
      d = separation_direction(st);
    }
    return d.x < 0 || (d.x == 0 && d.y < 0) ? -d : d;
  }

  /// The direction of the slip κ∫_0^λ w the memory carries (else of its top nonzero weight;
  /// (1, 0) if none): exactly ±x or ±y when every weight is on that axis.
  template <class S>
  static vec2 separation_direction(const vector_contact_state<S>& st) noexcept {
    vec2 carried = st.top_width * st.bands.back().weight, top{};
    double upper = st.bands.back().level;
    for (std::size_t j = st.bands.size(); j-- > 0;) {
      const vec2 w = st.bands[j].weight;
      if (j + 1 < st.bands.size()) carried += (upper - st.bands[j].level) * w, upper = st.bands[j].level;
      if ((top.x == 0 && top.y == 0) && (w.x != 0 || w.y != 0)) top = w;
    }
    const vec2 v = carried.x != 0 || carried.y != 0 ? carried : top;
    if (v.x == 0 && v.y == 0) return {1, 0};
    const double n = fast_norm(v);
    return {v.x / n, v.y / n};
  }

  /// The memory seen along a unit direction d: scalar bands of weight w·d, read in place.
  template <class S>
  struct projected_bands {
    const S* bands = nullptr;
    vec2 d{};
    [[nodiscard]] bool empty() const noexcept { return bands->empty(); }
    [[nodiscard]] std::size_t size() const noexcept { return bands->size(); }
    band operator[](std::size_t i) const noexcept {
      const vector_band& b = (*bands)[i];
      return {b.level, dot(b.weight, d), b.force_span, dot(b.force_below, d), 0};
    }
  };
  template <class S>
  double dissipation(const vector_contact_state<S>& st, double lambda1, vec2 dxi) const noexcept {
    const vec2 d = slip_direction(st, lambda1, dxi);
    contact_state<projected_bands<S>> view{};
    view.lambda = st.lambda;
    view.bands = {&st.bands, d};
    return detail::segment_dissipation(scalar_.parameters(), view, lambda1, dot(dxi, d));
  }

  // ---- force control (defined in vector_force_control.hpp) --------------------------------

  /// The solve and the segment to (λ1, F1) from st as it is (its stack has room, or it is collinear).
  template <class S>
  vector_step_result step_force_to(vector_contact_state<S>& st, double lambda1, vec2 target, double normal_force,
                                   vec2 axis) const;
  /// A full fixed stack off the axes: merge below the top band, then step_force_to, on a copy.
  template <class S>
  [[gnu::noinline]] vector_step_result step_force_merged(vector_contact_state<S>& st, double lambda1, vec2 target,
                                                         double normal_force) const;
  /// (1, 0) or (0, 1) when the memory, F and the target all lie on that axis, else 0.
  template <class S>
  static vec2 collinear_axis(const vector_contact_state<S>& st, vec2 target) noexcept;
  /// The Δξ of the segment to λ1 that ends with F = target (the scalar solve along a collinear
  /// axis); reads the state only.
  template <class S>
  vec2 displacement_for_force(const vector_contact_state<S>& st, double lambda1, vec2 target, double normal_force,
                              vec2 axis) const;
  /// Walks bands [0, count) from `upper` (the first of the given extent and span), a width
  /// `above` of force span `above_span` over it already on the cone, to the front at which
  /// the memory ends with F = target; returns the slip R + κ∫w_old that puts it there.
  template <class S>
  vec2 slip_for_force(const S& bands, std::size_t count, double upper, double extent, double span, double above,
                      double above_span, vec2 target, double normal_force) const;

  // ---- the segment ------------------------------------------------------------------------

  template <class S>
  static vec2 in_contact_part(const vector_contact_state<S>& st, double zeta1, vec2 dxi) noexcept {
    return detail::in_contact_share(!st.bands.empty(), st.lambda, zeta1) * dxi;  // exactly dxi when the share is 1
  }

  // The rare outcomes of a step, out of line (as the scalar engine's): the common step's code
  // stays compact, with fewer registers spilled around the walk.

  [[noreturn, gnu::noinline, gnu::cold]] static void refuse(std::string_view owner, std::string_view parameter,
                                                             double value, std::string_view requirement) {
    throw invalid_parameter(owner, parameter, value, requirement);
  }
  /// A displacement-control target with a non-finite ζ1, ξ1 or Δξ = ξ1 − ξ0 (ξ0 is finite), named.
  [[noreturn, gnu::noinline, gnu::cold]] static void refuse_displacement(double zeta1, vec2 xi1, vec2 dxi) {
    if (!std::isfinite(zeta1)) refuse("displacement control", "zeta", zeta1, "finite");
    if (!std::isfinite(dxi.x))
      refuse("displacement control", "xi_x", xi1.x, "finite, and finitely far from the current xi");
    refuse("displacement control", "xi_y", xi1.y, "finite, and finitely far from the current xi");
  }
  /// λ1 <= 0: every spring leaves, the memory is gone.
  template <class S>
  [[gnu::noinline]] static vector_step_result separate(vector_contact_state<S>& st, double lambda1, vec2 xi1) noexcept {
    st.bands.clear();
    st.top_width = st.top_span = 0;
    st.lambda = lambda1;
    st.xi = xi1;
    st.tangential_force = {};
    return {step_regime::separated, {}};
  }
  /// f = 0 and a slip: nothing sticks; the memory is a zero band.
  template <class S>
  [[gnu::noinline]] vector_step_result slide_frictionless(vector_contact_state<S>& st, vec2 rest) const {
    st.bands.clear();
    st.bands.push_back({0, {}, 0, {}});
    st.top_width = st.lambda;
    st.top_span = scalar_.parameters().law.force(st.lambda);
    return {step_regime::gross_slip, rest};
  }
  /// Only with dissipation tracked (off in the DEM configuration): its own walk, out of line.
  template <class S>
  [[gnu::noinline]] void book_dissipation(vector_contact_state<S>& st, double lambda1, vec2 dxi) const {
    detail::add_dissipation(st, dissipation(st, lambda1, dxi), scalar_.parameters().law.name(), lambda1);
  }

  template <class S>
  vector_step_result advance(vector_contact_state<S>& st, double lambda1, vec2 xi1, vec2 dxi) const {
    const Law& law = scalar_.parameters().law;
    const double f = scalar_.parameters().f, kappa = scalar_.parameters().kappa;
    const double lambda0 = st.bands.empty() ? 0.0 : st.lambda;
    const double span_new = lambda1 > lambda0 ? force_drop(law, lambda1, lambda1 - lambda0) : 0.0;
    if (!detail::all_finite(span_new, dxi.x, dxi.y))
      refuse(law.name(), "lambda", lambda1, "a load parameter with a finite force and slip");
    if (scalar_.parameters().track) book_dissipation(st, lambda1, dxi);
    if (!(lambda1 > 0)) return separate(st, lambda1, xi1);
    vec2 rest;  // the part of Δξ the memory must take up by slip
    walk_start over_new{};  // new material that slides: the walk starts below it (slides_over_top)
    if (lambda1 > lambda0) {
      const double width = lambda1 - lambda0;
      const double limit = f * kappa * width;
      const double n = fast_norm(dxi);
      vec2 w;
      if (n <= limit) {
        const double k = kappa * width;
        w = {dxi.x / k, dxi.y / k};
        // the scalar clamp: κ·width rounds where it is subnormal; w/|w| is exactly ±1 on an axis
        if (const double wn = fast_norm(w); wn > f) w = f * vec2{w.x / wn, w.y / wn};
      } else {
        const vec2 e{dxi.x / n, dxi.y / n};
        w = f * e;
        rest = (n - limit) * e;  // along e to the last bit: dxi − limit·e cancels where n ≈ limit
      }
      st.lambda = lambda0;  // after a separation λ may be stored negative; contact restarts at 0
      if (n > limit && slides_over_top(st, w)) {
        const vector_band& top = st.bands.back();
        over_new = {lambda0, top.weight == w ? st.top_width : lambda0 - top.level, width, span_new};
      } else {
        add_band(st, w, width, span_new);
      }
    } else {
      rest = dxi + cut(st, lambda1);
    }
    st.lambda = lambda1;
    st.xi = xi1;
    vector_step_result result{step_regime::stuck, {}};
    const bool slips = rest.x != 0 || rest.y != 0;
    if (slips && f > 0) {
      const vec2 sliding = overwrite(st, rest, over_new.above > 0 ? over_new : walk_start{lambda1, st.top_width, 0, 0});
      result = {sliding.x != 0 || sliding.y != 0 ? step_regime::gross_slip : step_regime::partial_slip, sliding};
    } else if (slips) {
      result = slide_frictionless(st, rest);
    }
    const vector_band& top = st.bands.back();
    st.tangential_force = top.force_below + top.weight * st.top_span;
    return result;
  }

  template <class S>
  void add_band(vector_contact_state<S>& st, vec2 weight, double width, double span_new) const noexcept {
    auto& bands = st.bands;
    if (bands.empty()) {
      bands.push_back({0, weight, 0, {}});
      st.top_width = width;
      st.top_span = span_new;
      return;
    }
    vector_band& top = bands.back();
    if (top.weight == weight) {  // the top band simply extends
      st.top_width += width;
      st.top_span += span_new;
      return;
    }
    top.force_span = st.top_span;
    push_top(st, st.lambda, weight, width, span_new);
  }

  /// Inlined into its two callers on the hot path (new material, a slip), as the scalar
  /// push_top: out of line, its call and spills cost as much as its common case.
  template <class S>
  [[gnu::always_inline]] void push_top(vector_contact_state<S>& st, double level, vec2 weight, double width,
                                       double span) const noexcept {
    auto& bands = st.bands;
    if (level <= bands.back().level) {  // the scalar push_top's rule for a top band below its level's ulp
      if (bands.size() == 1) {
        bands.back().weight = weight;
        st.top_width = width;
        st.top_span = span;
        return;
      }
      absorb_unresolved_top(st);
    }
    if (bands.full()) merge_cheapest(st);
    const vector_band& below = bands.back();
    bands.push_back({level, weight, 0, below.force_below + below.weight * below.force_span});
    st.top_width = width;
    st.top_span = span;
  }

  /// The top band joins the one below with the span-weighted weight (tangential_law::absorb_unresolved_top).
  template <class S>
  [[gnu::noinline, gnu::cold]] void absorb_unresolved_top(vector_contact_state<S>& st) const noexcept {
    auto& bands = st.bands;
    const vector_band top = bands.back();
    bands.pop_back();
    vector_band& below = bands.back();
    below.weight = merged(below.weight, below.force_span, top.weight, top.force_span);
    below.force_span += top.force_span;
  }
  /// The scalar engine's span-weighted mean per component, kept in the disc |w| <= f.
  vec2 merged(vec2 w1, double s1, vec2 w2, double s2) const noexcept {
    const double f = scalar_.parameters().f;
    vec2 w{detail::merged_weight(f, w1.x, s1, w2.x, s2), detail::merged_weight(f, w1.y, s1, w2.y, s2)};
    const double wn = fast_norm(w);
    if (wn > f) w *= f / wn;  // the mean of two weights in the disc is in it but for rounding
    return w;
  }

  /// A full fixed stack merges the adjacent pair whose bound |Δw|·(harmonic span) is least,
  /// with the span-weighted weight (F unchanged now): the scalar engine's choice and mean.
  template <class S>
  [[gnu::noinline]] void merge_cheapest(vector_contact_state<S>& st) const noexcept {  // O(N): the call is cheap beside it
    auto& bands = st.bands;
    const std::size_t best =
        detail::cheapest_pair(bands, [&](std::size_t i) { return fast_norm(bands[i].weight - bands[i + 1].weight); });
    vector_band& lo = bands[best];
    const vector_band& hi = bands[best + 1];
    lo.weight = merged(lo.weight, lo.force_span, hi.weight, hi.force_span);
    lo.force_span += hi.force_span;
    bands.erase_above(best);
  }

  /// Where the walk of a slip starts: at `upper`, the top of the stored memory, whose top band
  /// spans `extent` below it, with a width `above` of force span `above_span` over it already
  /// sliding (new material not pushed, slides_over_top), or none.
  struct walk_start {
    double upper, extent, above, above_span;
  };

  /// New material that slides is rewritten by the slip that follows it (weight f·ê over the
  /// front): it is walked over, not pushed (pushing, walking and popping it cost 7 % of an
  /// orbit step's instructions). The scalar engine pushes it; the walk below it is the scalar
  /// walk (the same top band extent, the same sums in the same order) unless pushing it would
  /// have changed the stack: by merging a full stack's cheapest pair, or by absorbing a top
  /// band narrower than its level's ulp. Those steps (and a first contact) push it, as before.
  template <class S>
  static bool slides_over_top(const vector_contact_state<S>& st, vec2 weight) noexcept {
    if (st.bands.empty()) return false;
    const vector_band& top = st.bands.back();
    return top.weight == weight || (st.lambda > top.level && !st.bands.full());  // extended, or pushed plainly
  }

  /// Takes up the rest R of a step at the top of the memory (see the file comment); returns
  /// the rigid sliding when the whole contact slides, else 0.
  template <class S>
  vec2 overwrite(vector_contact_state<S>& st, vec2 rest, walk_start from) const noexcept {
    const Law& law = scalar_.parameters().law;
    const double f = scalar_.parameters().f;
    auto& bands = st.bands;
    const front fr = locate(bands, bands.size(), from.upper, from.extent, st.top_span, from.above, from.above_span, rest);
    if (fr.kind == front::nothing) return {};  // a slip below the smallest double: nothing moves
    const vec2 weight = f * fr.direction;
    if (fr.kind == front::inside) {
      while (bands.size() > fr.index + 1) bands.pop_back();
      const double rewritten = force_drop(law, fr.upper, fr.depth);
      bands.back().force_span = std::max(0.0, fr.span - rewritten);  // a span is >= 0 but for rounding
      push_top(st, fr.upper - fr.depth, weight, fr.above + fr.depth, fr.above_span + rewritten);
      return {};
    }
    bands.clear();
    bands.push_back({0, weight, 0, {}});
    st.top_width = st.lambda;
    st.top_span = law.force(st.lambda);
    return fr.sliding * fr.direction;
  }

  tangential_law<Law> scalar_;
};

/// One contact and its engine together, for tools that drive a single contact (the CLI, the
/// table of docs/vector.md); hosts keep states in their own arrays and share one engine.
template <NormalLaw Law, class Storage = dynamic_vector_bands>
class vector_contact {
 public:
  vector_contact(Law law, double friction_coefficient, double compliance_ratio)
      : engine_(std::move(law), friction_coefficient, compliance_ratio) {}
  vector_step_result step(double zeta1, vec2 xi1) { return engine_.step(state_, zeta1, xi1); }
  vector_step_result step_force(double normal_force, vec2 tangential_force) {
    return engine_.step_force(state_, normal_force, tangential_force);
  }
  [[nodiscard]] const vector_contact_state<Storage>& state() const noexcept { return state_; }
  [[nodiscard]] vec2 tangential_force() const noexcept { return state_.tangential_force; }
  [[nodiscard]] double dissipation() const noexcept { return state_.dissipation; }

 private:
  vector_tangential_law<Law> engine_;
  vector_contact_state<Storage> state_;
};

}  // namespace elfric

// step_force and its solve, in their own header (which includes this one).
#include <elfric/history/vector_force_control.hpp>
