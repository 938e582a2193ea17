// SPDX-License-Identifier: MIT
// The C vector batch step's inner loop: one two-component engine type and one capacity, n strided
// contacts, no dispatch inside; the prefetch of history/step_batch.hpp (whose loop takes scalar ξ).
#pragma once
#include <cstddef>
#include <cstdint>

#include <elfric/history/step_batch.hpp>
#include <elfric/history/vector_tangential_law.hpp>

#include "batch_loop.hpp"
#include "state_block.hpp"

namespace elfric::capi {

/// The host's arrays, as batch_arrays.
struct vector_batch_arrays {
  unsigned char* states;
  std::size_t state_stride;
  host_array<const double> zeta, xi_x, xi_y;
  host_array<double> fx, fy;  ///< data may be null
};

/// One step of every contact; `stepped` counts the contacts done (all of them unless one throws,
/// whose index the message then names; the later contacts are not touched).
template <std::size_t N, class Engine>
void vector_step_batch_loop(const Engine& engine, std::size_t n, const vector_batch_arrays& a, std::uint64_t tag,
                            std::size_t& stepped) {
  using State = fixed_vector_state<N>;
  if (n == 0) return;  // the host's pointers may then be null: no view of them is formed
  double unwanted = 0;
  const strided<double> fx = optional_output(a.fx, unwanted), fy = optional_output(a.fy, unwanted);
  const strided<State> states(&payload_as<State>(a.states), static_cast<std::ptrdiff_t>(a.state_stride));
  const strided<const double> zeta = a.zeta.view(), xi_x = a.xi_x.view(), xi_y = a.xi_y.view();
  for (std::size_t i = 0; i < n; ++i) {
    detail::prefetch_ahead(states, i, n, batch_prefetch{});
    State& st = states[i];
    try {
      check_block_of<vector_block>(st, tag);
      engine.step(st, zeta[i], vec2{xi_x[i], xi_y[i]});
    } catch (...) {
      rethrow_at(i);
    }
    fx[i] = st.tangential_force.x;
    fy[i] = st.tangential_force.y;
    stepped = i + 1;
  }
}

}  // namespace elfric::capi
