// SPDX-License-Identifier: MIT
// Issue 11: ±Q cycling under force control at constant F_z, every target exactly ±Q or an exact fraction of it.
// Masing's rule: each half cycle closes the loop back to the turning point and erases the inner memory, so the
// memory stays bounded however many cycles run.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>

#include "../law_samples.hpp"
#include "engine_checks.hpp"

using namespace elfric;

namespace {

/// Target of step k = 1 … 4·steps of a cycle +Q → −Q → +Q: Q·(1 − k/steps) down, then up;
/// ±Q and 0 are hit exactly.
double cycle_target(double q, int steps, int k) {
  return k <= 2 * steps ? q * (1.0 - static_cast<double>(k) / steps)
                        : q * (static_cast<double>(k - 2 * steps) / steps - 1.0);
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

/// Everything a force-controlled step reads, bit for bit. Left out: ξ, which step_force only
/// adds to (ξ + Δξ, Δξ solved from the bands), and the dissipation, which a step only adds to
/// and tests for overflow (tangential_law.hpp, step_force and advance). So two states equal
/// here give the same next step, the same F_x and the same checks below.
template <class S>
bool same_memory(const contact_state<S>& a, const contact_state<S>& b) {
  if (!same_bits(a.lambda, b.lambda) || !same_bits(a.tangential_force, b.tangential_force) ||
      !same_bits(a.error_bound, b.error_bound) || !same_bits(a.top_width, b.top_width) ||
      !same_bits(a.top_span, b.top_span) || !same_bits(a.slip_error, b.slip_error) || a.bands.size() != b.bands.size())
    return false;
  for (std::size_t j = 0; j < a.bands.size(); ++j) {
    const band &x = a.bands[j], &y = b.bands[j];
    if (!same_bits(x.level, y.level) || !same_bits(x.weight, y.weight) || !same_bits(x.force_span, y.force_span) ||
        !same_bits(x.force_below, y.force_below) || !same_bits(x.merge_error, y.merge_error))
      return false;
  }
  return true;
}

/// A force-controlled contact and, for laws with a finite approach, its displacement replay:
/// a fresh state of the same type stepped to the (ζ, ξ) each force step reached (the ξ column,
/// as in test_coincidence.cpp), in lockstep so that 10⁶ steps need no stored path.
template <class Law, class S>
class cycling {
 public:
  cycling(const tangential_law<Law>& engine, double fz, double q, int steps, bool coulomb_each_step)
      : engine_(engine), fz_(fz), q_(q), steps_(steps), slack_(1e-12 * engine.friction_coefficient() * fz),
        coulomb_each_step_(coulomb_each_step) {
    step(0.0);
    for (int k = 1; k <= steps; ++k) step(q * k / steps);
  }

  /// One cycle; checks after every step: F_x on its target and the replay's F_x equal to
  /// 1e-12 f F_z, Coulomb's conditions (unless only at the end: 16 radii of quadrature for
  /// some laws cost more than their step), and the memory bounded: after the second cycle no
  /// step has more than 2 bands above the most seen in the first two (a rounding sliver at a
  /// turning point may come and go, so bands are compared in number, with room for two).
  void run_cycle() {
    for (int k = 1; k <= 4 * steps_; ++k) {
      step(cycle_target(q_, steps_, k));
      if (cycles_ < 2) settled_ = std::max(settled_, st_.bands.size());
      else if (st_.bands.size() > settled_ + 2) {
        INFO("cycle " << cycles_ << ", step " << k << ": " << st_.bands.size() << " bands, at most " << settled_
                      << " in the first two cycles");
        REQUIRE(false);
      }
    }
    ++cycles_;
  }

  /// `total` cycles. With `shortcut`, stops at the first cycle whose end state equals, bit for
  /// bit (same_memory), the end of an earlier one: the step is a deterministic function of
  /// that state and the (periodic) targets, so every later cycle repeats cycles already run
  /// and checked. The replay reads ξ, which is left out of the comparison: it is checked over
  /// the cycles run. No recurrence within `max_before_recurrence` cycles fails.
  void run(long total, bool shortcut, long max_before_recurrence = 200) {
    std::vector<contact_state<S>> ends;
    while (cycles_ < total) {
      run_cycle();
      if (!shortcut) continue;
      if (std::any_of(ends.begin(), ends.end(), [&](const auto& e) { return same_memory(e, st_); })) break;
      ends.push_back(st_);
      if (cycles_ >= max_before_recurrence) {
        INFO("no cycle end repeated within " << cycles_ << " cycles");
        REQUIRE(false);
      }
    }
    elfric::test::check_coulomb(engine_, st_);
  }

 private:
  void step(double fx) {
    engine_.step_force(st_, fz_, fx);
    if (!(std::abs(st_.tangential_force - fx) <= slack_)) fail("Fx off its target", fx);
    if (coulomb_each_step_)
      if (const char* v = elfric::test::coulomb_violation(engine_, st_)) fail(v, fx);
    if constexpr (Law::has_finite_approach) {
      engine_.step(replay_, st_.lambda, st_.xi);
      if (!(std::abs(replay_.tangential_force - st_.tangential_force) <= slack_)) fail("the replay's Fx differs", fx);
    }
  }
  void fail(const char* what, double fx) const {
    INFO(what << " in cycle " << cycles_ << ": Fx = " << st_.tangential_force << ", target " << fx << ", replay "
              << replay_.tangential_force << " at (" << st_.lambda << ", " << st_.xi << ")");
    REQUIRE(false);
  }

  const tangential_law<Law>& engine_;
  double fz_, q_;
  int steps_;
  double slack_;
  bool coulomb_each_step_;
  contact_state<S> st_, replay_;
  std::size_t settled_ = 0;
  long cycles_ = 0;
};

/// How many cycles, whether to stop at a repeat (cycling::run), Coulomb after every step.
struct plan {
  long cycles;
  bool shortcut = false;
  bool coulomb_each_step = true;
};

template <class Law, class S>
void cycle(const tangential_law<Law>& engine, double fz, double q, int steps, plan p) {
  cycling<Law, S> run(engine, fz, q, steps, p.coulomb_each_step);
  run.run(p.cycles, p.shortcut);
}

/// The three state types through the same cycles.
template <class Law>
void cycle_states(const tangential_law<Law>& engine, double fz, double q, int steps, plan p) {
  cycle<Law, fixed_bands<4>>(engine, fz, q, steps, p);
  cycle<Law, fixed_bands<16>>(engine, fz, q, steps, p);
  cycle<Law, dynamic_bands>(engine, fz, q, steps, p);
}

/// Steps per quarter and Q/(f P0) of the 10⁵-cycle runs of each law: 40 steps at 0.97 f P0
/// (the front near the bottom of the memory), where a cycle end repeats within 2–9 cycles for
/// most laws (measured, g++ 12 -O3; 41 for the rounded punch's fixed_state<4>), but at 0.6 f P0
/// for the power law (at 0.97 fixed_state<16> repeats only after 63 cycles: 5 s of quadrature)
/// and the flat punch (at 0.97 its 40-step cycle wanders by rounding at the turning points: no
/// repeat in 5000 cycles).
/// The rounded punch stays at 0.97: at 0.6, fixed_state<4> did not repeat within 300 cycles.
struct long_run {
  int steps;
  double share;
};
template <class L>
std::vector<long_run> long_runs() {
  return {{3, 0.6}, {7, 0.6}, {40, 0.97}};
}
template <>
std::vector<long_run> long_runs<power_law>() {
  return {{3, 0.6}, {7, 0.6}, {40, 0.6}};
}
template <>
std::vector<long_run> long_runs<flat_punch_law>() {
  return long_runs<power_law>();
}

}  // namespace

TEST_CASE("the issue's fretting cycles", "[engine][cycling]") {
  // A user's symmetric cycles: steel spheres, R = 10 mm, F_z = 100 N, f = 0.3, Q from 5 to
  // 28 N and 3 to 40 steps per quarter, 3 cycles each (issue 11: 11 of 30 used to fail).
  const auto pair = contact_pair::equal(material(2.1e11, 0.3));
  const tangential_law engine(hertz_law(pair.effective_modulus(), 0.01), 0.3, pair.compliance_ratio());
  for (double q : {5.0, 8.0, 11.0, 14.0, 17.0, 19.5, 20.0, 23.0, 26.0, 28.0})
    for (int steps : {3, 4, 5, 7, 10, 13, 17, 23, 31, 40}) {
      INFO("Q = " << q << ", " << steps << " steps per quarter");
      cycle_states(engine, 100.0, q, steps, {3});
    }
}

TEST_CASE("1e5 cycles", "[engine][cycling][long]") {
  // 10⁵ cycles of ±0.6 f F_z with 3 steps per quarter (1.2·10⁶ force-controlled steps and as
  // many replayed) for Hertz in each state type, every cycle run: the long run of the issue.
  const tangential_law engine(hertz_law(1.0, 1.0), 0.3, 1.5);
  const double fz = engine.law().force(0.5);
  cycle_states(engine, fz, 0.6 * 0.3 * fz, 3, {100'000});
}

TEMPLATE_LIST_TEST_CASE("1e5 cycles every law", "[engine][cycling][long]", elfric::test::all_laws) {
  // 10⁵ cycles with 3, 7 and 40 steps per quarter for the first sample of every law, each
  // state type. Some laws' steps cost 1000× Hertz's (the rounded punch and the
  // reference-depth laws solve for a(ζ) in every force evaluation), so the runs stop at the
  // first repeated cycle end (cycling::run): the rest of the 10⁵ cycles are repeats.
  using L = TestType;
  const L law = elfric::test::law_samples<L>::make().front();
  const auto lambdas = elfric::test::sample_lambdas(law);
  const double p0 = law.force(lambdas[lambdas.size() / 2]);
  const tangential_law engine(law, 0.3, 1.5);
  for (const auto& [steps, share] : long_runs<L>()) {
    INFO(law.name() << ", Q = " << share << " f P0, " << steps << " steps per quarter");
    cycle_states(engine, p0, share * 0.3 * p0, steps, {100'000, true});
  }
}

TEMPLATE_LIST_TEST_CASE("cycling every law", "[engine][cycling]", elfric::test::all_laws) {
  // 30 cycles with 3 steps per quarter and 3 cycles with 40, at Q = 0.6 f P0 and 0.97 f P0
  // (the front near the bottom of the memory), for every sample and state type; the 30 stop
  // at the first repeated cycle end (the rest would repeat it, cycling::run). Coulomb's
  // conditions at the end only (after every step in the [long] runs and the fretting cycles).
  using L = TestType;
  for (const L& law : elfric::test::law_samples<L>::make()) {
    const auto lambdas = elfric::test::sample_lambdas(law);
    const double p0 = law.force(lambdas[lambdas.size() / 2]);
    const tangential_law engine(law, 0.3, 1.5);
    for (double share : {0.6, 0.97}) {
      INFO(law.name() << ", Q = " << share << " f P0");
      const double q = share * 0.3 * p0;
      cycle_states(engine, p0, q, 3, {30, true, false});
      cycle<L, dynamic_bands>(engine, p0, q, 40, {3, false, false});
    }
  }
}
