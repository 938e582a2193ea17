// SPDX-License-Identifier: MIT
// The hot path does not allocate: a counting global operator new around engine steps.
// Own executable, since replacing operator new affects every test linked with it.
#include <atomic>
#include <cstdlib>
#include <new>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/step_batch.hpp>
#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>

#include "history_paths.hpp"

#include "alloc_counter.hpp"

using elfric::testing::allocations;

using namespace elfric;

template <class State, class Law>
long allocations_over_path(const Law& law, State& st, int repeats) {
  const tangential_law engine(law, 0.3, 1.5);
  std::mt19937_64 rng(4);
  const auto path = elfric::testing::random_path(rng, 200, 0.3, 1.5);  // allocated before counting
  for (const auto& v : path) engine.step(st, v.zeta, v.xi);            // warm-up
  const long before = allocations.load();
  for (int r = 0; r < repeats; ++r)
    for (const auto& v : path) engine.step(st, v.zeta, v.xi);
  return allocations.load() - before;
}

TEST_CASE("Fixed-capacity steps never allocate", "[history][alloc]") {
  fixed_state<16> a;
  fixed_state<4> b;
  CHECK(allocations_over_path(hertz_law(1.0, 1.0), a, 20) == 0);
  CHECK(allocations_over_path(power_law(1.0, 1.0, 1.5), b, 20) == 0);
}

TEST_CASE("Dynamic steps allocate only to grow", "[history][alloc]") {
  // Dynamic steps do not allocate once the stack has grown
  dynamic_state st;
  CHECK(allocations_over_path(hertz_law(1.0, 1.0), st, 20) == 0);
}

TEST_CASE("The allocation counter counts (control)", "[history][alloc]") {
  const long before = allocations.load();
  dynamic_state fresh;
  const tangential_law engine(hertz_law(1.0, 1.0), 0.3, 1.5);
  engine.step(fresh, 0.5, 0.0);  // the first band of a dynamic stack is an allocation
  CHECK(allocations.load() - before > 0);
}

TEST_CASE("Batch steps never allocate", "[history][alloc][batch]") {
  // 24 fixed-capacity contacts stepped through step_batch, every output asked for.
  const tangential_law engine(hertz_law(1.0, 1.0), 0.3, 1.5);
  std::mt19937_64 rng(5);
  const auto path = elfric::testing::random_path(rng, 200, 0.3, 1.5);
  std::vector<fixed_state<16>> states(24);
  std::vector<double> zeta(24), xi(24), fx(24), fz(24);
  std::vector<step_regime> regime(24);
  const long before = allocations.load();
  for (int r = 0; r < 5; ++r)
    for (std::size_t t = 0; t < path.size(); ++t) {
      for (std::size_t c = 0; c < 24; ++c) zeta[c] = path[(t + 7 * c) % path.size()].zeta, xi[c] = path[(t + 7 * c) % path.size()].xi;
      step_batch(engine, 24, strided(states.data()), strided<const double>(zeta.data()),
                 strided<const double>(xi.data()), {strided(fx.data()), strided(fz.data()), strided(regime.data())});
    }
  CHECK(allocations.load() - before == 0);
}
