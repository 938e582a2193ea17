// SPDX-License-Identifier: MIT
// The benchmark's contact paths: a tangential random walk, oblique impacts, fretting of growing amplitude (issue 7).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numbers>
#include <random>
#include <string_view>
#include <vector>

namespace elfric::bench {

/// One point of a displacement-controlled path: the approach ζ and the tangential displacement ξ.
struct sample {
  double zeta;
  double xi;
};

enum class path_kind { walk, impact, fretting, decaying_fretting };

constexpr std::string_view name(path_kind k) noexcept {
  switch (k) {
    case path_kind::walk: return "walk";
    case path_kind::impact: return "impact";
    case path_kind::fretting: return "fretting";
    case path_kind::decaying_fretting: return "decaying-fretting";
  }
  return "?";
}

/// ζ0 is the reference approach, slip0 = f·κ·ζ0 the tangential displacement at which a
/// monotone Cattaneo–Mindlin loading at ζ0 reaches gross slip (docs/closed_forms.md §7).
struct path_scale {
  double zeta0;
  double slip0;
};

/// Every path is a closed lap: its last point leads back to its first by an ordinary step,
/// so a benchmark can run it round and round (contacts start at different offsets).
/// The benchmark's impacts have noise 0.01 (in fκζp per step); tests/engine's merge study varies it.
inline constexpr double impact_noise = 0.01;

namespace detail {

inline std::vector<sample> walk(std::size_t length, path_scale s, std::mt19937_64& rng) {
  // Steps of 6% of slip0: a lap of 2048 steps wanders ~2.7 slip0, so it stalls in partial
  // slip, reverses at all scales and reaches gross slip now and then.
  std::normal_distribution<double> step(0.0, 0.06 * s.slip0);
  std::vector<double> x(length, 0.0);
  for (std::size_t i = 1; i < length; ++i) x[i] = x[i - 1] + step(rng);
  std::vector<sample> out(length);
  const double drift = x[length - 1] / static_cast<double>(length - 1);  // Brownian bridge: the lap closes
  for (std::size_t i = 0; i < length; ++i) out[i] = {s.zeta0, x[i] - drift * static_cast<double>(i)};
  return out;
}

inline std::vector<sample> impact(std::size_t length, path_scale s, std::mt19937_64& rng, double noise_level) {
  // Each impact: ζ = ζp sin(πt/T) (separated at t = 0), ξ = ξb + fκζp (r1 sin 2πt/T + r2 t/T) + noise:
  // oblique impacts from sticking to sliding, with reversals while the contact grows and shrinks.
  const std::size_t period = std::min<std::size_t>(128, length / 2);
  std::uniform_real_distribution<double> peak(0.5, 1.5), ratio(-1.2, 1.2);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<sample> out(length);
  double base = 0, zp = 0, r1 = 0, r2 = 0;
  for (std::size_t i = 0; i < length; ++i) {
    const std::size_t t = i % period;
    if (t == 0) {
      base += (r2)*s.slip0 * zp;
      zp = peak(rng), r1 = ratio(rng), r2 = ratio(rng);
    }
    const double phase = static_cast<double>(t) / static_cast<double>(period);
    const double zeta = s.zeta0 * zp * std::sin(std::numbers::pi * phase);
    const double xi = base + s.slip0 * zp * (r1 * std::sin(2 * std::numbers::pi * phase) + r2 * phase + noise_level * noise(rng));
    out[i] = {t == 0 ? 0.0 : zeta, xi};
  }
  return out;
}

/// Fretting: ξ = A_k sin(2πt/T) with A_k growing linearly (or decaying) from cycle to cycle,
/// ζ = ζ0 (1 + 0.1 sin(2πt/T + φ)): a ±10% normal-load oscillation, so that bands of every weight form.
inline std::vector<sample> fretting(std::size_t length, path_scale s, std::mt19937_64& rng, bool decaying) {
  const std::size_t period = std::min<std::size_t>(64, length / 2);
  const std::size_t cycles = length / period;
  std::uniform_real_distribution<double> top(1.0, 1.5), phi(0.0, 2 * std::numbers::pi);
  const double a_max = top(rng), shift = phi(rng), a_min = 0.02;
  std::vector<sample> out(length);
  for (std::size_t i = 0; i < length; ++i) {
    const std::size_t k = std::min(i / period, cycles - 1);
    const double growth = cycles > 1 ? static_cast<double>(k) / static_cast<double>(cycles - 1) : 1.0;
    const double amp = s.slip0 * (decaying ? a_max - (a_max - a_min) * growth : a_min + (a_max - a_min) * growth);
    const double w = 2 * std::numbers::pi * static_cast<double>(i % period) / static_cast<double>(period);
    out[i] = {s.zeta0 * (1 + 0.1 * std::sin(w + shift)), amp * std::sin(w)};
  }
  return out;
}

}  // namespace detail

/// `variants` closed laps of `length` steps, seeded from (kind, variant index): fixed, reproducible.
struct path_set {
  path_kind kind;
  std::size_t length;
  std::vector<std::vector<sample>> variants;
  double max_zeta;
};

inline path_set make_paths(path_kind kind, std::size_t length, std::size_t variants, path_scale s,
                           double noise_level = impact_noise) {
  path_set set{kind, length, {}, 0.0};
  for (std::size_t v = 0; v < variants; ++v) {
    std::mt19937_64 rng(0x5eed0000ULL + 1000 * static_cast<std::uint64_t>(kind) + v);
    switch (kind) {
      case path_kind::walk: set.variants.push_back(detail::walk(length, s, rng)); break;
      case path_kind::impact: set.variants.push_back(detail::impact(length, s, rng, noise_level)); break;
      case path_kind::fretting: set.variants.push_back(detail::fretting(length, s, rng, false)); break;
      case path_kind::decaying_fretting: set.variants.push_back(detail::fretting(length, s, rng, true)); break;
    }
    for (const sample& p : set.variants.back()) set.max_zeta = std::max(set.max_zeta, p.zeta);
  }
  return set;
}

}  // namespace elfric::bench
