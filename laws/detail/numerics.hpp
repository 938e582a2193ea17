// SPDX-License-Identifier: MIT
// Small numerical kernels shared by the closed-form laws: stable series, power differences, Gauss pieces.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <type_traits>

#include <boost/math/quadrature/gauss.hpp>
#include <boost/math/special_functions/next.hpp>
#include <boost/math/tools/roots.hpp>

namespace elfric::detail {

/// sin θ − θ cos θ; for θ < 1 the alternating series Σ (−1)^{k+1} 2k θ^{2k+1}/(2k+1)!
/// (docs/closed_forms.md §2b), whose terms decrease from the first, so no digit is lost.
template <class T>
T sin_minus_theta_cos(T th) noexcept {
  using std::cos, std::sin;
  if (!(th < T(1))) return sin(th) - th * cos(th);
  const T t2 = th * th;
  T u = th * t2 / T(6);  // θ^{2k+1}/(2k+1)!, k = 1
  T sum = T(0);
  for (int k = 1; k < 80; ++k) {
    const T term = T(2 * k) * u;
    sum += (k % 2 == 1) ? term : T(-term);
    if (term <= std::numeric_limits<T>::epsilon() * sum / T(8)) break;
    u *= t2 / T((2 * k + 2) * (2 * k + 3));
  }
  return sum;
}

/// x − sin x; for x < 2 the series Σ (−1)^{k+1} x^{2k+1}/(2k+1)! (docs/closed_forms.md §2a: 2ψ − sin 2ψ).
template <class T>
T x_minus_sin(T x) noexcept {
  using std::sin;
  if (!(x < T(2))) return x - sin(x);
  const T x2 = x * x;
  T u = x * x2 / T(6);
  T sum = T(0);
  for (int k = 1; k < 80; ++k) {
    sum += (k % 2 == 1) ? u : T(-u);
    if (u <= std::numeric_limits<T>::epsilon() * sum / T(8)) break;
    u *= x2 / T((2 * k + 2) * (2 * k + 3));
  }
  return sum;
}

/// u/√(1 + u²) for u >= 0 without overflow of u².
template <class T>
T over_hypot_one(T u) noexcept {
  using std::sqrt;
  if (u > T(1)) return T(1) / sqrt(T(1) + T(1) / (u * u));
  return u / sqrt(T(1) + u * u);
}

/// s1^m − s2^m for s1 >= s2 >= 0 without cancellation: −s1^m expm1(m log1p(−(s1 − s2)/s1)).
template <class T>
T power_difference(T s1, T s2, T m) noexcept {
  using std::expm1, std::log1p, std::pow;
  if (!(s2 > T(0))) return pow(s1, m);
  return -pow(s1, m) * expm1(m * log1p(-(s1 - s2) / s1));
}

/// ∫_lo^hi f for f analytic on (origin, ∞) near [lo, hi], origin <= lo the nearest
/// singularity: pieces with (top − origin)/(bottom − origin) <= 4/3 and 10-point
/// Gauss–Legendre on each (Bernstein parameter >= 13: each piece exact to ~1e-22 of its
/// variation). The outer limits enter exactly, so a narrow [lo, hi] keeps its width and
/// the sum of positive terms loses no digit. If lo == origin (a √-type end), the last
/// piece below 1e-6 (hi − origin) is taken in w = √(t − origin).
template <class F>
double graded_gauss(F f, double lo, double hi, double origin = 0.0) noexcept {
  using rule = boost::math::quadrature::gauss<double, 10>;
  double sum = 0;
  double top = hi;
  while (top > lo) {
    double bottom = origin + 0.75 * (top - origin);
    if (lo == origin && bottom - origin < 1e-6 * (hi - origin)) {
      sum += rule::integrate([&](double w) { return 2 * w * f(origin + w * w); }, 0.0, std::sqrt(top - origin));
      break;
    }
    if (bottom < lo) bottom = lo;
    sum += rule::integrate(f, bottom, top);
    top = bottom;
  }
  return sum;
}

/// F(z₁) − F(z₂) for a law with F = 0 at z <= 0: the plain difference when F(z₂) <= F(z₁)/16
/// (at most 1/15 of a digit lost), else ∫ dF/dz by graded Gauss pieces (a sum of positive
/// terms with exact limits, so no cancellation).
template <class Law>
double force_difference_by_stiffness(const Law& law, double z1, double z2) noexcept {
  if (!(z2 > 0)) return law.force(z1);
  if (!(z1 > 0)) return -law.force(z2);
  if (z1 == z2) return 0.0;
  const double sign = z1 > z2 ? 1.0 : -1.0;
  const double hi = z1 > z2 ? z1 : z2, lo = z1 > z2 ? z2 : z1;
  const double f_hi = law.force(hi), f_lo = law.force(lo);
  if (f_lo <= f_hi / 16) return sign * (f_hi - f_lo);
  return sign * graded_gauss([&](double s) { return law.stiffness(s); }, lo, hi);
}

/// The neighbouring representable values of x (inside a bracket, so never inf).
template <class T>
T next_up(T x) noexcept {
  if constexpr (std::is_floating_point_v<T>) return std::nextafter(x, std::numeric_limits<T>::infinity());
  else return boost::math::float_next(x);
}
template <class T>
T next_down(T x) noexcept {
  if constexpr (std::is_floating_point_v<T>) return std::nextafter(x, -std::numeric_limits<T>::infinity());
  else return boost::math::float_prior(x);
}

/// From x, a few ulps from the root of an increasing f in [lo, hi], the first representable
/// value with f >= 0 (at most 8 steps either way), or the one before it if |f| is smaller
/// there. TOMS 748 stops on an interval of ~4 ulps, and where F rises steeply in relative
/// terms (F ∝ (a − b)^{3/2} just past a flat part at a = b) its midpoint misses the doubles
/// either side of the root; after the walk f changes sign between x and a neighbour.
template <class T, class F>
T snap_to_sign_change(F f, T x, T lo, T hi) noexcept {
  using std::abs;
  T fx = f(x);
  for (int k = 0; k < 8 && fx < T(0) && x < hi; ++k) {
    x = next_up(x);
    fx = f(x);
  }
  for (int k = 0; k < 8 && x > lo; ++k) {
    const T below = next_down(x), f_below = f(below);
    if (f_below < T(0)) return abs(f_below) < abs(fx) ? below : x;
    x = below;
    fx = f_below;
  }
  return x;
}

/// A root of f on [lo, hi] (f(lo) <= 0 <= f(hi)) by TOMS 748 to the full precision of T.
/// f is divided by max(|f(lo)|, |f(hi)|) first: the interpolation multiplies and divides
/// differences of f values, which overflow to inf/inf = NaN abscissae for |f| ~ 1e160 and
/// above (a force of 1e206 as the target) and underflow for |f| ~ 1e-160 and below.
template <class T, class F>
T bracketed_root(F f, T lo, T hi) noexcept {
  using std::abs;
  std::uintmax_t iters = 300;
  const T f_lo = f(lo), f_hi = f(hi);
  const T scale = abs(f_lo) > abs(f_hi) ? T(abs(f_lo)) : T(abs(f_hi));
  const bool scaled = scale > T(0) && scale <= std::numeric_limits<T>::max();
  const T unit = scaled ? scale : T(1);
  try {
    const auto r = boost::math::tools::toms748_solve([&](T x) { return T(f(x) / unit); }, lo, hi, T(f_lo / unit),
                                                     T(f_hi / unit),
                                                     boost::math::tools::eps_tolerance<T>(std::numeric_limits<T>::digits),
                                                     iters);
    return snap_to_sign_change<T>(f, (r.first + r.second) / T(2), lo, hi);
  } catch (...) {  // no sign change after rounding: the nearer end
    return abs(f_lo) < abs(f_hi) ? lo : hi;
  }
}

/// The root of an increasing f on (0, ∞), from a positive guess: a bracket [lo, 16 lo] is
/// found by factors of 16 (at most ~270 evaluations across the whole range of T), then
/// bracketed_root, which converges in a few steps on so narrow a bracket. A guess of 0, a
/// denormal or inf is replaced by 1. Returns +inf when f < 0 (or NaN) up to the largest T and
/// the smallest positive T tried when f > 0 down to it. Every loop has a limit: no underflow
/// of the bracket to 0 and no overflow to inf can stall it.
template <class T, class F>
T increasing_root(F f, T guess) noexcept {
  using lim = std::numeric_limits<T>;
  using std::abs, std::sqrt;  // unqualified below: the multiprecision overloads of the reference types too
  const T factor = 16;
  T lo = guess >= lim::min() && guess <= lim::max() ? guess : T(1), hi = lo;
  if (!(f(hi) >= 0)) {
    do {
      if (hi > lim::max() / factor) return lim::infinity();
      lo = hi;
      hi *= factor;
    } while (!(f(hi) >= 0));
  } else {
    while (f(lo) > 0) {
      if (lo < lim::denorm_min() * factor) return lo;
      hi = lo;
      lo /= factor;
    }
  }
  // An overflowing end (f = inf, or NaN from inf − inf) would derail the interpolation of
  // TOMS 748: geometric bisection first, until f(hi) is finite.
  for (int k = 0; k < 64 && !(abs(f(hi)) <= lim::max()); ++k) {
    const T mid = lo * sqrt(hi / lo);
    const T f_mid = f(mid);
    if (f_mid >= 0 || !(abs(f_mid) <= lim::max())) hi = mid; else lo = mid;
  }
  return bracketed_root<T>(f, lo, hi);
}

}  // namespace elfric::detail
