// SPDX-License-Identifier: MIT
// Plane-strain flat punch with rounded corners, per unit length (Ciavarella, Hills & Monno 1998, Proc. IMechE C 212:319; docs/closed_forms.md §2a).
#pragma once
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string_view>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <elfric/laws/detail/numerics.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Profile h(x) = 0 for |x| <= b, (|x| − b)²/(2R) beyond; λ = the contact half-width a > b.
/// With ψ = arccos(b/a) = atan2(√((a − b)(a + b)), b), φ0 = π/2 − ψ, x = a sin φ:
///   P(a)  = (E*a²/(4R))(2ψ − sin 2ψ),   dP/da = E* a ψ/R,
///   p(φ)  = (E*a/(2πR)){2ψ cos φ + (sin φ − sin φ0) ln|cos((φ+φ0)/2)/sin((φ−φ0)/2)|
///                              + (sin φ + sin φ0) ln|sin((φ+φ0)/2)/cos((φ−φ0)/2)|}.
/// For 2ψ < 2 P uses the series of x − sin x; the logs are written as log1p of exact
/// differences (bounded p → 0 at |x| = a, 0·ln → 0 at |x| = b). For ψ < 0.1 the factored
/// form cancels (terms O(ψ), p O(ψ³)) and p is the exact single integral
/// p = (1/π)∫_{max(|x|,b)}^{a} P'(t)/√(t² − x²) dt instead. For a <= b there is no load
/// (P = 0, no contact reported). No finite approach (see with_reference_depth).
/// b = 0 is the cylinder; R → 0 at fixed P the flat punch P/(π√(b² − x²)).
class rounded_punch_2d_law {
 public:
  static constexpr law_dimension dimension = law_dimension::plane_2d;
  static constexpr bool has_finite_approach = false;

  rounded_punch_2d_law(double effective_modulus, double flat_half_width, double corner_radius)
      : modulus_(detail::require_positive("rounded-punch-2d", "effective modulus E*", effective_modulus)),
        b_(detail::require_nonnegative("rounded-punch-2d", "flat half-width b", flat_half_width)),
        r_(detail::require_positive("rounded-punch-2d", "corner radius R", corner_radius)) {}

  [[nodiscard]] static constexpr std::string_view name() noexcept { return "rounded-punch-2d"; }
  [[nodiscard]] double effective_modulus() const noexcept { return modulus_; }
  [[nodiscard]] double flat_half_width() const noexcept { return b_; }
  [[nodiscard]] double corner_radius() const noexcept { return r_; }
  [[nodiscard]] double initial_half_width() const noexcept { return b_; }

  template <class T>
  [[nodiscard]] T force(T a) const noexcept {
    return a > T(b_) ? force_at(a, T(a - T(b_))) : T(0);
  }
  template <class T>
  [[nodiscard]] T stiffness(T a) const noexcept {
    return a > T(b_) ? stiffness_at(a, T(a - T(b_))) : T(0);
  }
  template <class T>
  [[nodiscard]] T contact_radius(T a) const noexcept {
    return a > T(b_) ? a : T(0);
  }
  /// P and dP/da at a = b + t from the excess t itself, so that t below ulp(b) keeps its digits
  /// (with_reference_depth solves for t: its smallest approaches have a − b < ulp(b)).
  template <class T>
  [[nodiscard]] T force_of_excess(T t) const noexcept {
    return t > T(0) ? force_at(T(T(b_) + t), t) : T(0);
  }
  template <class T>
  [[nodiscard]] T stiffness_of_excess(T t) const noexcept {
    return t > T(0) ? stiffness_at(T(T(b_) + t), t) : T(0);
  }
  [[nodiscard]] double pressure(double x, double a) const noexcept {
    x = std::abs(x);
    if (!(a > b_) || !(x < a)) return 0.0;
    if (b_ == 0) return modulus_ / (2 * r_) * std::sqrt((a - x) * (a + x));
    const double s_b = std::sqrt((a - b_) * (a + b_));
    const double ps = std::atan2(s_b, b_);
    if (ps < 0.1) return increment_integral(x, a);
    const double c = std::sqrt((a - x) * (a + x));  // a cos φ
    const double phi = std::atan2(x, c), phi0 = std::atan2(b_, s_b);
    const double delta = std::atan2(c, x);  // π/2 − φ
    // φ − φ0 from sin(φ − φ0) = (x² − b²)/(x s_b + b c), cos(φ − φ0) = (c s_b + x b)/a².
    const double dphi = std::atan2((x - b_) * (x + b_) * (a * a) / (x * s_b + b_ * c), c * s_b + x * b_);
    const double half_a = 0.5 * (phi + phi0), half_b = 0.5 * dphi;
    const double k = std::numbers::pi / 4 + 0.5 * phi0;
    const double sd = std::sin(0.5 * delta);
    // cos A − sin B = 2 sin(π/4 + φ0/2) sin(δ/2),  sin A − cos B = −2 cos(π/4 + φ0/2) sin(δ/2)
    double l1 = 0.0;
    if (x > b_)
      l1 = std::log1p(2 * std::sin(k) * sd / std::sin(half_b));
    else if (x < b_)
      l1 = std::log(std::cos(half_a) / std::abs(std::sin(half_b)));
    const double l2 = std::log1p(-2 * std::cos(k) * sd / std::cos(half_b));
    const double bracket = 2 * ps * c / a + (x - b_) / a * l1 + (x + b_) / a * l2;
    return std::max(0.0, modulus_ * a / (2 * std::numbers::pi * r_) * bracket);
  }
  /// Inside the smaller contact: (1/π)∫_{a₂}^{a₁} P'(t)/√(t² − x²) dt, no cancellation.
  [[nodiscard]] double pressure_difference(double x, double a1, double a2) const noexcept {
    x = std::abs(x);
    if (!(a1 > a2) || !(a2 > b_) || !(x < a2)) return pressure(x, a1) - pressure(x, a2);
    return increment_difference(x, a2, a1);
  }
  /// P(a₁) − P(a₂): the plain difference when P(a₂) <= P(a₁)/16, else ∫P' dt by graded
  /// Gauss pieces in t towards the branch point t = b (exact limits: no cancellation).
  [[nodiscard]] double force_difference(double a1, double a2) const noexcept {
    if (!(a2 > b_)) return force(a1);
    if (!(a1 > b_)) return -force(a2);
    if (a1 == a2) return 0.0;
    const double sign = a1 > a2 ? 1.0 : -1.0;
    const double hi = std::max(a1, a2), lo = std::min(a1, a2);
    const double p_hi = force(hi), p_lo = force(lo);
    if (p_lo <= p_hi / 16) return sign * (p_hi - p_lo);
    if (b_ == 0) return sign * (std::numbers::pi * modulus_ / (4 * r_)) * ((hi - lo) * (hi + lo));
    // in the excess u = a − b (exact limits for a <= 2b), graded towards the branch point
    // u = 0 of ψ: nodes placed in a itself carry ulp(a) errors that ψ ~ √u amplifies by
    // a/(2u) (measured 6e-14 at a = 1.001b), nodes in u do not
    auto k = [&](double u) { return modulus_ / r_ * (b_ + u) * std::atan2(std::sqrt(u * (2 * b_ + u)), b_); };
    const double sum = detail::graded_gauss(k, lo - b_, hi - b_, 0.0);
    return sign * sum;
  }
  /// a(P): P(t) = P in t = a − b; P(a) <= the cylinder's πE*a²/(4R) gives the lower end.
  [[nodiscard]] double approach(double force) const noexcept {
    if (!(force > 0)) return std::isnan(force) ? force : 0.0;
    if (std::isinf(force)) return force;
    const double a_cyl = std::sqrt(4 * force * r_ / (std::numbers::pi * modulus_));
    if (b_ == 0) return a_cyl;
    auto f = [&](double t) { return this->force(b_ + t) - force; };
    return b_ + detail::increasing_root<double>(f, std::max(0.0, a_cyl - b_));
  }

 private:
  /// ψ = arccos(b/a) from the excess t = a − b: atan2(√(t(2b + t)), b).
  template <class T>
  T psi_of_excess(T t) const noexcept {
    using std::atan2, std::sqrt;
    return atan2(sqrt(t * (T(2 * b_) + t)), T(b_));
  }
  /// P and dP/da at a = b + t, t > 0 given with its own digits.
  template <class T>
  T force_at(T a, T t) const noexcept {
    return T(modulus_ / (4 * r_)) * (a * a) * detail::x_minus_sin(T(2) * psi_of_excess(t));
  }
  template <class T>
  T stiffness_at(T a, T t) const noexcept {
    return T(modulus_ / r_) * a * psi_of_excess(t);
  }
  /// p = (1/π)∫_{max(x,b)}^{a} P'(t)/√(t² − x²) dt, P' = E* t ψ(t)/R: for x < b in
  /// t = b + w² (ψ ~ √(t − b) becomes smooth), for x >= b in t = x + w². The other factor
  /// (1/√(t − x), resp. √(t − b) in ψ) keeps a corner of width √δ in w, δ = |b − x|:
  /// w = √δ sinh u makes the integrand analytic in u. Adaptive GK 21, see unit_integrate.
  double increment_integral(double x, double a) const noexcept {
    const double c = modulus_ / (std::numbers::pi * r_);
    const double delta = std::abs(b_ - x), sd = std::sqrt(delta);
    if (x < b_) {
      auto f = [&](double u) {
        const double w = sd * std::sinh(u), w2 = w * w, t = b_ + w2;  // dw = √(δ + w²) du
        const double ps = std::atan2(w * std::sqrt(2 * b_ + w2), b_);
        return 2 * w * t * ps / std::sqrt(b_ + x + w2);
      };
      return c * unit_integrate(f, std::asinh(std::sqrt(a - b_) / sd));
    }
    if (delta == 0) {
      auto f = [&](double w) {
        const double w2 = w * w, t = x + w2;
        return 2 * t * std::atan2(w * std::sqrt(t + b_), b_) / std::sqrt(2 * x + w2);
      };
      return c * unit_integrate(f, std::sqrt(a - x));
    }
    auto f = [&](double u) {
      const double w = sd * std::sinh(u), w2 = w * w, t = x + w2, root = sd * std::cosh(u);  // √(δ + w²)
      const double ps = std::atan2(root * std::sqrt(t + b_), b_);
      return 2 * t * ps / std::sqrt(2 * x + w2) * root;
    };
    return c * unit_integrate(f, std::asinh(std::sqrt(a - x) / sd));
  }
  /// (1/π)∫_{a₂}^{a₁} P'(t)/√(t² − x²) dt (x < a₂) in t itself, graded towards max(x, b).
  double increment_difference(double x, double a2, double a1) const noexcept {
    auto f = [&](double t) { return stiffness(t) / std::sqrt((t - x) * (t + x)); };
    return detail::graded_gauss(f, a2, a1, std::max(x, b_)) / std::numbers::pi;
  }

  /// ∫_0^top f by adaptive GK 21 on [0, 1] (u = top·v): Boost 1.74 compares the [−1, 1]
  /// error estimate, unscaled, with tol × the scaled integral, so on a short range the
  /// effective tolerance shrinks with the range and the depth is always exhausted (4e4
  /// evaluations at a = 1.001b instead of 21–105, measured). 1e-13 bounds |K21 − G10|,
  /// i.e. the G10 error; the K21 value returned is far more accurate on these analytic
  /// integrands (same values as at 1e-15 to <= 1e-15, measured).
  template <class F>
  static double unit_integrate(F f, double top) noexcept {
    using gk = boost::math::quadrature::gauss_kronrod<double, 21>;
    return top * gk::integrate([&](double v) { return f(top * v); }, 0.0, 1.0, 10, 1e-13);
  }
  double modulus_, b_, r_;
};

}  // namespace elfric
