// SPDX-License-Identifier: MIT
// A tangential vector in the contact plane: the two-component form of ξ, u and F_t.
#pragma once
#include <cmath>
#include <limits>

namespace elfric {

struct vec2 {
  double x = 0, y = 0;

  constexpr vec2& operator+=(vec2 o) noexcept { x += o.x, y += o.y; return *this; }
  constexpr vec2& operator-=(vec2 o) noexcept { x -= o.x, y -= o.y; return *this; }
  constexpr vec2& operator*=(double s) noexcept { x *= s, y *= s; return *this; }
  friend constexpr vec2 operator+(vec2 a, vec2 b) noexcept { return {a.x + b.x, a.y + b.y}; }
  friend constexpr vec2 operator-(vec2 a, vec2 b) noexcept { return {a.x - b.x, a.y - b.y}; }
  friend constexpr vec2 operator-(vec2 a) noexcept { return {-a.x, -a.y}; }
  friend constexpr vec2 operator*(double s, vec2 a) noexcept { return {s * a.x, s * a.y}; }
  friend constexpr vec2 operator*(vec2 a, double s) noexcept { return {s * a.x, s * a.y}; }
  friend constexpr bool operator==(vec2, vec2) noexcept = default;
};

constexpr double dot(vec2 a, vec2 b) noexcept { return a.x * b.x + a.y * b.y; }
constexpr double cross(vec2 a, vec2 b) noexcept { return a.x * b.y - a.y * b.x; }
inline double norm(vec2 a) noexcept { return std::hypot(a.x, a.y); }

/// |a| as sqrt(x² + y²), inline: the fast engine's per-step norm (vector_tangential_law.hpp).
/// std::hypot is a library call with its own scaling and branches: 29 % of that step's
/// instructions and 72 % of its mispredicted branches (callgrind, docs/vector.md "Cost").
/// Where neither square over- or underflows, s = x² + y² >= 2⁻⁹⁶⁸ and finite, the result is
/// within about an ulp of |a| (three roundings before the root's own), and it is exactly |x|
/// when y = 0 (|y| when x = 0), as hypot's: in binary round-to-nearest sqrt(x ⊗ x) = |x|.
/// So along an axis the two agree to the bit; elsewhere they may differ in the last bits.
/// Outside that range (and for 0, inf, NaN): hypot.
[[gnu::always_inline]] inline double fast_norm(vec2 a) noexcept {
  const double s = a.x * a.x + a.y * a.y;
  if (s >= 0x1p-968 && s <= std::numeric_limits<double>::max()) [[likely]] return std::sqrt(s);
  return std::hypot(a.x, a.y);
}

}  // namespace elfric
