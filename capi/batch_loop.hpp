// SPDX-License-Identifier: MIT
// The C batch step's inner loop: one engine type and one capacity, n strided contacts, no dispatch inside.
// Displacement control runs history/step_batch.hpp's prefetching loop over the blocks' payloads.
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include <elfric/history/step_batch.hpp>
#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/errors.hpp>

#include "elfric.h"
#include "state_block.hpp"

namespace elfric::capi {

/// Displacement-control inputs: NaN or ∞ would poison the memory silently (the engine does not check).
inline void require_step_inputs(double zeta, double xi) {
  if (!std::isfinite(zeta)) throw invalid_parameter("step", "zeta", zeta, "finite");
  if (!std::isfinite(xi)) throw invalid_parameter("step", "xi", xi, "finite");
}

/// One of the host's arrays of doubles: the first element and the stride in bytes (0 = packed).
template <class T>
struct host_array {
  T* data;
  std::size_t stride;
  [[nodiscard]] strided<T> view() const noexcept {
    return {data, static_cast<std::ptrdiff_t>(stride ? stride : sizeof(double))};
  }
};
/// An optional output; when the host passes NULL every contact writes the one double `unwanted`.
inline strided<double> optional_output(host_array<double> out, double& unwanted) noexcept {
  return out.data ? out.view() : strided<double>(&unwanted, 0);
}

/// The host's arrays (the states' stride is never 0 here: the caller resolves it to the block size).
struct batch_arrays {
  unsigned char* states;
  std::size_t state_stride;
  host_array<const double> u, v;
  host_array<double> fx;  ///< data may be null
};

/// The same exception type, its message prefixed with the contact's index.
[[noreturn]] inline void rethrow_at(std::size_t i) {
  const auto at = [i](const std::exception& e) { return fmt::format("contact {}: {}", i, e.what()); };
  try {
    throw;
  } catch (const bad_state& e) {
    throw bad_state(at(e));
  } catch (const model_error& e) {
    throw model_error(at(e));
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(at(e));
  }
}

/// The header of a payload's block (the 24 bytes before it): of kind K, this engine and contact 0's capacity.
template <const block_kind& K = scalar_block, class State>
void check_block_of(const State& st, std::uint64_t tag) {
  constexpr std::size_t N = decltype(st.bands)::max_size();
  const state_header h = checked_header(reinterpret_cast<const unsigned char*>(&st) - sizeof(state_header), tag, K);
  if (h.capacity != N) throw bad_state(fmt::format("state: capacity {}, but contact 0 has {}", h.capacity, N));
  check_payload_size<State>(h);
}

/// The engine as step_batch sees it: each step checks its block's header and the inputs first,
/// and counts the contacts done, so a refusal names its contact and leaves the later ones unstepped.
template <std::size_t N, class Engine>
struct checked_engine {
  const Engine& engine;
  std::uint64_t tag;
  std::size_t& stepped;

  step_result step(fixed_state<N>& st, double zeta, double xi) const {
    check_block_of(st, tag);
    require_step_inputs(zeta, xi);
    const step_result r = engine.step(st, zeta, xi);
    ++stepped;
    return r;
  }
  [[nodiscard]] double normal_force(const fixed_state<N>& st) const noexcept { return engine.normal_force(st); }
};

/// One step of every contact; `stepped` counts the contacts done (all of them unless one throws).
/// perf: g++ keeps advance() and the dissipation moments out of line in this library of 14 laws ×
/// 5 capacities, where a host's single C++ loop inlines them (docs/c_api.md).
template <std::size_t N, class Engine>
void step_batch_loop(const Engine& engine, [[maybe_unused]] elfric_control control, std::size_t n, const batch_arrays& a,
                     std::uint64_t tag, std::size_t& stepped) {
  using Law = std::decay_t<decltype(engine.law())>;
  if (n == 0) return;  // the host's pointers may then be null: no view of them is formed
  double unwanted = 0;
  const strided<double> fx = optional_output(a.fx, unwanted);
  const strided<fixed_state<N>> states(&payload<N>(a.states), static_cast<std::ptrdiff_t>(a.state_stride));
  const strided<const double> u = a.u.view(), v = a.v.view();
  if constexpr (Law::has_finite_approach) {
    if (control != ELFRIC_FORCE) {
      try {
        step_batch(checked_engine<N, Engine>{engine, tag, stepped}, n, states, u, v, batch_outputs{fx});
      } catch (...) {
        rethrow_at(stepped);
      }
      return;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    try {
      check_block_of(states[i], tag);
      engine.step_force(states[i], u[i], v[i]);
      fx[i] = states[i].tangential_force;
    } catch (...) {
      rethrow_at(i);
    }
    stepped = i + 1;
  }
}

}  // namespace elfric::capi
