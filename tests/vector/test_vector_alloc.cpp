// SPDX-License-Identifier: MIT
// The two-component engine's hot path does not allocate: a counting global operator new around its steps (own executable).
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/vector_node_bed.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>

#include "../alloc_counter.hpp"

using elfric::testing::allocations;

using namespace elfric;

namespace {
struct vertex {
  double zeta;
  vec2 xi;
};

/// Steps over a random 2D path (with separations) `repeats` times after one warm-up pass;
/// returns the allocations counted after the warm-up.
template <class State, class Law>
long allocations_over_path(const Law& law, State& st, int repeats) {
  const vector_tangential_law engine(law, 0.3, 1.5);
  std::mt19937_64 rng(4);
  std::uniform_real_distribution<double> zeta(-0.1, 1.0), d(-0.5, 0.5);
  std::vector<vertex> path;  // allocated before counting
  vec2 xi{};
  for (int k = 0; k < 200; ++k) {
    xi += 0.45 * vec2{d(rng), d(rng)};
    path.push_back({zeta(rng), xi});
  }
  for (const auto& v : path) engine.step(st, v.zeta, v.xi);  // warm-up
  const long before = allocations.load();
  for (int r = 0; r < repeats; ++r)
    for (const auto& v : path) engine.step(st, v.zeta, v.xi);
  return allocations.load() - before;
}
}  // namespace

TEST_CASE("Vector steps never allocate", "[vector][alloc]") {
  // Fixed storage never allocates; dynamic storage only while its stack grows.
  fixed_vector_state<16> a;
  fixed_vector_state<4> b;
  dynamic_vector_state c;
  CHECK(allocations_over_path(hertz_law(1.0, 1.0), a, 20) == 0);
  CHECK(allocations_over_path(power_law(1.0, 1.0, 1.5), b, 20) == 0);
  CHECK(allocations_over_path(hertz_law(1.0, 1.0), c, 20) == 0);
}

TEST_CASE("Vector alloc counter counts") {
  // Control: the first band of a dynamic stack is an allocation, and the counter sees it.
  const long before = allocations.load();
  dynamic_vector_state fresh;
  const vector_tangential_law engine(hertz_law(1.0, 1.0), 0.3, 1.5);
  engine.step(fresh, 0.5, {0, 0});
  CHECK(allocations.load() - before > 0);
}

TEST_CASE("Node bed steps never allocate", "[vector][alloc]") {
  // vector_node_bed: the state is a fixed array and a step's scratch lists are on the stack.
  vector_node_bed<hertz_law, 16> bed(hertz_law(1.0, 1.0), 0.3, 1.5);
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> zeta(-0.1, 1.0), d(-0.5, 0.5);
  std::vector<vertex> path;  // allocated before counting
  vec2 xi{};
  for (int k = 0; k < 200; ++k) path.push_back({zeta(rng), xi += 0.45 * vec2{d(rng), d(rng)}});
  const long before = allocations.load();
  for (const auto& v : path) bed.step(v.zeta, v.xi);
  CHECK(allocations.load() - before == 0);
}
