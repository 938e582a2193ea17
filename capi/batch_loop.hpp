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

/// The host's arrays; strides in bytes, 0 = packed doubles.
struct batch_arrays {
  unsigned char* states;
  std::size_t state_stride;
  const double* u;
  std::size_t u_stride;
  const double* v;
  std::size_t v_stride;
  double* fx;  ///< may be null
  std::size_t fx_stride;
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

/// The header of a payload's block: the 24 bytes before it.
template <std::size_t N>
void check_block_of(const fixed_state<N>& st, std::uint64_t tag) {
  const state_header h = checked_header(reinterpret_cast<const unsigned char*>(&st) - sizeof(state_header), tag);
  if (h.capacity != N) throw bad_state(fmt::format("state: capacity {}, but contact 0 has {}", h.capacity, N));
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
  const auto stride = [](std::size_t s) { return static_cast<std::ptrdiff_t>(s ? s : sizeof(double)); };
  double unwanted = 0;  // F_x not asked for: every contact writes this one double (stride 0)
  const strided<double> fx = a.fx ? strided<double>(a.fx, stride(a.fx_stride)) : strided<double>(&unwanted, 0);
  const strided<fixed_state<N>> states(&payload<N>(a.states), static_cast<std::ptrdiff_t>(a.state_stride));
  const strided<const double> u(a.u, stride(a.u_stride)), v(a.v, stride(a.v_stride));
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
