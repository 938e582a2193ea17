// SPDX-License-Identifier: MIT
// One time step of many contacts: the entry a DEM host (C API, Python, LAMMPS pair style) calls once per time step.
//
// The loop is `engine.step(state[c], ζ[c], ξ[c])` for every contact, so its results are
// bit-identical to stepping each contact alone; what it adds is software prefetch. A host's
// states are megabytes (fixed_state<16> is 712 B per contact) and each step touches a few
// cache lines of a state that was last used a whole time step ago, so the step waits on memory
// unless the lines are requested ahead: the head of the state of contact c + state_distance
// (the scalars and the band count: contact_state.hpp puts them in its first 64 bytes) and the
// top two bands of contact c + band_distance (their address needs the count, which stage one
// brought in).
#pragma once
#include <concepts>
#include <cstddef>
#include <type_traits>

#include <elfric/history/contact_state.hpp>

namespace elfric {

/// A strided view of an array: element i lives at `(char*)data + i·stride`, the stride in
/// **bytes**, so one type covers a plain array (structure of arrays: stride = sizeof(T), the
/// default) and one field of an array of structs (stride = sizeof(the struct)). For optional
/// outputs a null `data` means "not wanted".
template <class T>
struct strided {
  T* data = nullptr;
  std::ptrdiff_t stride = static_cast<std::ptrdiff_t>(sizeof(T));

  constexpr strided() noexcept = default;
  constexpr strided(T* first, std::ptrdiff_t stride_bytes = static_cast<std::ptrdiff_t>(sizeof(T))) noexcept
      : data(first), stride(stride_bytes) {}

  [[nodiscard]] T& operator[](std::size_t i) const noexcept {
    using byte = std::conditional_t<std::is_const_v<T>, const unsigned char, unsigned char>;
    return *reinterpret_cast<T*>(reinterpret_cast<byte*>(data) + static_cast<std::ptrdiff_t>(i) * stride);
  }
  [[nodiscard]] explicit operator bool() const noexcept { return data != nullptr; }
};

/// Where the batch step writes. F_x is required; F_z and the regime are optional.
struct batch_outputs {
  strided<double> tangential_force;  ///< F_x after the step (the state's cached value)
  strided<double> normal_force{};    ///< F_z(ζ) after the step, when data != nullptr
  strided<step_regime> regime{};     ///< what each step did, when data != nullptr
};

/// Prefetch distances in contacts; 0 turns a stage off (`batch_prefetch::none()`: the plain
/// loop). The defaults are the issue-15 prototype's; elfric-bench's `batch/` benchmarks
/// measure them against other distances and against no prefetch (docs/performance.md).
struct batch_prefetch {
  std::size_t state_distance = 16;  ///< stage one: the state's head (state_head_bytes)
  std::size_t band_distance = 8;    ///< stage two: the top two bands (address read from the state)
  [[nodiscard]] static constexpr batch_prefetch none() noexcept { return {0, 0}; }
};

namespace detail {

/// The bytes at the front of a state that a step reads first: the 7 scalars and, for fixed
/// storage, the band count (64 bytes, two lines unless the state is line-aligned); a
/// dynamic stack's vector reaches beyond them, and its state is small: all of it.
template <class State>
inline constexpr std::size_t state_head_bytes = std::is_trivially_copyable_v<State> ? 64 : sizeof(State);

inline void prefetch_lines(const void* first, std::size_t bytes) noexcept {
  const auto* p = static_cast<const unsigned char*>(first);
  __builtin_prefetch(p, 1, 3);
  if (bytes > 64) __builtin_prefetch(p + bytes - 1, 1, 3);
}

template <class State>
void prefetch_top_bands(const State& st) noexcept {
  if constexpr (requires { st.bands.size(); st.bands[0]; }) {
    const std::size_t n = st.bands.size();
    if (n >= 1) __builtin_prefetch(&st.bands[n - 1], 1, 3);
    if (n >= 2) __builtin_prefetch(&st.bands[n - 2], 1, 3);
  }
}

/// Both stages for the contact at `c` of `count`: the heads `state_distance` ahead, the top
/// bands `band_distance` ahead (shared by the scalar and the vector batch loops).
template <class State>
void prefetch_ahead(strided<State> states, std::size_t c, std::size_t count, batch_prefetch ahead) noexcept {
  if (ahead.state_distance > 0 && c + ahead.state_distance < count)
    prefetch_lines(&states[c + ahead.state_distance], state_head_bytes<State>);
  if (ahead.band_distance > 0 && c + ahead.band_distance < count) prefetch_top_bands(states[c + ahead.band_distance]);
}

}  // namespace detail

/// Steps `count` contacts, each along the straight segment to (ζ[c], ξ[c]) (Engine::step:
/// displacement control, units the caller's), and writes F_x[c] (and F_z[c], regime[c] when
/// asked for). Any engine with `step(state, ζ, ξ)` returning a step_result and
/// `normal_force(state)` works: tangential_law<Law> with fixed_state<N> or dynamic_state.
/// The states must not alias each other or the outputs. No allocation with fixed storage;
/// noexcept when the engine's step is.
template <class Engine, class State>
  requires requires(const Engine& e, State& s) {
    { e.step(s, 0.0, 0.0) } -> std::same_as<step_result>;
    { e.normal_force(s) } -> std::convertible_to<double>;
  }
void step_batch(const Engine& engine, std::size_t count, strided<State> states, strided<const double> zeta,
                strided<const double> xi, const batch_outputs& out, batch_prefetch ahead = {})
    noexcept(noexcept(engine.step(states[0], 0.0, 0.0))) {
  for (std::size_t c = 0; c < count; ++c) {
    detail::prefetch_ahead(states, c, count, ahead);
    State& st = states[c];
    const step_result r = engine.step(st, zeta[c], xi[c]);
    out.tangential_force[c] = st.tangential_force;
    if (out.normal_force) out.normal_force[c] = engine.normal_force(st);
    if (out.regime) out.regime[c] = r.regime;
  }
}

}  // namespace elfric
