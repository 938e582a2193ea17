// SPDX-License-Identifier: MIT
// A general symmetric 2D profile on a half-plane, given by its slope h'(x) (Muskhelishvili inversion; Johnson 1985 ch. 2; docs/closed_forms.md §3a).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <string_view>
#include <utility>
#include <vector>

#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <elfric/laws/detail/numerics.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/local_profile.hpp>  // invalid_row
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// h'(x) piecewise linear through (xᵢ, h'ᵢ): x₀ = 0, x increasing, h' >= 0 non-decreasing
/// (a convex profile, so that P(a) increases and the contact is one interval); beyond the
/// last row the last segment is extended. Its moments are exact in any scalar type.
class piecewise_linear_slope {
 public:
  piecewise_linear_slope(std::vector<double> x, std::vector<double> slope);

  [[nodiscard]] double slope(double x) const noexcept { return value(x); }
  [[nodiscard]] double curvature(double x) const noexcept {
    const std::size_t i = seg(std::abs(x));
    return (d_->v[i + 1] - d_->v[i]) / (d_->x[i + 1] - d_->x[i]);
  }
  [[nodiscard]] const std::vector<double>& breakpoints() const noexcept { return d_->x; }
  /// The largest x with h' = 0 on [0, x] (the flat part; P = 0 until a exceeds it).
  [[nodiscard]] double flat_half_width() const noexcept { return d_->flat; }

  /// ∫_0^a s h'(s)/√(a² − s²) ds, per segment with ∫s/√ = −√(a² − s²), ∫s²/√ = (a²/2)asin(s/a) − (s/2)√(a² − s²).
  /// The segment that ends at a is written h' = h'(sₖ) + β(s − sₖ), where (s = a cos φ, θ = acos(sₖ/a))
  /// ∫_{sₖ}^{a} s(s − sₖ)/√(a² − s²) ds = (a²/4)(2θ − sin 2θ) > 0 (the load of the plane rounded
  /// punch, Ciavarella, Hills & Monno 1998, Proc. IMechE C 212:319; docs/closed_forms.md §2a): a
  /// sum of positive terms (the form above cancels to O(θ³) of its O(θ) terms as a → sₖ, just
  /// past a knot).
  template <class T>
  [[nodiscard]] T moment(T a) const noexcept {
    return moment_at(a, T(a - T(d_->flat)));
  }
  /// The moment at a = flat + t, from the excess t itself: t below ulp(flat) keeps its digits.
  template <class T>
  [[nodiscard]] T moment_of_excess(T t) const noexcept {
    return moment_at(T(T(d_->flat) + t), t);
  }
  /// ∫_0^λ (∫_0^a s h'(s)/√(a² − s²) ds) da = ∫_0^λ s h'(s) acosh(λ/s) ds (order swapped), per
  /// segment with ∫s·acosh = (s²/2)acosh − (λ/2)√(λ² − s²) and
  /// ∫s²·acosh = (s³/3)acosh + (λ/6)[λ² asin(s/λ) − s√(λ² − s²)]; long double for the differences.
  [[nodiscard]] double moment_integral(double lambda) const noexcept {
    using ld = long double;
    const auto& d = *d_;
    const ld l = lambda;
    auto root = [&](ld s) { return std::sqrt((l - s) * (l + s)); };
    auto ach = [&](ld s) { return s > 0 ? std::log((l + root(s)) / s) : ld(0); };  // acosh(λ/s)
    auto g1 = [&](ld s) { return s * s / 2 * ach(s) - l / 2 * root(s); };
    auto g2 = [&](ld s) { return s * s * s / 3 * ach(s) + l / 6 * (l * l * std::asin(std::min(ld(1), s / l)) - s * root(s)); };
    ld sum = 0;
    for (std::size_t k = 0; k + 1 < d.x.size(); ++k) {
      const ld lo = d.x[k];
      if (!(lo < l)) break;
      const bool last = k + 2 == d.x.size();
      const ld hi = (last || !(ld(d.x[k + 1]) < l)) ? l : ld(d.x[k + 1]);
      const ld beta = ld(d.v[k + 1] - d.v[k]) / ld(d.x[k + 1] - d.x[k]);
      const ld alpha = ld(d.v[k]) - beta * lo;
      sum += alpha * (g1(hi) - g1(lo)) + beta * (g2(hi) - g2(lo));
    }
    return static_cast<double>(sum);
  }
  /// p(x) from the inversion integral done per segment (∫ds/((s − x)√(a² − s²)) =
  /// −ln|(a² − xs + √(a² − x²)√(a² − s²))/(s − x)|/√(a² − x²)), summed by parts over the
  /// knots sⱼ < a so that the logs that diverge at x = sⱼ appear as (sⱼ − x)ln|sⱼ − x| (Dⱼ = jump of h''):
  ///   p = (E*/(2π)){2c Σ βₖ Δasinₖ + 2h'(0) ln((a + c)/|x|)
  ///        + Σ Dⱼ[(sⱼ − x)(ln|sⱼ − x| − ln(N₊/a)) + (sⱼ + x)(ln(sⱼ + x) − ln(N₋/a))]},
  /// c = √(a² − x²), N± = a² ∓ x sⱼ + c√(a² − sⱼ²).  Returns the braces.
  [[nodiscard]] double pressure_bracket(double x, double a) const noexcept {
    using std::atan2, std::log, std::sqrt;
    const auto& d = *d_;
    const double c = sqrt((a - x) * (a + x));
    double sum = 0, slopes = 0;
    auto xlog = [](double u) { return u == 0 ? 0.0 : u * log(std::abs(u)); };
    for (std::size_t k = 0; k + 1 < d.x.size(); ++k) {
      const double lo = d.x[k];
      if (!(lo < a)) break;
      const bool last = k + 2 == d.x.size();
      const double hi = (last || !(d.x[k + 1] < a)) ? a : d.x[k + 1];
      const double beta = (d.v[k + 1] - d.v[k]) / (d.x[k + 1] - d.x[k]);
      const double c_lo = sqrt((a - lo) * (a + lo)), c_hi = sqrt((a - hi) * (a + hi));
      slopes += beta * atan2(hi * c_lo - lo * c_hi, c_hi * c_lo + hi * lo);
      if (k > 0) {  // the knot lo = sⱼ, jump Dⱼ of h''
        const double prev = (d.v[k] - d.v[k - 1]) / (d.x[k] - d.x[k - 1]);
        const double jump = beta - prev;
        if (jump != 0) {
          const double n_plus = (a * a - x * lo + c * c_lo) / a, n_minus = (a * a + x * lo + c * c_lo) / a;
          sum += jump * (xlog(lo - x) - (lo - x) * log(n_plus) + xlog(lo + x) - (lo + x) * log(n_minus));
        }
      }
    }
    if (d.v[0] != 0) sum += 2 * d.v[0] * log((a + c) / x);
    return 2 * c * slopes + sum;
  }
  /// d/da of the moment: h'(0) + a ∫_0^{π/2} h''(a sin φ) dφ = h'(0) + a Σ βₖ [asin(·/a)]ₖ.
  template <class T>
  [[nodiscard]] T moment_derivative(T a) const noexcept {
    return moment_derivative_at(a, T(a - T(d_->flat)));
  }
  template <class T>
  [[nodiscard]] T moment_derivative_of_excess(T t) const noexcept {
    return moment_derivative_at(T(T(d_->flat) + t), t);
  }

 private:
  /// a − xₖ as (flat − xₖ) + t with t = a − flat exact: the knot at the end of the flat part is
  /// resolved to the digits of t, not to ulp(flat). In units of `unit`.
  template <class T>
  T gap(std::size_t k, T t, T unit) const noexcept {
    return T(T(T(d_->flat) - T(d_->x[k])) + t) / unit;
  }
  /// One segment [lo, hi] of h' under the contact, lengths in units of `unit` (a power of two, so
  /// that a² and (a − s)(a + s) do not overflow for a > 1e154): c = √(a² − s²) at its ends (0 at
  /// hi = a when to_a) and β = h'' on it, in 1/unit.
  template <class T>
  struct segment {
    std::size_t k;
    T lo, hi, c_lo, c_hi, beta;
    bool to_a;
  };
  /// Calls visit(segment) for every segment with xₖ < a, given t = a − flat; returns the unit.
  template <class T, class Visit>
  T for_each_segment(T a, T t, Visit visit) const noexcept {
    using std::sqrt;
    const auto& d = *d_;
    const T unit = length_unit(a), au = a / unit;
    for (std::size_t k = 0; k + 1 < d.x.size(); ++k) {
      const T gap_lo = gap(k, t, unit);
      if (!(gap_lo > 0)) break;
      const T gap_hi = k + 2 == d.x.size() ? T(0) : gap(k + 1, t, unit);
      const bool to_a = !(gap_hi > 0);
      const T lo = T(d.x[k]) / unit, hi = to_a ? au : T(d.x[k + 1]) / unit;
      const T beta = T((d.v[k + 1] - d.v[k]) / (d.x[k + 1] - d.x[k])) * unit;
      visit(segment<T>{k, lo, hi, sqrt(gap_lo * (au + lo)), to_a ? T(0) : T(sqrt(gap_hi * (au + hi))), beta, to_a});
    }
    return unit;
  }
  /// asin(hi/a) − asin(lo/a) from the sine and cosine of the difference: no cancellation.
  template <class T>
  static T asin_difference(const segment<T>& g) noexcept {
    using std::atan2;
    return atan2(g.hi * g.c_lo - g.lo * g.c_hi, g.c_hi * g.c_lo + g.hi * g.lo);
  }
  /// moment(a) with t = a − flat given.
  template <class T>
  T moment_at(T a, T t) const noexcept {
    using std::atan2;
    if (!(a < std::numeric_limits<T>::infinity())) return a;  // +inf (inf − inf in the segment sums)
    const auto& d = *d_;
    const T au = a / length_unit(a);
    T first = T(0), second = T(0);  // the parts of degree 1 and 2 in the lengths, in units of `unit`
    const T unit = for_each_segment(a, t, [&](const segment<T>& g) {
      const T v = T(d.v[g.k]);
      if (g.to_a) {
        first += v * g.c_lo;
        second += g.beta * au * au / T(4) * detail::x_minus_sin(T(2) * atan2(g.c_lo, g.lo));
        return;
      }
      first += (v - g.beta * g.lo) * (g.c_lo - g.c_hi);
      second += g.beta * (au * au / T(2) * asin_difference(g) - (g.hi * g.c_hi - g.lo * g.c_lo) / T(2));
    });
    return unit * (first + second);
  }
  /// moment_derivative(a) with t = a − flat given.
  template <class T>
  T moment_derivative_at(T a, T t) const noexcept {
    if (!(a < std::numeric_limits<T>::infinity())) return a;  // +inf (inf − inf in the segment sums)
    T sum = T(0);
    const T unit = for_each_segment(a, t, [&](const segment<T>& g) { sum += g.beta * asin_difference(g); });
    return T(d_->v[0]) + a / unit * sum;
  }
  /// 1 for a <= 2^500 (the formulas unchanged), else the power of two 2^⌊log₂ a⌋: dividing every
  /// length by it is exact and keeps squares of lengths finite.
  template <class T>
  static T length_unit(T a) noexcept {
    const double ad = static_cast<double>(a);
    if (!(ad > 0x1p500) || !std::isfinite(ad)) return T(1);
    return T(std::ldexp(1.0, std::ilogb(ad)));
  }
  struct data {
    std::vector<double> x, v;
    double flat;
  };
  std::size_t seg(double x) const noexcept {
    const auto& xs = d_->x;
    const std::size_t i = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x) - xs.begin());
    return std::clamp<std::size_t>(i, 1, xs.size() - 1) - 1;
  }
  double value(double x) const noexcept {
    const double sign = x < 0 ? -1.0 : 1.0;
    x = std::abs(x);
    const std::size_t i = seg(x);
    const auto& d = *d_;
    return sign * (d.v[i] + (x - d.x[i]) * (d.v[i + 1] - d.v[i]) / (d.x[i + 1] - d.x[i]));
  }
  std::shared_ptr<const data> d_;
};

inline piecewise_linear_slope::piecewise_linear_slope(std::vector<double> x, std::vector<double> v) {
  constexpr std::string_view owner = "half-plane";
  if (x.size() != v.size() || x.size() < 2)
    throw invalid_parameter(owner, "number of slope rows", static_cast<double>(x.size()), ">= 2 (x,dh pairs)");
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!std::isfinite(x[i]) || x[i] < 0) throw invalid_row(owner, "x", i + 1, x[i], "finite and >= 0");
    if (!std::isfinite(v[i]) || v[i] < 0) throw invalid_row(owner, "dh", i + 1, v[i], "finite and >= 0");
    if (i == 0) {
      if (x[0] != 0) throw invalid_row(owner, "x", 1, x[0], "0 (the table starts on the axis)");
      continue;
    }
    if (!(x[i] > x[i - 1]))
      throw invalid_row(owner, "x", i + 1, x[i],
                        fmt::format("> x at row {} = {} ({})", i, x[i - 1], x[i] == x[i - 1] ? "duplicate" : "unsorted"));
    if (v[i] < v[i - 1])
      throw invalid_row(owner, "dh", i + 1, v[i],
                        fmt::format(">= dh at row {} = {} (the profile must be convex)", i, v[i - 1]));
  }
  if (!(v.back() > 0)) throw invalid_row(owner, "dh", v.size(), v.back(), "> 0 (the profile must rise)");
  double flat = 0;
  for (std::size_t i = 0; i < v.size() && v[i] == 0; ++i) flat = x[i];
  d_ = std::make_shared<const data>(data{std::move(x), std::move(v), flat});
}

/// h' and h'' as callables (double → double, must not throw), with the abscissae where
/// either is not smooth and the flat half-width (h' = 0 on [0, flat]).
template <class Slope, class Curvature>
struct callable_slope {
  Slope slope_fn;
  Curvature curvature_fn;
  std::vector<double> breaks;
  double flat = 0;
  [[nodiscard]] double slope(double x) const noexcept { return x < 0 ? -slope_fn(-x) : slope_fn(x); }
  [[nodiscard]] double curvature(double x) const noexcept { return curvature_fn(std::abs(x)); }
  [[nodiscard]] const std::vector<double>& breakpoints() const noexcept { return breaks; }
  [[nodiscard]] double flat_half_width() const noexcept { return flat; }
};

namespace detail {
/// ∫_lo^hi f by Gauss–Kronrod 21, split at the given interior points (where f is not smooth);
/// on each piece f is analytic, so the 21-point rule is already at rounding level and the
/// adaptive refinement (depth <= 6) only guards against a near-singular callable.
template <class F>
double split_integral(F f, std::vector<double> cuts, double lo, double hi) noexcept {
  cuts.push_back(lo);
  cuts.push_back(hi);
  std::sort(cuts.begin(), cuts.end());
  double sum = 0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double l = std::max(lo, cuts[i]), h = std::min(hi, cuts[i + 1]);
    if (h > l) sum += boost::math::quadrature::gauss_kronrod<double, 21>::integrate(f, l, h, 6, 1e-14);
  }
  return sum;
}
}  // namespace detail

/// Symmetric profile h(|x|) with slope h' (odd) on a half-plane, plane strain, modulus E*;
/// λ = the half-width a, bounded pressure at both edges:
///   P(a) = E*∫_0^a s h'(s)/√(a² − s²) ds,   dP/da = E*[h'(0) + a∫_0^{π/2} h''(a sin φ) dφ],
///   p(x) = (E*/(2π))√(a² − x²) PV∫_{−a}^{a} h'(s)/(√(a² − s²)(s − x)) ds
///        = (E*/(2π))√(a² − x²) ∫_{−π/2}^{π/2} [h'(a sin φ) − h'(x)]/(a sin φ − x) dφ
/// (the PV of 1/(√(a² − s²)(s − x)) vanishes, leaving a bounded difference quotient; h''
/// replaces it where s → x). Profile: piecewise_linear_slope (exact moments, any scalar;
/// the CLI's `x,dh` table) or callable_slope (adaptive Gauss–Kronrod, double).
/// Valid for convex profiles (P increasing) and a ≪ the profile's radius of curvature.
template <class Profile>
class basic_half_plane_law {
 public:
  static constexpr law_dimension dimension = law_dimension::plane_2d;
  static constexpr bool has_finite_approach = false;

  basic_half_plane_law(double effective_modulus, Profile profile)
      : modulus_(detail::require_positive("half-plane", "effective modulus E*", effective_modulus)),
        profile_(std::move(profile)) {}

  [[nodiscard]] static constexpr std::string_view name() noexcept { return "half-plane"; }
  [[nodiscard]] double effective_modulus() const noexcept { return modulus_; }
  [[nodiscard]] const Profile& profile() const noexcept { return profile_; }
  [[nodiscard]] double initial_half_width() const noexcept { return profile_.flat_half_width(); }

  template <class T>
  [[nodiscard]] T force(T a) const noexcept {
    if (!(a > T(profile_.flat_half_width()))) return T(0);
    if constexpr (requires { profile_.template moment<T>(a); }) {
      return T(modulus_) * profile_.template moment<T>(a);
    } else {
      const double ad = a;
      auto f = [&](double phi) { const double s = ad * std::sin(phi); return s * profile_.slope(s); };
      return T(modulus_ * detail::split_integral(f, angles(ad), 0.0, std::numbers::pi / 2));
    }
  }
  template <class T>
  [[nodiscard]] T stiffness(T a) const noexcept {
    if (!(a > T(profile_.flat_half_width()))) return T(0);
    if constexpr (requires { profile_.template moment_derivative<T>(a); }) {
      return T(modulus_) * profile_.template moment_derivative<T>(a);
    } else {
      const double ad = a;
      auto f = [&](double phi) { return profile_.curvature(ad * std::sin(phi)); };
      return T(modulus_ * (profile_.slope(0.0) + ad * detail::split_integral(f, angles(ad), 0.0, std::numbers::pi / 2)));
    }
  }
  template <class T>
  [[nodiscard]] T contact_radius(T a) const noexcept {
    return a > T(profile_.flat_half_width()) ? a : T(0);
  }
  /// P and dP/da at a = flat + t from the excess t (the profile's exact moments in t): t below
  /// ulp(flat) keeps its digits, for with_reference_depth, which solves for t.
  template <class T>
  [[nodiscard]] T force_of_excess(T t) const noexcept
    requires requires(const Profile& p) { p.moment_of_excess(t); }
  {
    return t > T(0) ? T(T(modulus_) * profile_.moment_of_excess(t)) : T(0);
  }
  template <class T>
  [[nodiscard]] T stiffness_of_excess(T t) const noexcept
    requires requires(const Profile& p) { p.moment_derivative_of_excess(t); }
  {
    return t > T(0) ? T(T(modulus_) * profile_.moment_derivative_of_excess(t)) : T(0);
  }
  [[nodiscard]] double pressure(double x, double a) const noexcept {
    x = std::abs(x);
    if (!(a > profile_.flat_half_width()) || !(x < a)) return 0.0;
    if constexpr (requires { profile_.pressure_bracket(x, a); }) {
      return std::max(0.0, modulus_ / (2 * std::numbers::pi) * profile_.pressure_bracket(x, a));
    }
    const double hx = profile_.slope(x), cx = profile_.curvature(x);
    auto quotient = [&](double phi) {
      const double s = a * std::sin(phi);
      if (std::abs(s - x) <= 1e-7 * a) return cx;
      return (profile_.slope(s) - hx) / (s - x);
    };
    std::vector<double> cuts = angles(a);
    for (std::size_t i = 0, n = cuts.size(); i < n; ++i) cuts.push_back(-cuts[i]);
    cuts.push_back(std::asin(x / a));
    const double integral = detail::split_integral(quotient, cuts, -std::numbers::pi / 2, std::numbers::pi / 2);
    return std::max(0.0, modulus_ / (2 * std::numbers::pi) * std::sqrt((a - x) * (a + x)) * integral);
  }
  /// ∫_0^λ P(a) da: the profile's exact moment integral, else the law_access fallback.
  [[nodiscard]] double force_integral(double lambda) const noexcept
    requires requires(const Profile& p) { p.moment_integral(1.0); }
  {
    return lambda > 0 ? modulus_ * profile_.moment_integral(lambda) : 0.0;
  }
  /// P(a₁) − P(a₂): the plain difference when P(a₂) <= P(a₁)/16, else ∫ dP/da split at the
  /// breakpoints, graded Gauss towards each piece's left node.
  [[nodiscard]] double force_difference(double a1, double a2) const noexcept {
    const double flat = profile_.flat_half_width();
    if (!(a2 > flat)) return force(a1);
    if (!(a1 > flat)) return -force(a2);
    if (a1 == a2) return 0.0;
    const double sign = a1 > a2 ? 1.0 : -1.0;
    const double hi = std::max(a1, a2), lo = std::min(a1, a2);
    const double p_hi = force(hi), p_lo = force(lo);
    if (p_lo <= p_hi / 16) return sign * (p_hi - p_lo);
    // split at the breakpoints; each piece graded towards its left node (where dP/da has
    // a √ branch), in t itself so that the exact limits keep the width
    std::vector<double> nodes{0.0};
    for (double b : profile_.breakpoints())
      if (b > 0 && b < hi) nodes.push_back(b);
    std::sort(nodes.begin(), nodes.end());
    double sum = 0;
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const double left = nodes[k], right = k + 1 < nodes.size() ? nodes[k + 1] : hi;
      const double l = std::max(lo, left), r = std::min(hi, right);
      if (!(r > l)) continue;
      sum += detail::graded_gauss([&](double t) { return stiffness(t); }, l, r, left);
    }
    return sign * sum;
  }

 private:
  std::vector<double> angles(double a) const {
    std::vector<double> out;
    for (double b : profile_.breakpoints())
      if (b > 0 && b < a) out.push_back(std::asin(b / a));
    return out;
  }

  double modulus_;
  Profile profile_;
};

/// The registered half-plane law: h' from an `x,dh` table.
using half_plane_law = basic_half_plane_law<piecewise_linear_slope>;

/// A half-plane law from callables h'(x) and h''(x) (x >= 0).
template <class Slope, class Curvature>
basic_half_plane_law<callable_slope<Slope, Curvature>> make_half_plane_law(
    double effective_modulus, Slope slope, Curvature curvature, std::vector<double> breakpoints = {},
    double flat_half_width = 0) {
  return {effective_modulus, callable_slope<Slope, Curvature>{std::move(slope), std::move(curvature),
                                                              std::move(breakpoints), flat_half_width}};
}

}  // namespace elfric
