// SPDX-License-Identifier: MIT
// One spring of the vector spring bed along a straight segment, exactly: stick, then slide on a tractrix.
//
// The spring of level h has elongation u ∈ R², |u| <= r = fκ(ζ − h) (the Coulomb disc), its
// anchor moves with ξ, and it slides parallel to its own force (Popov & Heß 2015, method of
// dimensionality reduction, with vector springs). On a segment s ∈ [0, 1] with ζ, ξ linear:
// - stick while r(s) − |u0 + sΔξ| >= 0: concave in s, so the stick set is an interval;
// - slide on the boundary u = r(cos α ê + sin α ê⊥), ê = Δξ/|Δξ|, with dα/ds = −D sin α/r:
//   y = atanh(cos α) grows as dy/ds = D/r, so y = y* + (D/r') ln(r/r*) (r' = fκΔζ) and
//   y = y* + DΔs/r* at constant r (the tractrix). |α| only decreases, the slip rate
//   D cos α − r' only grows: a sliding spring slides to the segment's end.
// Friction work (per unit tangential stiffness) of the slide: ∫ r (D cos α − r') ds, with
// D ∫ r cos α ds = ∫ r² tanh y dy, integrated as its sign part in closed form plus the
// fast-decaying rest r²(sgn y − tanh y) by Gauss–Legendre panels.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include <elfric/history/vec2.hpp>

namespace elfric {

/// The end elongation and the friction work (per unit tangential stiffness) of one segment.
struct spring_segment {
  vec2 elongation;
  double work;
};

namespace detail {

/// ∫ r² (sgn y − tanh y) dy over [lo, hi] (lo < hi, one sign of y) with r² = r0² e^{β(y − y0)},
/// by 5-point Gauss–Legendre panels of 0.5 in y (the poles of tanh are π/2 off the axis).
inline double tanh_remainder_piece(double lo, double hi, double y0, double r0, double beta) noexcept {
  if (!(hi > lo)) return 0;
  static constexpr std::array<std::pair<double, double>, 5> gauss{{{0.0, 0.5688888888888889},
                                                                   {0.5384693101056831, 0.4786286704993665},
                                                                   {-0.5384693101056831, 0.4786286704993665},
                                                                   {0.9061798459386640, 0.2369268850561891},
                                                                   {-0.9061798459386640, 0.2369268850561891}}};
  const int panels = std::max(1, static_cast<int>(std::ceil((hi - lo) / 0.5)));
  const double width = (hi - lo) / panels, sign = lo + hi > 0 ? 1.0 : -1.0;
  double sum = 0;
  for (int p = 0; p < panels; ++p) {
    const double mid = lo + (p + 0.5) * width;
    for (const auto& [node, weight] : gauss) {
      const double y = mid + 0.5 * width * node;
      sum += weight * std::exp(beta * (y - y0)) * sign * 2 / (std::exp(2 * std::abs(y)) + 1);  // sgn y − tanh y
    }
  }
  return r0 * r0 * 0.5 * width * sum;
}

/// The same over [y0, y1] (either order): split at y = 0, where sgn y jumps, and cut to
/// |y| < 20, outside which the integrand is below r² e^{−40}.
inline double tanh_remainder(double y0, double y1, double r0, double beta) noexcept {
  const double lo = std::max(std::min(y0, y1), -20.0), hi = std::min(std::max(y0, y1), 20.0);
  const double total = tanh_remainder_piece(lo, std::min(hi, 0.0), y0, r0, beta) +
                       tanh_remainder_piece(std::max(lo, 0.0), hi, y0, r0, beta);
  return y1 > y0 ? total : -total;
}

/// y = atanh(cos α) from cos α and sin α, without cancellation near α = 0 or π.
inline double tractrix_coordinate(double c, double s) noexcept {
  const double sa = std::abs(s);
  return c >= 0 ? std::log((1 + c) / sa) : std::log(sa / (1 - c));
}

/// The slide on the boundary for Δs of the segment from radius r0 (> 0) at angle (c, s)
/// from ê, the radius growing at r' per unit s; D = |Δξ| > 0.
inline spring_segment slide(vec2 e, double r0, double c, double s, double rate_r, double d, double ds) noexcept {
  const vec2 e_perp{-e.y, e.x};
  const double r1 = std::max(0.0, r0 + rate_r * ds);
  const double mean_r_ds = 0.5 * (r0 + r1) * ds;  // ∫ r ds
  if (s == 0) {  // on the axis of the motion, it stays there: α = 0, or α = π pulled in by a shrinking disc
    const double axis = c > 0 ? 1.0 : -1.0;
    return {(axis * r1) * e, (axis * d - rate_r) * mean_r_ds};
  }
  const double x = rate_r * ds / r0;
  const double growth = x == 0 ? 1.0 : std::log1p(x) / x;  // ln(r1/r0)/(r'Δs/r0)
  const double y0 = tractrix_coordinate(c, s);
  const double y1 = r1 > 0 ? y0 + d * ds / r0 * growth : std::copysign(INFINITY, -rate_r);
  const double sgn_part = [&] {
    // ∫ r² sgn(y) dy = D ∫ r sgn(y) ds: split where y = 0, at r = r0·exp(−y0 r'/D).
    if ((y0 >= 0) == (y1 >= 0)) return (y0 >= 0 ? 1.0 : -1.0) * d * mean_r_ds;
    const double ds_zero = rate_r == 0 ? -y0 * r0 / d : r0 * std::expm1(-y0 * rate_r / d) / rate_r;
    const double r_zero = r0 + rate_r * ds_zero;
    const double before = 0.5 * (r0 + r_zero) * ds_zero, after = mean_r_ds - before;
    return (y0 >= 0 ? 1.0 : -1.0) * d * (before - after);
  }();
  const double work = sgn_part - tanh_remainder(y0, y1, r0, 2 * rate_r / d) - rate_r * mean_r_ds;
  if (!(r1 > 0)) return {{0, 0}, work};
  const double cos1 = std::tanh(y1), sin1 = std::copysign(1 / std::cosh(y1), s);
  return {r1 * (cos1 * e + sin1 * e_perp), work};
}

}  // namespace detail

namespace detail {
inline spring_segment spring_step_in_contact(double h, vec2 u0, double zeta0, double dzeta, vec2 dxi, double fk) noexcept {
  const double zeta1 = zeta0 + dzeta;
  const bool was_in = zeta0 > h, is_in = zeta1 > h;
  if (!was_in && !is_in) return {{0, 0}, 0};
  const double d = norm(dxi);
  const double rate_r = fk * dzeta;  // r' per unit s
  double s_begin = 0, s_end = 1, r0 = fk * (zeta0 - h);
  if (!was_in) s_begin = (h - zeta0) / dzeta, r0 = 0, u0 = {};
  if (!is_in) s_end = (zeta0 - h) / -dzeta;
  const double span = s_end - s_begin;
  if (!(span > 0)) return {{0, 0}, 0};
  if (d == 0) {  // the anchor stands: the shrinking disc pulls u in radially
    const double r1 = is_in ? r0 + rate_r * span : 0.0;
    const double n0 = norm(u0);
    if (n0 <= r1) return {u0, 0};
    return {(r1 / n0) * u0, 0.5 * (n0 * n0 - r1 * r1)};  // the work of the radial pull-in
  }
  const vec2 e = (1 / d) * dxi;
  if (r0 == 0) {  // enters (or starts at its level): sticks if D <= r', else slides along ê
    if (d <= rate_r) return {span * dxi, 0};
    const double r1 = rate_r * span;
    return {r1 * e, (d - rate_r) * 0.5 * r1 * span};
  }
  if (const double n0 = norm(u0); n0 > r0) u0 = (r0 / n0) * u0;  // clamp: rounding may leave it just outside
  // Stick: the largest root t in [0, span] of |u0 + tΔξ|² = (r0 + r't)², if the end is outside.
  const auto gap = [&](double t) { return r0 + rate_r * t - norm(u0 + t * dxi); };
  double t_exit = span;
  if (gap(span) < 0) {
    const double a = d * d - rate_r * rate_r, b = dot(u0, dxi) - r0 * rate_r, c = dot(u0, u0) - r0 * r0;
    const double disc = std::sqrt(std::max(0.0, b * b - a * c));
    const double q = -(b + std::copysign(disc, b));
    double best = 0;
    for (double t : {a != 0 ? q / a : -c / (2 * b), q != 0 ? c / q : 0.0}) {
      // A spring that just reaches its disc at the end (a retraced segment) has its root at
      // span up to rounding, which may put it just beyond: that is the exit, not a root below.
      if (t > span && t <= span * (1 + 1e-9)) t = span;
      if (t <= span && t > best && std::isfinite(t)) best = t;
    }
    t_exit = best;
  }
  const vec2 u_exit = u0 + t_exit * dxi;
  if (t_exit >= span) return {u_exit, 0};
  const double r_exit = r0 + rate_r * t_exit;
  if (!(r_exit > 0)) return {{0, 0}, 0};
  const double n_exit = norm(u_exit);
  const vec2 on_bound = n_exit > 0 ? (r_exit / n_exit) * u_exit : r_exit * e;
  const double c = dot(on_bound, e) / r_exit, s = cross(e, on_bound) / r_exit;
  return slide(e, r_exit, c, s, rate_r, d, span - t_exit);
}
}  // namespace detail

/// Spring of level h, elongation u0 at ζ0, along the straight segment to (ζ0 + Δζ, ξ + Δξ);
/// fk = fκ. Exact to rounding (and about 1e-11 relative in the slide's work). A spring that
/// leaves contact ends at exactly zero.
inline spring_segment spring_step(double h, vec2 u0, double zeta0, double dzeta, vec2 dxi, double fk) noexcept {
  spring_segment seg = detail::spring_step_in_contact(h, u0, zeta0, dzeta, dxi, fk);
  if (!(zeta0 + dzeta > h)) seg.elongation = {};
  return seg;
}

}  // namespace elfric
