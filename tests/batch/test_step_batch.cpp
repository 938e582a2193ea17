// SPDX-License-Identifier: MIT
// step_batch is the per-contact step in a loop: bit-identical results, any stride, coincidences.
#include <cstring>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/step_batch.hpp>
#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

#include "history_paths.hpp"

using namespace elfric;

namespace {

/// A host's per-contact record (array of structs): kinematics, outputs and the state side by side.
template <class State>
struct host_contact {
  double zeta, xi;
  double fx, fz;
  step_regime regime;
  State state;
};

/// Contact c follows its own random path; `paths[c][t]` is its vertex at time step t.
std::vector<std::vector<testing::vertex>> contact_paths(std::size_t contacts, int steps, double f, double kappa) {
  std::vector<std::vector<testing::vertex>> paths;
  for (std::size_t c = 0; c < contacts; ++c) {
    std::mt19937_64 rng(100 + c);
    paths.push_back(testing::random_path(rng, steps, f, kappa));
  }
  return paths;
}

template <class Storage>
bool same_state(const contact_state<Storage>& a, const contact_state<Storage>& b) {
  const auto eq = [](double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  bool same = eq(a.lambda, b.lambda) && eq(a.xi, b.xi) && eq(a.tangential_force, b.tangential_force) &&
              eq(a.error_bound, b.error_bound) && eq(a.dissipation, b.dissipation) && eq(a.top_width, b.top_width) &&
              eq(a.top_span, b.top_span) && a.bands.size() == b.bands.size();
  for (std::size_t j = 0; same && j < a.bands.size(); ++j)
    same = eq(a.bands[j].level, b.bands[j].level) && eq(a.bands[j].weight, b.bands[j].weight) &&
           eq(a.bands[j].force_span, b.bands[j].force_span) && eq(a.bands[j].force_below, b.bands[j].force_below);
  return same;
}

/// Runs the paths through step_batch on an array of structs and, beside it, each contact
/// alone; counts the contact-steps whose state, F_x, F_z or regime differ in any bit.
template <class State>
int batch_mismatches(const tangential_law<hertz_law>& engine, const std::vector<std::vector<testing::vertex>>& paths,
                     batch_prefetch ahead = {}) {
  const std::size_t n = paths.size();
  std::vector<host_contact<State>> host(n);
  std::vector<State> alone(n);
  const auto stride = static_cast<std::ptrdiff_t>(sizeof(host_contact<State>));
  int mismatches = 0;
  for (std::size_t t = 0; t < paths[0].size(); ++t) {
    for (std::size_t c = 0; c < n; ++c) host[c].zeta = paths[c][t].zeta, host[c].xi = paths[c][t].xi;
    step_batch(engine, n, strided<State>(&host[0].state, stride), strided<const double>(&host[0].zeta, stride),
               strided<const double>(&host[0].xi, stride),
               {strided<double>(&host[0].fx, stride), strided<double>(&host[0].fz, stride),
                strided<step_regime>(&host[0].regime, stride)},
               ahead);
    for (std::size_t c = 0; c < n; ++c) {
      const step_result r = engine.step(alone[c], paths[c][t].zeta, paths[c][t].xi);
      const bool same = same_state(host[c].state, alone[c]) && host[c].fx == alone[c].tangential_force &&
                        host[c].fz == engine.normal_force(alone[c]) && host[c].regime == r.regime;
      mismatches += same ? 0 : 1;
    }
  }
  return mismatches;
}

}  // namespace

TEST_CASE("Batch equals single steps", "[history][batch]") {
  // 40 contacts (more than both prefetch distances), 300 steps each on their own random
  // paths (unloading near separation, pure tangential segments): every bit of every state agrees.
  const hertz_law law(1.0, 1.0);
  const auto paths = contact_paths(40, 300, 0.3, 1.5);
  const tangential_law exact(law, 0.3, 1.5, {.merge_tolerance = 0, .track_dissipation = true});
  const tangential_law dem(law, 0.3, 1.5, {.merge_tolerance = 0, .track_dissipation = false});
  CHECK(batch_mismatches<fixed_state<4>>(dem, paths) == 0);
  CHECK(batch_mismatches<fixed_state<16>>(exact, paths) == 0);
  CHECK(batch_mismatches<dynamic_state>(exact, paths) == 0);
}

TEST_CASE("Batch prefetch distances", "[history][batch]") {
  // The distances change what is requested from memory, never a result: no prefetch (0, 0),
  // one stage only, distances of 1 (the next contact), equal to and beyond the batch (40).
  const hertz_law law(1.0, 1.0);
  const auto paths = contact_paths(40, 200, 0.3, 1.5);
  const tangential_law engine(law, 0.3, 1.5, {.merge_tolerance = 0, .track_dissipation = false});
  for (const batch_prefetch ahead : {batch_prefetch::none(), batch_prefetch{16, 0}, batch_prefetch{0, 8},
                                     batch_prefetch{1, 1}, batch_prefetch{40, 39}, batch_prefetch{64, 64}}) {
    INFO("state_distance " << ahead.state_distance << ", band_distance " << ahead.band_distance);
    CHECK(batch_mismatches<fixed_state<16>>(engine, paths, ahead) == 0);
    CHECK(batch_mismatches<dynamic_state>(engine, paths, ahead) == 0);
  }
}

TEST_CASE("Batch coincidences", "[history][batch]") {
  // Zero steps (each vertex repeated, so every second step has Δζ = Δξ = 0), separation
  // (ζ = 0 vertices) and a batch shorter than the prefetch distances.
  auto paths = contact_paths(5, 120, 0.3, 1.5);
  for (auto& p : paths) {
    std::vector<testing::vertex> doubled;
    for (std::size_t i = 0; i < p.size(); ++i) {
      if (i % 17 == 16) doubled.push_back({0.0, p[i].xi});
      doubled.push_back(p[i]);
      doubled.push_back(p[i]);
    }
    p = doubled;
  }
  const tangential_law engine(hertz_law(1.0, 1.0), 0.3, 1.5);
  CHECK(batch_mismatches<fixed_state<8>>(engine, paths) == 0);
  CHECK(batch_mismatches<dynamic_state>(engine, paths) == 0);
}

TEST_CASE("Batch structure of arrays", "[history][batch]") {
  // Plain arrays (default strides), F_x only; zero contacts is a no-op.
  const tangential_law engine(hertz_law(1.0, 1.0), 0.3, 1.5, {.merge_tolerance = 0, .track_dissipation = false});
  const auto paths = contact_paths(33, 50, 0.3, 1.5);
  std::vector<fixed_state<16>> batch(33), alone(33);
  std::vector<double> zeta(33), xi(33), fx(33, -1.0);
  step_batch(engine, 0, strided(batch.data()), strided<const double>(zeta.data()), strided<const double>(xi.data()),
             {strided(fx.data())});
  CHECK(fx[0] == -1.0);
  int mismatches = 0;
  for (std::size_t t = 0; t < 50; ++t) {
    for (std::size_t c = 0; c < 33; ++c) zeta[c] = paths[c][t].zeta, xi[c] = paths[c][t].xi;
    step_batch(engine, 33, strided(batch.data()), strided<const double>(zeta.data()),
               strided<const double>(xi.data()), {strided(fx.data())});
    for (std::size_t c = 0; c < 33; ++c) {
      engine.step(alone[c], zeta[c], xi[c]);
      mismatches += (std::memcmp(&batch[c], &alone[c], sizeof alone[c]) == 0 && fx[c] == alone[c].tangential_force) ? 0 : 1;
    }
  }
  CHECK(mismatches == 0);
}
