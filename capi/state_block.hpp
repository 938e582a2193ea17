// SPDX-License-Identifier: MIT
// The C API's caller-owned state blocks: a 24-byte header, then fixed_state<N> (scalar) or
// fixed_vector_state<N> (two components), all trivially copyable.
#pragma once
#include <cstdint>
#include <cstring>
#include <new>
#include <type_traits>

#include <fmt/format.h>

#include <elfric/history/contact_state.hpp>
#include <elfric/history/vector_bands.hpp>
#include <elfric/laws/errors.hpp>

#include "elfric.h"

namespace elfric::capi {

/// What elfric_state_check compares: the block is ours, of this kind and layout, and of this engine.
struct state_header {
  std::uint32_t magic;
  std::uint16_t layout_version;
  std::uint16_t capacity;
  std::uint32_t payload_size;  ///< sizeof(the state of this capacity): catches a changed engine layout
  std::uint32_t reserved;
  std::uint64_t engine_tag;    ///< hash of the engine's configuration (law, parameters, f, κ, options)
};
static_assert(sizeof(state_header) == 24 && std::is_trivially_copyable_v<state_header>);

/// The two kinds of block. Each has its own magic, so that a block of one kind handed to the
/// other kind's functions is refused by name rather than read as the wrong memory.
struct block_kind {
  std::uint32_t magic;
  std::uint16_t layout_version;
  const char* name;
  const char* init;  ///< the function that makes one (for the message)
};
static_assert(ELFRIC_STATE_LAYOUT_VERSION == state_layout_version, "capi/elfric.h: the scalar state's layout changed");
static_assert(ELFRIC_VECTOR_STATE_LAYOUT_VERSION == vector_state_layout_version,
              "capi/elfric.h: the vector state's layout changed");
inline constexpr block_kind scalar_block{0x43524645, ELFRIC_STATE_LAYOUT_VERSION, "scalar",  // "EFRC" little-endian
                                         "elfric_state_init"};
inline constexpr block_kind vector_block{0x56524645, ELFRIC_VECTOR_STATE_LAYOUT_VERSION,     // "EFRV"
                                         "two-component (vector)", "elfric_vector_state_init"};

/// The payload a block of kind K and capacity N holds. (The kinds are told apart by magic: g++
/// with -fsanitize=address does not fold a comparison of their addresses at compile time.)
template <const block_kind& K, std::size_t N>
using payload_t = std::conditional_t<K.magic == vector_block.magic, fixed_vector_state<N>, fixed_state<N>>;

/// Bad state blocks: distinct from bad parameters so the status can say so.
class bad_state : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The payload follows the header; offset 24 keeps doubles 8-aligned in an 8-aligned block.
template <std::size_t N, const block_kind& K = scalar_block>
inline constexpr std::size_t block_size = sizeof(state_header) + sizeof(payload_t<K, N>);

template <class State>
State& payload_as(void* block) noexcept {
  // State is an implicit-lifetime aggregate created by the init function (or copied bytes).
  return *std::launder(reinterpret_cast<State*>(static_cast<unsigned char*>(block) + sizeof(state_header)));
}
template <std::size_t N>
fixed_state<N>& payload(void* block) noexcept {
  return payload_as<fixed_state<N>>(block);
}
template <std::size_t N>
const fixed_state<N>& payload(const void* block) noexcept {
  return payload<N>(const_cast<void*>(block));
}

inline state_header read_header(const void* block) noexcept {
  state_header h;
  std::memcpy(&h, block, sizeof h);
  return h;
}

/// The magic of a block of the other kind: the message then says which function the block is for.
inline void refuse_kind(std::uint32_t magic, const block_kind& want) {
  for (const block_kind* k : {&scalar_block, &vector_block})
    if (k != &want && magic == k->magic)
      throw bad_state(fmt::format("state: a {} block (made by {}), but this function takes a {} block (made by {})",
                                  k->name, k->init, want.name, want.init));
  throw bad_state("state: not an initialised elfric state (bad magic)");
}

/// The header of `block` when it is of kind K and belongs to the engine tagged `tag`; throws bad_state otherwise.
inline state_header checked_header(const void* block, std::uint64_t tag, const block_kind& kind = scalar_block) {
  if (block == nullptr) throw bad_state("state = NULL");
  if (reinterpret_cast<std::uintptr_t>(block) % alignof(double) != 0)
    throw bad_state(fmt::format("state = {}: not 8-byte aligned", block));
  const state_header h = read_header(block);
  if (h.magic != kind.magic) refuse_kind(h.magic, kind);
  if (h.layout_version != kind.layout_version)
    throw bad_state(fmt::format("state: layout version {}, but this library reads {} blocks of version {}",
                                h.layout_version, kind.name, kind.layout_version));
  if (h.engine_tag != tag) throw bad_state("state: written by an engine of another law, f, kappa or options");
  return h;
}

/// The payload size the header records must be this library's for its capacity.
template <class State>
void check_payload_size(const state_header& h) {
  if (h.payload_size != sizeof(State))
    throw bad_state(fmt::format("state: payload of {} bytes, but this library's capacity-{} state has {}",
                                h.payload_size, h.capacity, sizeof(State)));
}

/// Writes the header and a virgin payload of kind K, capacity N into `state` (size bytes available).
template <const block_kind& K, std::size_t N>
void init_block(void* state, std::size_t size, std::uint64_t tag) {
  using State = payload_t<K, N>;
  if (state == nullptr) throw std::invalid_argument("state = NULL");
  if (size < block_size<N, K>)
    throw std::invalid_argument(
        fmt::format("size = {}, but a capacity-{} {} state needs {} bytes", size, N, K.name, block_size<N, K>));
  if (reinterpret_cast<std::uintptr_t>(state) % alignof(double) != 0)
    throw std::invalid_argument(fmt::format("state = {}: not 8-byte aligned", state));
  const state_header h{K.magic, K.layout_version, static_cast<std::uint16_t>(N),
                       static_cast<std::uint32_t>(sizeof(State)), 0, tag};
  std::memcpy(state, &h, sizeof h);
  new (static_cast<unsigned char*>(state) + sizeof h) State{};
}

}  // namespace elfric::capi
