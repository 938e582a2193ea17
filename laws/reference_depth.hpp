// A 2D half-plane law made displacement-controlled by a reference depth d (closed_forms.md §3b, generalised from Hertz to any symmetric profile).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string_view>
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
/// (dP/da) da/(π√(a² − x²)) (the homogeneous solution; closed_forms.md §3a), and integrating
/// the Flamant strain ε_zz of that pressure along the axis from 0 to d gives
///   dζ/dP = δ₁(a) = (1/π)[2 asinh(d/a)/E* − (1/E* + χ) d/√(a² + d²)],
/// so ζ(a) = ∫_{a₀}^{a} P'(t) δ₁(t) dt (a₀: the half-width at first load) and dF/dζ = 1/δ₁(a).
/// For the cylinder this reproduces closed_forms.md §3b exactly (cylinder_law::reference_approach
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
    if constexpr (requires { law_.reference_approach(a, T(d_), T(chi_)); }) {
      return law_.reference_approach(a, T(d_), T(chi_));
    } else {
      std::vector<double> nodes{static_cast<double>(a0)};
      if constexpr (requires { law_.profile().breakpoints(); })
        for (double x : law_.profile().breakpoints())
          if (x > nodes.front() && T(x) < a) nodes.push_back(x);
      std::sort(nodes.begin(), nodes.end());
      T sum = T(0);
      for (std::size_t k = 0; k < nodes.size(); ++k) {
        const T left = T(nodes[k]);
        const T right = k + 1 < nodes.size() ? T(nodes[k + 1]) : a;
        const double gap = k > 0 ? nodes[k] - nodes[k - 1] : nodes[k];  // to the previous singularity
        sum += piece(left, right, gap);
      }
      return sum;
    }
  }
  /// a(ζ), the root of ζ(a) = ζ.
  template <class T>
  [[nodiscard]] T contact_radius(T zeta) const noexcept {
    if (!(zeta > 0)) return T(0);
    const T a0 = T(law_.initial_half_width());
    T hi = a0 > 0 ? T(2) * a0 : T(d_);
    auto f = [&](T a) { return T(approach_at_half_width(a) - zeta); };
    while (f(hi) < 0 && hi < T(1e300)) hi *= 2;
    return detail::bracketed_root<T>(f, a0, hi);
  }
  template <class T>
  [[nodiscard]] T force(T zeta) const noexcept {
    if (!(zeta > 0)) return T(0);
    return law_.template force<T>(contact_radius(zeta));
  }
  /// dF/dζ = 1/δ₁(a) = π/[2 asinh(d/a)/E* − (1/E* + χ) d/√(a² + d²)].
  template <class T>
  [[nodiscard]] T stiffness(T zeta) const noexcept {
    if (!(zeta > 0)) return T(0);
    return T(1) / flat_compliance(contact_radius(zeta));
  }
  [[nodiscard]] double pressure(double x, double zeta) const noexcept {
    return zeta > 0 ? law_.pressure(x, contact_radius(zeta)) : 0.0;
  }
  [[nodiscard]] double pressure_difference(double x, double z1, double z2) const noexcept {
    return elfric::pressure_difference(law_, x, contact_radius(z1), contact_radius(z2));
  }
  /// ∫_{ζ₂}^{ζ₁} dF/dζ by graded Gauss pieces (positive terms), or the plain difference when
  /// F(ζ₂) <= F(ζ₁)/16.
  [[nodiscard]] double force_difference(double z1, double z2) const noexcept {
    if (!(z2 > 0)) return force(z1);
    if (!(z1 > 0)) return -force(z2);
    if (z1 == z2) return 0.0;
    const double sign = z1 > z2 ? 1.0 : -1.0;
    const double hi = std::max(z1, z2), lo = std::min(z1, z2);
    const double f_hi = force(hi), f_lo = force(lo);
    if (f_lo <= f_hi / 16) return sign * (f_hi - f_lo);
    return sign * detail::graded_gauss([&](double s) { return stiffness(s); }, lo, hi);
  }
  [[nodiscard]] double approach(double force) const noexcept {
    if (!(force > 0)) return std::isnan(force) ? force : 0.0;
    return approach_at_half_width(elfric::approach(law_, force));
  }

  /// δ₁(a) = dζ/dP.
  template <class T>
  [[nodiscard]] T flat_compliance(T a) const noexcept {
    using std::log, std::sqrt;
    const T u = T(d_) / a;
    const T root = sqrt(T(1) + u * u);
    return (T(2) * log(u + root) * T(inv_e_) - T(inv_e_ + chi_) * (u / root)) / T(std::numbers::pi);
  }

 private:
  /// ∫_left^right P'(t) δ₁(t) dt with t = left + w²: geometric pieces towards w = 0 when
  /// left = 0 (where δ₁ ~ ln t), else equal pieces no longer than half the distance (in w)
  /// to the nearest singularity of the integrand; 10-point Gauss–Legendre on each.
  template <class T>
  T piece(T left, T right, double gap) const noexcept {
    using std::sqrt;
    const T w_max = sqrt(right - left);
    auto f = [&](T w) {
      const T t = left + w * w;
      return T(2) * w * law_.template stiffness<T>(t) * flat_compliance(t);
    };
    using rule = boost::math::quadrature::gauss<T, 10>;
    T sum = T(0);
    if (!(left > 0)) {
      T top = w_max;
      for (int j = 0; j < 24; ++j) {
        sum += rule::integrate(f, top / T(2), top);
        top /= T(2);
      }
      return sum + rule::integrate(f, T(0), top);
    }
    const double scale = std::min(gap > 0 ? gap : static_cast<double>(left), d_);
    const double reach = 0.5 * std::sqrt(std::min(static_cast<double>(left), scale));
    const int m = std::max(1, static_cast<int>(std::ceil(static_cast<double>(w_max) / reach)));
    for (int j = 0; j < m; ++j)
      sum += rule::integrate(f, w_max * T(j) / T(m), w_max * T(j + 1) / T(m));
    return sum;
  }

  Law2D law_;
  double d_, chi_;
  double inv_e_{};
};

}  // namespace elfric
