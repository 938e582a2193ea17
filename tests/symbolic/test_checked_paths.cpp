// SPDX-License-Identifier: MIT
// Random load paths through the engine built with ELFRIC_CHECKED: every step checks |w| <= f and the band
// ordering (tangential_law.hpp, check_invariants; a violation aborts the run), and this test samples the
// Coulomb inequalities and the merge bound on top.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>

#ifndef ELFRIC_CHECKED
#error "elfric_checked_tests must be compiled with ELFRIC_CHECKED (tests/symbolic/CMakeLists.txt)"
#endif

using namespace elfric;

namespace {

constexpr double f = 0.3, kappa = 1.2143, zeta_max = 1e-6;
constexpr int paths = 1000, segments = 40;

enum class kind { mixed, normal, tangential, force, separate };

struct segment {
  kind type;
  double zeta, xi, fz_share, fx_share;
};

// One path: mostly mixed (ζ, ξ) segments, with pure normal / tangential steps, force-control
// targets strictly inside the friction cone, and an occasional separation.
std::vector<segment> random_path(std::mt19937_64& gen) {
  std::uniform_real_distribution<double> unit(0.0, 1.0), sym(-1.0, 1.0);
  std::vector<segment> path;
  double xi = 0, zeta = 0.5 * zeta_max;
  for (int i = 0; i < segments; ++i) {
    const double pick = unit(gen);
    const kind type = pick < 0.45 ? kind::mixed
                      : pick < 0.6 ? kind::normal
                      : pick < 0.8 ? kind::tangential
                      : pick < 0.97 ? kind::force
                                    : kind::separate;
    // Random walks: ζ in [0.02, 1]ζ_max, ξ mostly within the friction cone so that the memory
    // grows deep enough to merge (a large move, 10 %, slides and wipes it).
    zeta = std::clamp(zeta + 0.25 * zeta_max * sym(gen), 0.02 * zeta_max, zeta_max);
    xi += f * kappa * zeta_max * sym(gen) * (unit(gen) < 0.1 ? 1.2 : 0.15);
    path.push_back({type, zeta, xi, 0.02 + unit(gen), 0.97 * sym(gen)});
  }
  return path;
}

template <class Law, class S>
void step(const tangential_law<Law>& engine, contact_state<S>& st, const segment& s) {
  switch (s.type) {
    case kind::mixed: engine.step(st, s.zeta, s.xi); break;
    case kind::normal: engine.step_normal(st, s.zeta); break;
    case kind::tangential: engine.step_tangential(st, s.xi); break;
    case kind::force: {
      const double fz = s.fz_share * engine.law().force(zeta_max);
      engine.step_force(st, fz, s.fx_share * f * fz);
      break;
    }
    case kind::separate: engine.step_normal(st, -1e-9); break;
  }
}

// Runs every path through the exact dynamic state and two fixed states (capacity 8 merging
// when full, capacity 16 with δ > 0), checking after each step:
//   |F_x| <= f F_z; the dissipation never decreases; fixed − exact within the error bound.
// error_bound bounds the distance to the exact engine driven along the *same* (ζ, ξ) path;
// under force control each state solves its own ξ, so each fixed state has an exact twin that
// follows the fixed state's own segments (displacement control to its (λ, ξ) after each step).
template <class Law>
void run_paths(const Law& law, bool check_tractions) {
  const tangential_law exact(law, f, kappa);
  const tangential_law merging(law, f, kappa, {1e-3, true});
  std::mt19937_64 gen(20240601);
  long steps = 0, failures = 0, slip_samples = 0, gross = 0, merged_small = 0, merged_delta = 0;
  for (int p = 0; p < paths; ++p) {
    const auto path = random_path(gen);
    dynamic_state ref;
    fixed_state<8> small;
    fixed_state<16> merged;
    dynamic_state twin_small, twin_merged;  // the exact engine along each fixed state's own path
    for (const segment& s : path) {
      const double d_ref = ref.dissipation, d_small = small.dissipation, d_merged = merged.dissipation;
      step(exact, ref, s);
      if (s.type != kind::force && exact.slip(ref).stick_level == 0 && ref.lambda > 0) ++gross;
      step(exact, small, s);
      step(merging, merged, s);
      exact.step(twin_small, small.lambda, small.xi);
      exact.step(twin_merged, merged.lambda, merged.xi);
      ++steps;
      const double fz = law.force(ref.lambda), scale = f * law.force(zeta_max);
      bool ok = std::abs(ref.tangential_force) <= f * fz * (1 + 1e-12) + 1e-15 * scale;
      ok = ok && std::abs(small.tangential_force) <= f * fz * (1 + 1e-12) + 1e-15 * scale;
      ok = ok && ref.dissipation >= d_ref - 1e-12 * scale * zeta_max;
      ok = ok && small.dissipation >= d_small - 1e-12 * scale * zeta_max;
      ok = ok && merged.dissipation >= d_merged - 1e-12 * scale * zeta_max;
      ok = ok && std::abs(small.tangential_force - twin_small.tangential_force) <= small.error_bound + 1e-12 * scale;
      ok = ok && std::abs(merged.tangential_force - twin_merged.tangential_force) <= merged.error_bound + 1e-12 * scale;
      if (check_tractions && ref.lambda > 0) {
        // Sampled Coulomb inequalities: |q| <= f p everywhere, q = ±f p in the slip zone with
        // the sign of the slip direction (docs/theory.md: the slip opposes the traction's reaction).
        const slip_zone zone = exact.slip(ref);
        for (double rho : {0.05, 0.35, 0.65, 0.95}) {
          const double x = rho * zone.contact_radius;
          const double q = exact.traction(ref, x), pr = exact.pressure(ref, x);
          ok = ok && std::abs(q) <= f * pr * (1 + 1e-9) + 1e-12 * f * law.pressure(0.0, zeta_max);
          if (zone.direction != 0 && x > zone.stick_radius * (1 + 1e-9))
            ++slip_samples, ok = ok && std::abs(q - zone.direction * f * pr) <= 1e-9 * f * law.pressure(0.0, zeta_max);
        }
      }
      if (!ok) ++failures;
    }
    merged_small += small.error_bound > 0;
    merged_delta += merged.error_bound > 0;
  }
  WARN("law " << law.name() << ": " << steps << " steps, " << failures << " with a failed check, " << gross
                << " in gross slip, " << slip_samples << " slip-zone traction samples; paths that merged: " << merged_small
                << " (capacity 8), " << merged_delta << " (delta > 0)");
  CHECK(steps == long(paths) * segments);
  // The paths exercise what the checks are about: sliding, slip zones and merging.
  CHECK(gross > 0);
  CHECK(merged_small > 0);
  CHECK(merged_delta > 0);
  if (check_tractions) CHECK(slip_samples > 0);
  CHECK(failures == 0);
}

}  // namespace

TEST_CASE("checked engine: Hertz paths", "[checked][hertz]") {
  // checked engine: 1000 random paths, Hertz (invariants, |Fx| <= f Fz, tractions, merge bound)
  run_paths(hertz_law(115e9, 0.01), true);
}

TEST_CASE("checked engine: power and cone paths", "[checked][power]") {
  // checked engine: 1000 random paths, power law n = 1.5 and cone
  run_paths(power_law(115e9, 40.0, 1.5), false);
  run_paths(cone_law(115e9, 0.2), false);
}
