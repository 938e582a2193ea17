// SPDX-License-Identifier: MIT
// The C API's boundary, shared by its translation units: exceptions become a status and the
// thread's message, NULL pointers and capacities are refused by name.
#pragma once
#include <cstddef>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include <elfric/laws/errors.hpp>

#include "elfric.h"
#include "state_block.hpp"

namespace elfric::capi {

/// elfric_last_error's text: one per thread, one for the whole library (inline: every TU shares it).
inline thread_local std::string last_error;

class unsupported : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

/// Runs body; any exception becomes a status and the thread's message. Nothing escapes.
template <class Body>
int guarded(Body&& body) noexcept {
  try {
    body();
    return ELFRIC_OK;
  } catch (const bad_state& e) {
    last_error = e.what();
    return ELFRIC_BAD_STATE;
  } catch (const unsupported& e) {
    last_error = e.what();
    return ELFRIC_UNSUPPORTED;
  } catch (const std::invalid_argument& e) {  // invalid_parameter, input_error
    last_error = e.what();
    return ELFRIC_INVALID_ARGUMENT;
  } catch (const model_error& e) {
    last_error = e.what();
    return ELFRIC_MODEL_ERROR;
  } catch (const std::bad_alloc&) {
    last_error = "out of memory";
    return ELFRIC_OUT_OF_MEMORY;
  } catch (const std::exception& e) {
    last_error = fmt::format("internal error: {}", e.what());
    return ELFRIC_INTERNAL_ERROR;
  } catch (...) {
    last_error = "internal error: unknown exception";
    return ELFRIC_INTERNAL_ERROR;
  }
}

template <class T>
T* need_ptr(T* p, const char* what) {
  if (p == nullptr) throw std::invalid_argument(fmt::format("{} = NULL", what));
  return p;
}
template <class T>
T& need(T* p, const char* what) {
  return *need_ptr(p, what);
}

/// Calls run(integral_constant<N>) for a capacity the C API offers (an int from the caller, or a header's).
template <class Run>
auto with_block_capacity(long long capacity, Run&& run) {
  switch (capacity) {
    case 4: return run(std::integral_constant<std::size_t, 4>{});
    case 8: return run(std::integral_constant<std::size_t, 8>{});
    case 16: return run(std::integral_constant<std::size_t, 16>{});
    case 32: return run(std::integral_constant<std::size_t, 32>{});
    case 64: return run(std::integral_constant<std::size_t, 64>{});
    default: throw std::invalid_argument(fmt::format("capacity = {} must be one of 4, 8, 16, 32, 64", capacity));
  }
}

}  // namespace elfric::capi
