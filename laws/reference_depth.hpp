// SPDX-License-Identifier: MIT
// A 2D half-plane law made displacement-controlled by a reference depth d (docs/closed_forms.md §3b, generalised from Hertz to any symmetric profile).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>
#include <type_traits>
#include <vector>

#include <boost/math/quadrature/gauss.hpp>

#include <elfric/laws/detail/numerics.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Law2D (λ = half-width a, no finite approach) with the approach ζ measured between the
/// surface point x = 0 and the point on the symmetry axis at depth d, summed over both
/// bodies (plane strain, 1/E* = Σ(1 − νᵢ²)/Eᵢ, χ = Σ νᵢ(1 + νᵢ)/Eᵢ). λ = ζ.
///
/// Derivation: growing the contact from a to a + da adds the flat-punch pressure
/// (dP/da) da/(π√(a² − x²)) (the homogeneous solution; docs/closed_forms.md §3a), and integrating
/// the Flamant strain ε_zz of that pressure along the axis from 0 to d gives
///   dζ/dP = δ₁(a) = (1/π)[2 asinh(d/a)/E* − (1/E* + χ) d/√(a² + d²)],
/// so ζ(a) = ∫_{a₀}^{a} P'(t) δ₁(t) dt (a₀: the half-width at first load) and dF/dζ = 1/δ₁(a).
/// For the cylinder this reproduces docs/closed_forms.md §3b exactly (cylinder_law::reference_approach
/// is used); otherwise ζ(a) is a fixed composite Gauss–Legendre rule in t = aₖ + w² on each
/// piece between breakpoints (removing the √ at each breakpoint), so it runs on any scalar.
/// δ₁ > 0 for all d > 0 and ν ∈ (−1, ½], so ζ(a) increases.
///
/// Meaning and limits: ζ is the approach of a half-plane relative to a point at depth d,
/// a stand-in for a body of size ~d; only approaches at the same d are comparable (they
/// carry P ln d). Physically meaningful for d ≫ a (the half-plane idealisation of a
/// finite body); the cylinder-centre approach of a finite disc is a different quantity.
template <class Law2D>
class with_reference_depth {
 public:
  static constexpr law_dimension dimension = law_dimension::plane_2d;
  static constexpr bool has_finite_approach = true;

  with_reference_depth(Law2D law, double depth, double lateral_compliance)
      : law_(std::move(law)),
        d_(detail::require_positive(law_.name(), "reference depth d", depth)),
        chi_(lateral_compliance) {
    if (!std::isfinite(chi_)) throw invalid_parameter(law_.name(), "lateral compliance chi", chi_, "finite");
    inv_e_ = 1 / law_.effective_modulus();
    if (!(inv_e_ + chi_ > 0) || !(chi_ <= inv_e_ * (1 + 1e-12)))  // Σ(1+ν)/E > 0, E*(1/E* + χ) <= 2
      throw invalid_parameter(law_.name(), "lateral compliance chi", chi_, "in (-1/E*, 1/E*] (nu in (-1, 0.5])");
  }

  [[nodiscard]] std::string_view name() const noexcept { return law_.name(); }
  [[nodiscard]] const Law2D& base() const noexcept { return law_; }
  [[nodiscard]] double reference_depth() const noexcept { return d_; }
  [[nodiscard]] double lateral_compliance() const noexcept { return chi_; }

  /// ζ(a) at this depth (0 at the first-load half-width and below).
  template <class T>
  [[nodiscard]] T approach_at_half_width(T a) const noexcept {
    const T a0 = T(law_.initial_half_width());
    if (!(a > a0)) return T(0);
    return approach_at_excess(T(a - a0));
  }
  /// a(ζ) = a₀ + t(ζ), the excess t = a − a₀ solved for in its own digits (see excess).
  template <class T>
  [[nodiscard]] T contact_radius(T zeta) const noexcept {
    if (!(zeta > 0)) return T(0);
    return T(law_.initial_half_width()) + excess(zeta);
  }
  /// F(ζ) = P(a₀ + t(ζ)) from the excess t (the base law's force_of_excess where it has one: t
  /// can be far below ulp(a₀) at the smallest ζ). In double, t and P are evaluated in long
  /// double (P ∝ t^{3/2} near a flat part, so t to double precision only costs 1.5 ulps more).
  template <class T>
  [[nodiscard]] T force(T zeta) const noexcept {
    if (!(zeta > 0)) return T(0);
    if constexpr (std::is_same_v<T, double>) {
      return static_cast<double>(force<long double>(zeta));
    } else {
      return base_force(excess(zeta));
    }
  }
  /// dF/dζ = 1/δ₁(a) = π/[2 asinh(d/a)/E* − (1/E* + χ) d/√(a² + d²)].
  template <class T>
  [[nodiscard]] T stiffness(T zeta) const noexcept {
    if (!(zeta > 0)) return T(0);
    if constexpr (std::is_same_v<T, double>) {
      return static_cast<double>(stiffness<long double>(zeta));
    } else {
      return T(1) / flat_compliance(contact_radius(zeta));
    }
  }
  /// ∫_0^ζ F dz = ∫_{a₀}^{a(ζ)} P(a) dζ/da da = ∫ P P' δ₁ da (z = ζ(a)): one root, no nested solves.
  [[nodiscard]] double force_integral(double zeta) const noexcept {
    using ld = long double;
    if (!(zeta > 0)) return 0.0;
    const ld t = excess<ld>(zeta);
    if (!(t > 0)) return 0.0;
    if (!(t < std::numeric_limits<ld>::infinity())) return std::numeric_limits<double>::infinity();
    return static_cast<double>(weighted_approach_integral(t, [&](ld e) { return base_force(e); }));
  }
  [[nodiscard]] double pressure(double x, double zeta) const noexcept {
    return zeta > 0 ? law_.pressure(x, contact_radius(zeta)) : 0.0;
  }
  [[nodiscard]] double pressure_difference(double x, double z1, double z2) const noexcept {
    return elfric::pressure_difference(law_, x, contact_radius(z1), contact_radius(z2));
  }
  /// ∫_{ζ₂}^{ζ₁} dF/dζ (1/δ₁) without cancellation: detail::force_difference_by_stiffness.
  [[nodiscard]] double force_difference(double z1, double z2) const noexcept {
    return detail::force_difference_by_stiffness(*this, z1, z2);
  }
  /// ζ(F): the excess t with P(a₀ + t) = F (solved in t where the base law gives P of the
  /// excess, so small forces keep their digits), then ζ(t).
  [[nodiscard]] double approach(double force) const noexcept {
    if (!(force > 0)) return std::isnan(force) ? force : 0.0;
    if (std::isinf(force)) return force;
    if constexpr (requires { law_.template force_of_excess<double>(1.0); }) {
      const double guess = std::max(0.0, elfric::approach(law_, force) - law_.initial_half_width());
      auto f = [&](double t) { return law_.template force_of_excess<double>(t) - force; };
      return approach_at_excess(detail::increasing_root<double>(f, guess));
    } else {
      return approach_at_half_width(elfric::approach(law_, force));
    }
  }

  /// δ₁(a) = dζ/dP (asinh and d/√(a² + d²) without overflow of (d/a)² at the smallest a).
  template <class T>
  [[nodiscard]] T flat_compliance(T a) const noexcept {
    using std::asinh;  // std's for double, Boost.Multiprecision's (by ADL) for the reference type
    const T u = T(d_) / a;
    return (T(2) * asinh(u) * T(inv_e_) - T(inv_e_ + chi_) * detail::over_hypot_one(u)) /
           T(std::numbers::pi);
  }

 private:
  /// P and dP/da of the base law at a = a₀ + t.
  template <class T>
  T base_force(T t) const noexcept {
    if constexpr (requires { law_.template force_of_excess<T>(t); }) return law_.template force_of_excess<T>(t);
    else return law_.template force<T>(T(T(law_.initial_half_width()) + t));
  }
  template <class T>
  T base_stiffness(T t) const noexcept {
    if constexpr (requires { law_.template stiffness_of_excess<T>(t); })
      return law_.template stiffness_of_excess<T>(t);
    else
      return law_.template stiffness<T>(T(T(law_.initial_half_width()) + t));
  }
  /// ζ at a = a₀ + t: the cylinder's closed form (a₀ = 0), else ∫ P' δ₁ over the excess; +inf at
  /// t = +inf (the pieces of the integral would never reach it).
  template <class T>
  T approach_at_excess(T t) const noexcept {
    if (!(t > T(0))) return T(0);
    if (!(t < std::numeric_limits<T>::infinity())) return t;
    if constexpr (requires { law_.reference_approach(t, T(d_), T(chi_)); }) {
      return law_.reference_approach(T(T(law_.initial_half_width()) + t), T(d_), T(chi_));
    } else {
      return weighted_approach_integral(t, [](T) { return T(1); });
    }
  }
  /// t(ζ) in T: the double root, then (for a wider T) Newton steps in T from it (quadratic: one
  /// or two steps reach T's precision).
  template <class T>
  T excess(T zeta) const noexcept {
    if constexpr (std::is_same_v<T, double>) {
      return double_excess(zeta);
    } else {
      using std::abs, std::sqrt;
      const T eps = std::numeric_limits<T>::epsilon();
      T x = T(double_excess(static_cast<double>(zeta)));
      if (!(x > T(0)) || !(x < std::numeric_limits<T>::infinity())) return x;
      for (int it = 0; it < 12; ++it) {
        const T fx = approach_at_excess(x) - zeta;
        const T slope = base_stiffness(x) * flat_compliance(T(T(law_.initial_half_width()) + x));
        if (fx == 0 || !(slope > 0)) break;
        T next = x - fx / slope;
        if (!(next > T(0))) next = x / T(2);
        const T step = abs(next - x);
        x = next;
        // quadratic convergence: after a step below √ε·t the next one is below ε·t
        if (step <= sqrt(eps) * x) break;
      }
      return x;
    }
  }
  /// t(ζ) in double: detail::increasing_root (a ratio-16 bracket anywhere in the range of
  /// double, TOMS 748, the sign change to the ulp) from a guess by secants in log t against
  /// log ζ (ζ ∝ t^{3/2} near a flat part, ∝ t² ln(d/t) from a point, ∝ t d far beyond d), so
  /// the bracket search takes a few steps, not ~250 at ζ = 1e-300. +inf for ζ = +inf.
  double double_excess(double zeta) const noexcept {
    if (!(zeta > 0)) return 0.0;
    if (std::isinf(zeta)) return zeta;
    const double a0 = law_.initial_half_width();
    double t = a0 > 0 ? a0 : d_, z = approach_at_excess(t);
    double power = a0 > 0 ? 2.0 / 3.0 : 0.5;  // d ln t / d ln ζ at the start
    for (int k = 0; k < 4 && z > 0 && std::isfinite(z); ++k) {
      const double log_ratio = std::log(zeta) - std::log(z);
      if (std::abs(log_ratio) < 1) break;
      const double next = t * std::exp(std::clamp(power * log_ratio, -600.0, 600.0));
      if (!(next >= std::numeric_limits<double>::min() && next <= std::numeric_limits<double>::max())) break;
      const double z_next = approach_at_excess(next);
      if (!(z_next > 0 && std::isfinite(z_next)) || z_next == z) break;
      power = std::clamp(std::log(next / t) / std::log(z_next / z), 0.1, 10.0);
      t = next, z = z_next;
    }
    return detail::increasing_root<double>([&](double e) { return approach_at_excess(e) - zeta; }, t);
  }
  /// ∫_{a₀}^{a₀+t} P'(a) δ₁(a) g(a − a₀) da over the pieces between the profile's breakpoints, in
  /// the excess (nodes a₀ + e, P' from e itself).
  template <class T, class G>
  T weighted_approach_integral(T t, G g) const noexcept {
    const double a0 = law_.initial_half_width();
    std::vector<double> nodes{0.0};
    if constexpr (requires { law_.profile().breakpoints(); })
      for (double x : law_.profile().breakpoints())
        if (x > a0 && T(x - a0) < t) nodes.push_back(x - a0);
    std::sort(nodes.begin(), nodes.end());
    T sum = T(0);
    for (std::size_t k = 0; k < nodes.size(); ++k) {
      const T left = T(nodes[k]);
      const T right = k + 1 < nodes.size() ? T(nodes[k + 1]) : t;
      const double gap = k > 0 ? nodes[k] - nodes[k - 1] : a0;  // to the previous singularity
      sum += piece(left, right, gap, g);
    }
    return sum;
  }
  /// ∫_left^right P' δ₁ g de (left, right: excesses) with e = left + w²: geometric pieces towards
  /// w = 0 when a₀ + left = 0 (where δ₁ ~ ln a), else equal pieces no longer than half the
  /// distance (in w) to the nearest singularity of the integrand; 10-point Gauss–Legendre on each.
  template <class T, class G>
  T piece(T left, T right, double gap, G g) const noexcept {
    using std::sqrt;
    const T a0 = T(law_.initial_half_width());
    const double left_a = static_cast<double>(a0 + left);
    const T w_max = sqrt(right - left);
    auto f = [&](T w) {
      const T e = left + w * w;
      // P'δ₁ first: P' alone overflows for a > 1e250 (with 2w), P'δ₁ ~ d does not
      return T(2) * w * (base_stiffness(e) * flat_compliance(T(a0 + e))) * g(e);
    };
    using rule = boost::math::quadrature::gauss<T, 10>;
    T sum = T(0);
    if (!(left_a > 0)) {
      T top = w_max;
      for (int j = 0; j < 24; ++j) {
        sum += rule::integrate(f, top / T(2), top);
        top /= T(2);
      }
      return sum + rule::integrate(f, T(0), top);
    }
    const double scale = std::min(gap > 0 ? gap : left_a, d_);
    const double reach = 0.5 * std::sqrt(std::min(left_a, scale));
    constexpr int equal_pieces = 64;
    const double pieces = std::ceil(static_cast<double>(w_max) / reach);
    if (pieces <= equal_pieces) {
      const int m = std::max(1, static_cast<int>(pieces));
      for (int j = 0; j < m; ++j) sum += rule::integrate(f, w_max * T(j) / T(m), w_max * T(j + 1) / T(m));
      return sum;
    }
    // Beyond 64 pieces of width `reach` every singularity (within √max(a, d) of w = 0) is
    // at distance >= w from the piece: pieces [w, 1.5w] (Bernstein ρ >= 5 + √24, so 10-point
    // Gauss–Legendre is exact to ~ρ^{-20} = 1e-20) keep the accuracy, and their count grows
    // with log a, not √a (~850 pieces at a = 1e300: no hang, no int overflow at huge ζ).
    T w = T(0);
    for (int j = 0; j < equal_pieces; ++j, w += T(reach)) sum += rule::integrate(f, w, w + T(reach));
    while (w < w_max) {
      const T next = std::min(w_max, w + std::max(T(reach), w / T(2)));
      sum += rule::integrate(f, w, next);
      w = next;
    }
    return sum;
  }

  Law2D law_;
  double d_, chi_;
  double inv_e_{};
};

}  // namespace elfric
