// SPDX-License-Identifier: MIT
// The two-component memory of a contact: a stack of bands (λ_j, w_j ∈ R², |w_j| <= f), the vector form of band_stack.hpp.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include <elfric/history/vec2.hpp>

namespace elfric {

/// Band j covers levels [level, next band's level) — the top band ends at the current λ —
/// with vector traction weight |weight| <= f, so F = Σ_j w_j [F_z(top of band) − F_z(level)].
/// force_span and force_below are cached as in the scalar `band`, so that F costs no law
/// evaluation; the top band's force_span is not kept (its top moves with λ).
struct vector_band {
  double level;
  vec2 weight;
  double force_span;
  vec2 force_below;
};

/// Fixed-capacity storage: trivially copyable, no allocation; a host keeps one per contact
/// in its own arrays, restart files or MPI buffers. sizeof = 48·N + 8 bytes.
template <std::size_t N>
class fixed_vector_bands {
  static_assert(N >= 2, "a band stack needs room for at least two bands");

 public:
  static constexpr std::size_t max_size() noexcept { return N; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] bool full() const noexcept { return size_ == N; }
  vector_band& operator[](std::size_t i) noexcept { return bands_[i]; }
  const vector_band& operator[](std::size_t i) const noexcept { return bands_[i]; }
  vector_band& back() noexcept { return bands_[size_ - 1]; }
  const vector_band& back() const noexcept { return bands_[size_ - 1]; }
  void push_back(const vector_band& b) noexcept { bands_[size_++] = b; }
  void pop_back() noexcept { --size_; }
  void clear() noexcept { size_ = 0; }
  /// Removes band i + 1, shifting the bands above it down.
  void erase_above(std::size_t i) noexcept {
    for (std::size_t k = i + 1; k + 1 < size_; ++k) bands_[k] = bands_[k + 1];
    --size_;
  }

 private:
  std::array<vector_band, N> bands_{};
  std::uint64_t size_ = 0;
};

/// Unbounded storage for exact analysis of arbitrarily long paths (never merges).
class dynamic_vector_bands {
 public:
  static constexpr std::size_t max_size() noexcept { return std::numeric_limits<std::size_t>::max(); }
  [[nodiscard]] std::size_t size() const noexcept { return bands_.size(); }
  [[nodiscard]] bool empty() const noexcept { return bands_.empty(); }
  [[nodiscard]] bool full() const noexcept { return false; }
  vector_band& operator[](std::size_t i) noexcept { return bands_[i]; }
  const vector_band& operator[](std::size_t i) const noexcept { return bands_[i]; }
  vector_band& back() noexcept { return bands_.back(); }
  const vector_band& back() const noexcept { return bands_.back(); }
  /// Amortised: the vector keeps its capacity, so a warmed-up state does not allocate.
  void push_back(const vector_band& b) { bands_.push_back(b); }
  void pop_back() noexcept { bands_.pop_back(); }
  void clear() noexcept { bands_.clear(); }
  void erase_above(std::size_t i) noexcept { bands_.erase(bands_.begin() + static_cast<std::ptrdiff_t>(i) + 1); }

 private:
  std::vector<vector_band> bands_;
};

/// Caller-owned state of one contact with two tangential components. A new state is
/// virgin: λ = 0, ξ = 0, no memory. The fields mirror the scalar contact_state (no merge
/// error bound: the scalar bound's argument does not carry over to rotating slip).
template <class Storage>
struct vector_contact_state {
  double lambda = 0;          ///< ζ
  vec2 xi{};                  ///< rigid tangential displacement
  vec2 tangential_force{};    ///< F, cached after each step
  double dissipation = 0;     ///< cumulative frictional dissipation (docs/vector.md, "the fast engine")
  double top_width = 0;       ///< λ − (top band's level), kept exactly, as in the scalar state
  double top_span = 0;        ///< F_z(λ) − F_z(top band's level)
  Storage bands{};
};

template <std::size_t N = 16>
using fixed_vector_state = vector_contact_state<fixed_vector_bands<N>>;
using dynamic_vector_state = vector_contact_state<dynamic_vector_bands>;

}  // namespace elfric
