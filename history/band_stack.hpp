// SPDX-License-Identifier: MIT
// The memory of a contact: a stack of bands (λ_j, w_j) of constant traction weight (docs/theory.md, "Piecewise-constant w is a stack").
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

namespace elfric {

/// Band j covers levels [level, next band's level) — the top band ends at the current λ —
/// with traction weight |weight| <= f. force_span = F(top of band) − F(level) and
/// force_below = Σ_{i<j} w_i force_span_i are cached so that F_x costs one law evaluation.
/// The top band's force_span is not kept (its top moves with λ). merge_error bounds the part
/// of |F_x − F_x,exact| that merging left in this band's springs (docs/history.md, "merging").
struct band {
  double level;
  double weight;
  double force_span;
  double force_below;
  double merge_error;
};

/// Fixed-capacity storage of N bands of type Band (`band`, or `vector_band` for two tangential
/// components): trivially copyable, no allocation; a host keeps one per contact in its own
/// arrays, restart files or MPI buffers. sizeof = sizeof(Band)·N + 8 bytes. The count comes
/// first: every step reads it, and a state puts it in its first cache line with the scalars
/// (contact_state.hpp), where at the end of the array it cost a line of its own.
template <class Band, std::size_t N>
class fixed_stack {
  static_assert(N >= 2, "a band stack needs room for at least two bands");

 public:
  static constexpr std::size_t max_size() noexcept { return N; }
  [[nodiscard]] std::size_t size() const noexcept { return size_; }
  [[nodiscard]] bool empty() const noexcept { return size_ == 0; }
  [[nodiscard]] bool full() const noexcept { return size_ == N; }
  Band& operator[](std::size_t i) noexcept { return bands_[i]; }
  const Band& operator[](std::size_t i) const noexcept { return bands_[i]; }
  Band& back() noexcept { return bands_[size_ - 1]; }
  const Band& back() const noexcept { return bands_[size_ - 1]; }
  void push_back(const Band& b) noexcept { bands_[size_++] = b; }
  void pop_back() noexcept { --size_; }
  void clear() noexcept { size_ = 0; }
  /// Removes band i + 1, shifting the bands above it down.
  void erase_above(std::size_t i) noexcept {
    for (std::size_t k = i + 1; k + 1 < size_; ++k) bands_[k] = bands_[k + 1];
    --size_;
  }

 private:
  std::uint64_t size_ = 0;
  std::array<Band, N> bands_{};
};

/// Unbounded storage for exact analysis of arbitrarily long paths (never merges).
template <class Band>
class dynamic_stack {
 public:
  static constexpr std::size_t max_size() noexcept { return std::numeric_limits<std::size_t>::max(); }
  [[nodiscard]] std::size_t size() const noexcept { return bands_.size(); }
  [[nodiscard]] bool empty() const noexcept { return bands_.empty(); }
  [[nodiscard]] bool full() const noexcept { return false; }
  Band& operator[](std::size_t i) noexcept { return bands_[i]; }
  const Band& operator[](std::size_t i) const noexcept { return bands_[i]; }
  Band& back() noexcept { return bands_.back(); }
  const Band& back() const noexcept { return bands_.back(); }
  /// Amortised: the vector keeps its capacity, so a warmed-up state does not allocate.
  void push_back(const Band& b) { bands_.push_back(b); }
  void pop_back() noexcept { bands_.pop_back(); }
  void clear() noexcept { bands_.clear(); }
  void erase_above(std::size_t i) noexcept { bands_.erase(bands_.begin() + static_cast<std::ptrdiff_t>(i) + 1); }

 private:
  std::vector<Band> bands_;
};

/// The scalar engine's storage: sizeof(fixed_bands<N>) = 40·N + 8 bytes.
template <std::size_t N>
using fixed_bands = fixed_stack<band, N>;
using dynamic_bands = dynamic_stack<band>;

}  // namespace elfric
