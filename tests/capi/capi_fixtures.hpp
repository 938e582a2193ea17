// SPDX-License-Identifier: MIT
// What the C API tests share: handles freed in order, the steel Hertz engine, 8-aligned state blocks.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/capi/elfric.h>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>

namespace capi_test {

struct handles {
  elfric_pair* pair = nullptr;
  elfric_law* law = nullptr;
  elfric_engine* engine = nullptr;
  handles() = default;
  handles(const handles&) = delete;
  handles& operator=(const handles&) = delete;
  ~handles() {
    elfric_engine_destroy(engine);
    elfric_law_destroy(law);
    elfric_pair_destroy(pair);
  }
};

constexpr double E = 210e9, nu = 0.3, radius = 0.005, f = 0.3;

/// Two 10 mm steel spheres: the Hertz law and its engine (merge tolerance 0 and the default merge rule unless given).
inline void make_hertz(handles& h, double friction = f, int track = 1, double merge_tolerance = 0,
                       int merge_rule = ELFRIC_MERGE_LEAST_BOUND) {
  REQUIRE(elfric_pair_equal(E, nu, &h.pair) == ELFRIC_OK);
  REQUIRE(elfric_law_create("hertz", "R=0.005", h.pair, &h.law) == ELFRIC_OK);
  elfric_engine_options o;
  elfric_engine_options_default(&o);
  o.track_dissipation = track;
  o.merge_tolerance = merge_tolerance;
  o.full_stack_merge = merge_rule;
  elfric_pair_constants c;
  REQUIRE(elfric_pair_get(h.pair, &c) == ELFRIC_OK);
  REQUIRE(elfric_engine_create(h.law, friction, c.compliance_ratio, &o, &h.engine) == ELFRIC_OK);
}

/// The contact of a state block (the call required to succeed).
inline elfric_contact contact_of(const elfric_engine* e, const void* st) {
  elfric_contact c{};
  REQUIRE(elfric_contact_get(e, st, &c) == ELFRIC_OK);
  return c;
}

/// A state block in 8-aligned storage, scalar unless the vector functions are given.
struct block {
  using size_fn = std::size_t (*)(const elfric_engine*, int);
  using init_fn = int (*)(const elfric_engine*, int, void*, std::size_t);
  std::vector<double> storage;
  block(const elfric_engine* e, int capacity, size_fn size = elfric_state_size, init_fn init = elfric_state_init)
      : storage(size(e, capacity) / sizeof(double) + 1) {
    REQUIRE(init(e, capacity, data(), bytes()) == ELFRIC_OK);
  }
  void* data() { return storage.data(); }
  [[nodiscard]] std::size_t bytes() const { return storage.size() * sizeof(double); }
};

/// The C block's payload, compared byte for byte with the C++ state.
template <class State>
bool same_payload(block& b, const State& ref) {
  return std::memcmp(static_cast<unsigned char*>(b.data()) + 24, &ref, sizeof ref) == 0;
}

/// Garbage, and `b` with a layout version after `version`: `check` refuses both, saying why.
inline void require_damaged_refused(int (*check)(const elfric_engine*, const void*), const elfric_engine* e,
                                    const block& b, std::uint16_t version) {
  std::vector<double> garbage(b.storage.size(), 1.0);
  CHECK(check(e, garbage.data()) == ELFRIC_BAD_STATE);
  CHECK_THAT(elfric_last_error(), Catch::Contains("bad magic"));
  std::vector<double> newer(b.storage);
  const std::uint16_t next = version + 1;
  std::memcpy(reinterpret_cast<unsigned char*>(newer.data()) + 4, &next, 2);
  CHECK(check(e, newer.data()) == ELFRIC_BAD_STATE);
  CHECK_THAT(elfric_last_error(), Catch::Contains("layout version " + std::to_string(next)));
}

inline const elfric::contact_pair steel = elfric::contact_pair::equal(elfric::material(E, nu));
inline const elfric::hertz_law hertz(steel.effective_modulus(), radius);

}  // namespace capi_test
