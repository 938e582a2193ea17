// SPDX-License-Identifier: MIT
// The vector section's two-component contact paths: a 2D random walk at constant ζ, elliptic orbits with ζ varying a little, oblique impacts in turning directions (issue 17).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <string_view>
#include <vector>

#include <elfric/history/vec2.hpp>

#include "paths.hpp"

namespace elfric::bench {

/// One point of a two-component displacement-controlled path.
struct vector_sample {
  double zeta;
  vec2 xi;
};

enum class vector_path_kind { walk_2d, orbit, impact_2d };

constexpr std::string_view name(vector_path_kind k) noexcept {
  switch (k) {
    case vector_path_kind::walk_2d: return "walk-2d";
    case vector_path_kind::orbit: return "orbit";
    case vector_path_kind::impact_2d: return "impact-2d";
  }
  return "?";
}

namespace detail {

/// Each component is the scalar walk of paths.hpp (steps of 6% of slip0, a Brownian bridge,
/// so the lap closes): ξ_x alone is a path like the scalar section's walk.
inline std::vector<vector_sample> walk_2d(std::size_t length, path_scale s, std::mt19937_64& rng) {
  std::normal_distribution<double> step(0.0, 0.06 * s.slip0);
  std::vector<vec2> x(length);
  for (std::size_t i = 1; i < length; ++i) x[i] = x[i - 1] + vec2{step(rng), step(rng)};
  const vec2 drift = (1.0 / static_cast<double>(length - 1)) * x[length - 1];
  std::vector<vector_sample> out(length);
  for (std::size_t i = 0; i < length; ++i) out[i] = {s.zeta0, x[i] - static_cast<double>(i) * drift};
  return out;
}

/// Orbits of 64 steps: an ellipse of semi-axes A and qA (A in [0.3, 0.9] slip0, q in [0.3, 1],
/// q = 1 a circle) about ξ = 0, its axes turning once per lap so the slip direction keeps
/// moving over the memory; ζ = ζ0 (1 + 0.05 sin(2πt/T + φ)), a ±5% normal-load wobble. The
/// lap closes (the axes are back after a whole turn).
inline std::vector<vector_sample> orbit(std::size_t length, path_scale s, std::mt19937_64& rng) {
  const std::size_t period = std::min<std::size_t>(64, length / 2);
  std::uniform_real_distribution<double> size(0.3, 0.9), aspect(0.3, 1.0), phi(0.0, 2 * std::numbers::pi);
  const double a = size(rng) * s.slip0, q = aspect(rng), shift = phi(rng), tilt0 = phi(rng);
  std::vector<vector_sample> out(length);
  for (std::size_t i = 0; i < length; ++i) {
    const double w = 2 * std::numbers::pi * static_cast<double>(i % period) / static_cast<double>(period);
    const double tilt = tilt0 + 2 * std::numbers::pi * static_cast<double>(i) / static_cast<double>(length);
    const double u = a * std::cos(w), v = q * a * std::sin(w);
    out[i] = {s.zeta0 * (1 + 0.05 * std::sin(w + shift)),
              {u * std::cos(tilt) - v * std::sin(tilt), u * std::sin(tilt) + v * std::cos(tilt)}};
  }
  return out;
}

/// The scalar impact path of paths.hpp in two components: each impact of 128 steps has
/// ζ = ζp sin(πt/T) (separated at t = 0), ξ = ξb + fκζp (r1 sin(2πt/T) ê1 + r2 (t/T) ê2) + noise,
/// ê1, ê2 unit vectors at random angles: the swing and the drift of an impact in unrelated
/// directions. The stack grows while ζ rises and reverses, so 16 bands fill (the scalar impact
/// path fills them too) and the fixed stack merges. Laps need not close: t = 0 separates.
inline std::vector<vector_sample> impact_2d(std::size_t length, path_scale s, std::mt19937_64& rng) {
  const std::size_t period = std::min<std::size_t>(128, length / 2);
  std::uniform_real_distribution<double> peak(0.5, 1.5), ratio(-1.2, 1.2), angle(0.0, 2 * std::numbers::pi);
  std::normal_distribution<double> noise(0.0, 0.01);
  std::vector<vector_sample> out(length);
  vec2 base{}, swing{}, drift{};
  double zp = 0;
  for (std::size_t i = 0; i < length; ++i) {
    const std::size_t t = i % period;
    if (t == 0) {
      base += s.slip0 * zp * drift;
      zp = peak(rng);
      const double r1 = ratio(rng), r2 = ratio(rng), a1 = angle(rng), a2 = angle(rng);
      swing = {r1 * std::cos(a1), r1 * std::sin(a1)};
      drift = {r2 * std::cos(a2), r2 * std::sin(a2)};
    }
    const double phase = static_cast<double>(t) / static_cast<double>(period);
    const double zeta = s.zeta0 * zp * std::sin(std::numbers::pi * phase);
    const vec2 jitter{noise(rng), noise(rng)};
    const vec2 xi = base + s.slip0 * zp * (std::sin(2 * std::numbers::pi * phase) * swing + phase * drift + jitter);
    out[i] = {t == 0 ? 0.0 : zeta, xi};
  }
  return out;
}

}  // namespace detail

/// `variants` closed laps of `length` steps, seeded from (kind, variant index) apart from the
/// scalar kinds' seeds: fixed, reproducible.
struct vector_path_set {
  vector_path_kind kind;
  std::size_t length;
  std::vector<std::vector<vector_sample>> variants;
};

inline vector_path_set make_vector_paths(vector_path_kind kind, std::size_t length, std::size_t variants, path_scale s) {
  vector_path_set set{kind, length, {}};
  for (std::size_t v = 0; v < variants; ++v) {
    std::mt19937_64 rng(0x5eed0000ULL + 1000 * (10 + static_cast<std::uint64_t>(kind)) + v);
    switch (kind) {
      case vector_path_kind::walk_2d: set.variants.push_back(detail::walk_2d(length, s, rng)); break;
      case vector_path_kind::orbit: set.variants.push_back(detail::orbit(length, s, rng)); break;
      case vector_path_kind::impact_2d: set.variants.push_back(detail::impact_2d(length, s, rng)); break;
    }
  }
  return set;
}

}  // namespace elfric::bench
