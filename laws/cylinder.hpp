// SPDX-License-Identifier: MIT
// Hertz line contact of a cylinder on a half-plane, per unit length (Hertz 1882; Johnson 1985 ch. 4; docs/closed_forms.md §3b).
#pragma once
#include <cmath>
#include <numbers>
#include <string_view>

#include <elfric/laws/detail/numerics.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Profile h(x) = x²/(2R), plane strain, effective modulus E*; λ = the half-width a:
///   P(a) = πE*a²/(4R),  dP/da = πE*a/(2R),  p(x) = (E*/(2R))√(a² − x²)  (a² = 4PR/(πE*)).
/// There is no finite approach without a reference depth (docs/closed_forms.md §3b); the
/// approach of the surface at x = 0 relative to the axis point at depth d is
/// reference_approach(a, d, χ), and with_reference_depth (laws/reference_depth.hpp) turns
/// it into a displacement-controlled law. Valid for a ≪ R.
class cylinder_law {
 public:
  static constexpr law_dimension dimension = law_dimension::plane_2d;
  static constexpr bool has_finite_approach = false;

  cylinder_law(double effective_modulus, double radius)
      : modulus_(detail::require_positive("cylinder", "effective modulus E*", effective_modulus)),
        radius_(detail::require_positive("cylinder", "radius R", radius)),
        force_coef_(std::numbers::pi * modulus_ / (4 * radius_)),
        pressure_coef_(modulus_ / (2 * radius_)) {}

  [[nodiscard]] static constexpr std::string_view name() noexcept { return "cylinder"; }
  [[nodiscard]] double effective_modulus() const noexcept { return modulus_; }
  [[nodiscard]] double radius() const noexcept { return radius_; }
  /// The half-width at which the load starts (a → 0+).
  [[nodiscard]] static constexpr double initial_half_width() noexcept { return 0.0; }

  template <class T>
  [[nodiscard]] T force(T a) const noexcept {
    return a > 0 ? T(force_coef_) * a * a : T(0);  // (coef·a)·a: a² alone underflows for a < 1e-154
  }
  template <class T>
  [[nodiscard]] T stiffness(T a) const noexcept {
    return a > 0 ? T(2 * force_coef_) * a : T(0);
  }
  template <class T>
  [[nodiscard]] T contact_radius(T a) const noexcept {
    return a > 0 ? a : T(0);
  }
  template <class T>
  [[nodiscard]] T pressure(T x, T a) const noexcept {
    using std::abs, std::sqrt;
    x = abs(x);
    if (!(a > 0) || !(x < a)) return T(0);
    return T(pressure_coef_) * sqrt((a - x) * (a + x));
  }
  [[nodiscard]] double force_difference(double a1, double a2) const noexcept {
    a1 = std::max(a1, 0.0);
    a2 = std::max(a2, 0.0);
    return force_coef_ * (a1 - a2) * (a1 + a2);  // left to right: the product alone can underflow
  }
  [[nodiscard]] double approach(double force) const noexcept {
    if (!(force > 0)) return std::isnan(force) ? force : 0.0;
    return std::sqrt(force / force_coef_);
  }
  [[nodiscard]] double force_integral(double a) const noexcept {
    return a > 0 ? force_coef_ * a * a * a / 3 : 0.0;
  }
  /// (E*/(2R))(a₁² − a₂²)/(√(a₁² − x²) + √(a₂² − x²)) inside the smaller contact.
  [[nodiscard]] double pressure_difference(double x, double a1, double a2) const noexcept {
    x = std::abs(x);
    if (!(a2 > 0) || !(x < a2) || !(a1 > a2)) return pressure(x, a1) - pressure(x, a2);
    const double s1 = std::sqrt((a1 - x) * (a1 + x)), s2 = std::sqrt((a2 - x) * (a2 + x));
    return pressure_coef_ * (a1 - a2) * ((a1 + a2) / (s1 + s2));  // the ratio is O(1): no underflow
  }
  /// Approach of the surface point x = 0 relative to the axis point at depth d, both
  /// bodies (docs/closed_forms.md §3b summed with 1/E* = Σ(1 − νᵢ²)/Eᵢ, χ = Σ νᵢ(1 + νᵢ)/Eᵢ):
  ///   ζ = (2P/π)[asinh(d/a)/E* − χ (d/a)/(√(1 + d²/a²) + d/a)].
  /// For a > d (u = d/a < 1) as (2/π)(P/a) d [asinh(u)/(u E*) − χ/(√(1 + u²) + u)]: P itself
  /// overflows for a > 1e154, where ζ ≈ P d/a is still finite.
  template <class T>
  [[nodiscard]] T reference_approach(T a, T depth, T lateral_compliance) const noexcept {
    using std::sqrt, std::asinh;  // std's for double, Boost.Multiprecision's (by ADL) for the reference type
    if (!(a > 0)) return T(0);
    const T u = depth / a;
    if (!(u < T(1))) {
      const T ratio = T(1) / (sqrt(T(1) + T(1) / (u * u)) + T(1));  // u/(√(1 + u²) + u)
      return T(2) * force(a) / T(std::numbers::pi) *
             (asinh(u) / T(modulus_) - lateral_compliance * ratio);
    }
    const T asinh_over_u = u > T(0) ? T(asinh(u) / u) : T(1);
    const T bracket = asinh_over_u / T(modulus_) - lateral_compliance / (sqrt(T(1) + u * u) + u);
    return T(2 * force_coef_) * a / T(std::numbers::pi) * depth * bracket;
  }

 private:
  double modulus_, radius_, force_coef_, pressure_coef_;
};

}  // namespace elfric
