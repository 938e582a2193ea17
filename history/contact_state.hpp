// SPDX-License-Identifier: MIT
// The per-contact state of the tangential law: where the contact is, what it remembers, what merging has cost.
#pragma once
#include <cstddef>

#include <elfric/history/band_stack.hpp>

namespace elfric {

/// What a step did.
enum class step_regime {
  stuck,         ///< no point slipped (the paper's "no overlap" of a new increment)
  partial_slip,  ///< a slip front moved into the memory
  gross_slip,    ///< the whole contact slid (displacement control only)
  separated,     ///< λ <= 0: no contact, memory cleared
};

struct step_result {
  step_regime regime;
  double sliding;  ///< rigid sliding of the whole contact in this step (ξ units), gross slip only
};

/// Caller-owned state of one contact. Storage is fixed_bands<N> (trivially copyable) or
/// dynamic_bands (exact for any path length). A new state is virgin: λ = 0, ξ = 0, no memory.
/// Layout: what every step reads or writes comes first, 7 doubles and then the storage, so
/// that with fixed storage the band count completes the first cache line and the bands
/// start at the second; the dissipation, touched only when it is tracked, comes last.
/// (Changing the order changes the bytes a host stores: capi/elfric.h's layout versions.)
template <class Storage>
struct contact_state {
  double lambda = 0;           ///< the law's load parameter: ζ, or the half-width for 2D laws
  double xi = 0;               ///< rigid tangential displacement (laws with a finite approach)
  double tangential_force = 0; ///< F_x (per unit length for 2D laws), cached after each step
  double error_bound = 0;      ///< bound on the present |F_x − F_x,exact| from merging (<= 2 f F_z)
  /// λ − (top band's level), kept exactly: a slip front ξ/(fκ) below λ is resolved to
  /// its own precision, not to an ulp of λ (micro-slip, Mindlin's small-amplitude limit).
  double top_width = 0;
  double top_span = 0;  ///< F(λ) − F(top band's level): F_x needs no law evaluation
  /// Bound on any spring's |u − u_exact| from the merges since the memory was last wiped
  /// (ξ units): a spring overwritten by more than this is exact again.
  double slip_error = 0;
  Storage bands{};
  double dissipation = 0;      ///< cumulative frictional dissipation (when tracked)
};

/// The byte layout of contact_state (and fixed_stack) that hosts store: bumped whenever the
/// order or the set of fields changes, so that stored states of another layout are refused
/// (capi/elfric.h's ELFRIC_STATE_LAYOUT_VERSION, elfric-lammps's restart files). 3: issue 15's order.
inline constexpr int state_layout_version = 3;
// The layout the comment above promises, checked: 7 doubles, then the band count (the stack's
// first member), so that both lie in the state's first 64 bytes.
static_assert(offsetof(contact_state<fixed_bands<16>>, bands) == 7 * sizeof(double) &&
                  sizeof(contact_state<fixed_bands<16>>) == 40 * 16 + 72,
              "contact_state's layout changed: bump state_layout_version (and the C API's macro)");

template <std::size_t N = 16>
using fixed_state = contact_state<fixed_bands<N>>;
using dynamic_state = contact_state<dynamic_bands>;

}  // namespace elfric
