// SPDX-License-Identifier: MIT
// The two-component memory of a contact: a stack of bands (λ_j, w_j ∈ R², |w_j| <= f), the vector form of band_stack.hpp.
#pragma once
#include <cstddef>

#include <elfric/history/band_stack.hpp>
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

/// The storage of band_stack.hpp with vector bands: fixed_vector_bands<N> is trivially
/// copyable (sizeof = 48·N + 8 bytes, merging its cheapest pair when full), dynamic_vector_bands
/// exact for any path length (never merges).
template <std::size_t N>
using fixed_vector_bands = fixed_stack<vector_band, N>;
using dynamic_vector_bands = dynamic_stack<vector_band>;

/// Caller-owned state of one contact with two tangential components. A new state is
/// virgin: λ = 0, ξ = 0, no memory. The fields mirror the scalar contact_state (no merge
/// error bound: the scalar bound's argument does not carry over to rotating slip). Laid out
/// as the scalar state: 7 doubles, the storage (its count completes the first cache line),
/// the dissipation last.
template <class Storage>
struct vector_contact_state {
  double lambda = 0;          ///< ζ
  vec2 xi{};                  ///< rigid tangential displacement
  vec2 tangential_force{};    ///< F, cached after each step
  double top_width = 0;       ///< λ − (top band's level), kept exactly, as in the scalar state
  double top_span = 0;        ///< F_z(λ) − F_z(top band's level)
  Storage bands{};
  double dissipation = 0;     ///< cumulative frictional dissipation (docs/vector.md, "the fast engine")
};

/// The byte layout of vector_contact_state, versioned as state_layout_version (contact_state.hpp).
inline constexpr int vector_state_layout_version = 2;
static_assert(offsetof(vector_contact_state<fixed_vector_bands<16>>, bands) == 7 * sizeof(double) &&
                  sizeof(vector_contact_state<fixed_vector_bands<16>>) == 48 * 16 + 72,
              "vector_contact_state's layout changed: bump vector_state_layout_version (and the C API's macro)");

template <std::size_t N = 16>
using fixed_vector_state = vector_contact_state<fixed_vector_bands<N>>;
using dynamic_vector_state = vector_contact_state<dynamic_vector_bands>;

}  // namespace elfric
