// SPDX-License-Identifier: MIT
// A counting global operator new for the allocation tests: include in exactly one file of an executable of its own.
#pragma once
#include <atomic>
#include <cstdlib>
#include <new>

namespace elfric::testing {
inline std::atomic<long> allocations{0};
}
void* operator new(std::size_t n) {
  ++elfric::testing::allocations;
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
