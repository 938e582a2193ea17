// SPDX-License-Identifier: MIT
// elfric_engine_options::full_stack_merge (issue 15): the C engine with either rule against the C++
// engine with the same rule, bit for bit, on an impact-like path (single steps and batch); its tag; bad values.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <random>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/capi/elfric.h>
#include <elfric/history/tangential_law.hpp>

#include "capi_fixtures.hpp"

namespace {

using namespace elfric;
using namespace capi_test;

/// An impact-like path: ζ = ζp sin(πt) over n steps (loading in many small steps, then unloading
/// to just above separation), ξ oblique with a reversal and a little noise, so that a full stack
/// merges on the way up and the merges show on the way down.
std::vector<std::pair<double, double>> impact_path(int n) {
  const double zeta_peak = 5e-6, xi_scale = f * steel.compliance_ratio() * zeta_peak;
  std::mt19937_64 rng(15);
  std::uniform_real_distribution<double> noise(-0.02, 0.02);
  std::vector<std::pair<double, double>> p;
  for (int k = 1; k < n; ++k) {
    const double t = double(k) / n;
    p.emplace_back(zeta_peak * std::sin(M_PI * t), xi_scale * (0.5 * std::sin(2 * M_PI * t) + 0.4 * t + noise(rng)));
  }
  return p;
}

/// Steps a C block of capacity N and fixed_state<N> of the C++ engine with `rule` along the path,
/// requiring the same contact and payload bytes at every vertex; returns F_x per vertex.
template <std::size_t N>
std::vector<double> follow(int c_rule, merge_rule rule, const std::vector<std::pair<double, double>>& path) {
  handles h;
  make_hertz(h, f, 1, 0, c_rule);
  const tangential_law engine(hertz, f, steel.compliance_ratio(), {.full_stack_merge = rule});
  block st(h.engine, N);
  fixed_state<N> ref;
  std::vector<double> fx;
  std::size_t most_bands = 0;
  for (const auto& [z, x] : path) {
    CAPTURE(N, c_rule, z, x);
    elfric_step_result r;
    REQUIRE(elfric_step(h.engine, st.data(), z, x, &r) == ELFRIC_OK);
    const step_result want = engine.step(ref, z, x);
    CHECK(r.regime == static_cast<int>(want.regime));
    const elfric_contact c = contact_of(h.engine, st.data());
    REQUIRE(c.tangential_force == ref.tangential_force);
    REQUIRE(c.error_bound == ref.error_bound);
    REQUIRE(c.dissipation == ref.dissipation);
    REQUIRE(c.bands == static_cast<int>(ref.bands.size()));
    REQUIRE(same_payload(st, ref));
    fx.push_back(c.tangential_force);
    most_bands = std::max(most_bands, ref.bands.size());
  }
  CHECK(most_bands == N);  // the stack was full: the rule was used
  // Force control on the same engine: back up the loop by forces, the rule merging before each solve.
  for (int k = 1; k <= 20; ++k) {
    const double fz = hertz.force(2e-6), fx_target = 0.5 * f * fz * std::sin(0.4 * k);
    REQUIRE(elfric_step_force(h.engine, st.data(), fz, fx_target, nullptr) == ELFRIC_OK);
    engine.step_force(ref, fz, fx_target);
    REQUIRE(same_payload(st, ref));
  }
  return fx;
}

}  // namespace

TEST_CASE("capi merge rule", "[capi][merge]") {
  // Each rule through the C API is the C++ engine with that rule, to the bit; the rules differ on this path.
  const auto path = impact_path(400);
  const auto check_capacity = [&](auto n) {
    constexpr std::size_t N = decltype(n)::value;
    const std::vector<double> least = follow<N>(ELFRIC_MERGE_LEAST_BOUND, merge_rule::least_bound, path);
    const std::vector<double> relative = follow<N>(ELFRIC_MERGE_FORCE_RELATIVE, merge_rule::force_relative, path);
    double largest_difference = 0;
    for (std::size_t i = 0; i < least.size(); ++i)
      largest_difference = std::max(largest_difference, std::abs(least[i] - relative[i]));
    CHECK(largest_difference > 1e-6 * f * hertz.force(5e-6));
  };
  check_capacity(std::integral_constant<std::size_t, 4>{});
  check_capacity(std::integral_constant<std::size_t, 16>{});
}

TEST_CASE("capi merge rule batch", "[capi][merge]") {
  // A force_relative batch (displacement and force control) leaves every block byte-identical to single steps.
  handles h;
  make_hertz(h, f, 1, 0, ELFRIC_MERGE_FORCE_RELATIVE);
  constexpr int n = 3, cap = 4;
  const std::size_t size = elfric_state_size(h.engine, cap);
  std::vector<double> batch(n * size / 8), single(n * size / 8);
  for (int i = 0; i < n; ++i) {
    REQUIRE(elfric_state_init(h.engine, cap, &batch[i * size / 8], size) == ELFRIC_OK);
    REQUIRE(elfric_state_init(h.engine, cap, &single[i * size / 8], size) == ELFRIC_OK);
  }
  const auto path = impact_path(120);
  for (const auto& [z, x] : path) {
    const double zeta[n] = {z, 0.9 * z, 1.1 * z}, xi[n] = {x, -x, 0.5 * x};
    REQUIRE(elfric_step_batch(h.engine, ELFRIC_DISPLACEMENT, n, batch.data(), 0, zeta, 0, xi, 0, nullptr, 0,
                              nullptr) == ELFRIC_OK);
    for (int i = 0; i < n; ++i) REQUIRE(elfric_step(h.engine, &single[i * size / 8], zeta[i], xi[i], nullptr) == 0);
  }
  for (int k = 1; k <= 10; ++k) {
    const double fz[n] = {1, 2, 3}, fx[n] = {0.1 * std::sin(k), 0.2 * std::cos(k), -0.3 * std::sin(k)};
    REQUIRE(elfric_step_batch(h.engine, ELFRIC_FORCE, n, batch.data(), 0, fz, 0, fx, 0, nullptr, 0, nullptr) ==
            ELFRIC_OK);
    for (int i = 0; i < n; ++i) REQUIRE(elfric_step_force(h.engine, &single[i * size / 8], fz[i], fx[i], nullptr) == 0);
  }
  CHECK(std::memcmp(batch.data(), single.data(), n * size) == 0);
}

TEST_CASE("capi merge rule state tag", "[capi][merge]") {
  // The rule is part of the engine's configuration: a block of one rule is refused by the other.
  handles least, relative, relative_twin, defaults;
  make_hertz(least, f, 1, 0, ELFRIC_MERGE_LEAST_BOUND);
  make_hertz(relative, f, 1, 0, ELFRIC_MERGE_FORCE_RELATIVE);
  make_hertz(relative_twin, f, 1, 0, ELFRIC_MERGE_FORCE_RELATIVE);
  REQUIRE(elfric_engine_create(least.law, f, steel.compliance_ratio(), nullptr, &defaults.engine) == ELFRIC_OK);
  for (int capacity : {4, 16}) {
    block a(least.engine, capacity), b(relative.engine, capacity);
    CHECK(elfric_state_check(relative.engine, a.data()) == ELFRIC_BAD_STATE);
    CHECK_THAT(elfric_last_error(), Catch::Contains("another law, f, kappa or options"));
    CHECK(elfric_step(relative.engine, a.data(), 1e-6, 0, nullptr) == ELFRIC_BAD_STATE);
    CHECK(elfric_state_check(least.engine, b.data()) == ELFRIC_BAD_STATE);
    CHECK(elfric_step_force(least.engine, b.data(), 1.0, 0.0, nullptr) == ELFRIC_BAD_STATE);
    const double z = 1e-6, x = 0;
    CHECK(elfric_step_batch(least.engine, ELFRIC_DISPLACEMENT, 1, b.data(), 0, &z, 0, &x, 0, nullptr, 0, nullptr) ==
          ELFRIC_BAD_STATE);
    // The same rule in another engine (a restart read by another process): accepted; NULL options
    // are the default rule.
    CHECK(elfric_state_check(relative_twin.engine, b.data()) == ELFRIC_OK);
    CHECK(elfric_state_check(defaults.engine, a.data()) == ELFRIC_OK);
  }
}

TEST_CASE("capi merge rule bad values", "[capi][merge][bad-input]") {
  // Any full_stack_merge but the two rules is refused by name and value; no engine is written.
  handles h;
  make_hertz(h);
  elfric_engine_options o;
  elfric_engine_options_default(&o);
  CHECK(o.merge_tolerance == 0);
  CHECK(o.track_dissipation == 1);
  CHECK(o.full_stack_merge == ELFRIC_MERGE_LEAST_BOUND);
  for (int bad : {2, -1, 7, 1 << 30}) {
    o.full_stack_merge = bad;
    elfric_engine* engine = nullptr;
    CHECK(elfric_engine_create(h.law, f, 1.0, &o, &engine) == ELFRIC_INVALID_ARGUMENT);
    CHECK(std::string(elfric_last_error()) ==
          "full_stack_merge = " + std::to_string(bad) +
              " must be ELFRIC_MERGE_LEAST_BOUND (0) or ELFRIC_MERGE_FORCE_RELATIVE (1)");
    CHECK(engine == nullptr);
  }
}
