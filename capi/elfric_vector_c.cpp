// SPDX-License-Identifier: MIT
// The C API's two-component form: vector state blocks over fixed_vector_state<N>, stepped by the
// engine handle's vector_tangential_law (history/vector_tangential_law.hpp, history/vector_frame.hpp).
#include <array>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>
#include <variant>

#include <fmt/format.h>

#include <elfric/history/vector_frame.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/models/any_vector_engine.hpp>

#include "elfric.h"
#include "guarded.hpp"
#include "handles.hpp"
#include "state_block.hpp"
#include "vector_batch_loop.hpp"

namespace {

using namespace elfric;
using capi::guarded, capi::need, capi::need_ptr, capi::with_block_capacity;

/// The engine's two-component form; refused by name when the law has none, the engine merges within
/// a tolerance or it has the force-relative rule.
const any_vector_engine& vector_engine_of(const elfric_engine* engine) {
  const auto& e = need(engine, "engine");
  if (!e.vector)
    throw capi::unsupported(fmt::format("two tangential components: law {} is not axisymmetric (3D) with a finite "
                                        "approach; the vector form needs one",
                                        e.law_name));
  if (e.merge_tolerance != 0)
    throw capi::unsupported(fmt::format("two tangential components: engine merge_tolerance = {}, but the vector "
                                        "engine has none (a full block merges its cheapest pair); create the "
                                        "engine with merge_tolerance = 0",
                                        e.merge_tolerance));
  if (e.full_stack_merge != merge_rule::least_bound)
    throw capi::unsupported(
        "two tangential components: engine full_stack_merge = ELFRIC_MERGE_FORCE_RELATIVE (1), but the vector "
        "engine has no merge rule (a full block merges its cheapest pair); create the engine with "
        "ELFRIC_MERGE_LEAST_BOUND");
  return *e.vector;
}

/// Only laws with two components are ever made, so only their steps are compiled.
template <class Engine>
constexpr bool two_components = two_component_law<std::decay_t<decltype(std::declval<const Engine&>().law())>>;

/// Checks the block against the engine and visits its fixed_vector_state<N> once: run(state).
template <class Run>
void with_vector_block(const elfric_engine* engine, const void* block, Run&& run) {
  vector_engine_of(engine);
  const auto header = capi::checked_header(block, engine->tag, capi::vector_block);
  with_block_capacity(header.capacity, [&](auto n) {
    using State = fixed_vector_state<decltype(n)::value>;
    capi::check_payload_size<State>(header);
    run(capi::payload_as<State>(const_cast<void*>(block)));
  });
}

/// As with_vector_block, with the law's engine too: run(engine, state).
template <class Run>
void with_vector_state(const elfric_engine* engine, const void* block, Run&& run) {
  with_vector_block(engine, block, [&](auto& st) {
    std::visit(
        [&](const auto& eng) {
          if constexpr (two_components<decltype(eng)>) run(eng, st);
        },
        *engine->vector);
  });
}

/// The 9 doubles of a C frame: rows t1, t2, n.
contact_frame frame_of(const double* rows, const char* name) {
  need_ptr(rows, name);
  return {vec3{rows[0], rows[1], rows[2]}, vec3{rows[3], rows[4], rows[5]}, vec3{rows[6], rows[7], rows[8]}};
}

}  // namespace

extern "C" {

size_t elfric_vector_state_size(const elfric_engine* engine, int capacity) {
  std::size_t size = 0;
  guarded([&] {
    vector_engine_of(engine);
    size = with_block_capacity(capacity, [](auto n) { return capi::block_size<n(), capi::vector_block>; });
  });
  return size;
}

int elfric_vector_state_init(const elfric_engine* engine, int capacity, void* state, size_t size) {
  return guarded([&] {
    vector_engine_of(engine);
    with_block_capacity(capacity, [&](auto n) { capi::init_block<capi::vector_block, n()>(state, size, engine->tag); });
  });
}

int elfric_vector_state_check(const elfric_engine* engine, const void* state) {
  return guarded([&] { with_vector_block(engine, state, [](const auto&) {}); });
}

int elfric_vector_step(const elfric_engine* engine, void* state, double zeta, double xi_x, double xi_y,
                       elfric_vector_step_result* out) {
  return guarded([&] {
    with_vector_state(engine, state, [&](const auto& eng, auto& st) {
      const vector_step_result r = eng.step(st, zeta, vec2{xi_x, xi_y});  // refuses non-finite input, state kept
      if (out) *out = {static_cast<int>(r.regime), r.sliding.x, r.sliding.y};
    });
  });
}

int elfric_vector_contact_get(const elfric_engine* engine, const void* state, elfric_vector_contact* out) {
  return guarded([&] {
    elfric_vector_contact& c = need(out, "out");
    with_vector_state(engine, state, [&](const auto& eng, const auto& st) {
      c = {st.lambda,          st.xi.x, st.xi.y, eng.normal_force(st), st.tangential_force.x, st.tangential_force.y,
           st.dissipation, static_cast<int>(st.bands.size())};
    });
  });
}

int elfric_vector_twist(const elfric_engine* engine, void* state, double angle) {
  return guarded([&] { with_vector_block(engine, state, [&](auto& st) { twist_memory(st, angle); }); });
}

int elfric_vector_tilt(const elfric_engine* engine, void* state, const double from[9], const double to[9]) {
  return guarded([&] {
    const contact_frame a = frame_of(from, "from"), b = frame_of(to, "to");
    with_vector_block(engine, state, [&](auto& st) { tilt_memory(st, a, b); });
  });
}

int elfric_vector_step_batch(const elfric_engine* engine, size_t n, void* states, size_t state_stride,
                             const double* zeta, size_t zeta_stride, const double* xi_x, size_t xi_x_stride,
                             const double* xi_y, size_t xi_y_stride, double* fx, size_t fx_stride, double* fy,
                             size_t fy_stride, size_t* done) {
  std::size_t stepped = 0;
  const int status = guarded([&] {
    const any_vector_engine& vector = vector_engine_of(engine);
    if (n == 0) return;
    need_ptr(states, "states"), need_ptr(zeta, "zeta"), need_ptr(xi_x, "xi_x"), need_ptr(xi_y, "xi_y");
    const auto first = capi::checked_header(states, engine->tag, capi::vector_block);
    with_block_capacity(first.capacity, [&](auto cap) {
      constexpr std::size_t N = decltype(cap)::value;
      const capi::vector_batch_arrays arrays{static_cast<unsigned char*>(states),
                                             state_stride ? state_stride : capi::block_size<N, capi::vector_block>,
                                             {zeta, zeta_stride}, {xi_x, xi_x_stride}, {xi_y, xi_y_stride},
                                             {fx, fx_stride}, {fy, fy_stride}};
      std::visit(
          [&](const auto& eng) {
            if constexpr (two_components<decltype(eng)>)
              capi::vector_step_batch_loop<N>(eng, n, arrays, engine->tag, stepped);
          },
          vector);
    });
  });
  if (done) *done = stepped;
  return status;
}

}  // extern "C"
