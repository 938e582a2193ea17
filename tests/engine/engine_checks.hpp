// SPDX-License-Identifier: MIT
// What every engine test of issue 11 checks after a step: Coulomb's conditions on the traction,
// dissipation never decreasing, and the merge error bound against the exact (dynamic) engine.
#pragma once
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>

namespace elfric::test {

/// The first of Coulomb's conditions that the state breaks, or nullptr: |F_x| <= f F_z,
/// |q| <= f p everywhere, q = ±f p in the slip zone (16 radii, tolerances relative to f·p_peak
/// as in test_history_all_laws.cpp). No assertion inside, so that a loop over 10⁶ steps can
/// afford it after every step.
template <class Law, class S>
const char* coulomb_violation(const tangential_law<Law>& engine, const contact_state<S>& st) {
  const Law& law = engine.law();
  const double f = engine.friction_coefficient();
  if (!std::isfinite(st.tangential_force)) return "F_x is not finite";
  if (!(std::abs(st.tangential_force) <= f * law.force(st.lambda) * (1 + 1e-12))) return "|F_x| > f F_z";
  if (!(st.lambda > 0)) return nullptr;
  const auto zone = engine.slip(st);
  constexpr int points = 16;
  double peak = 0;
  for (int i = 0; i < points; ++i) peak = std::max(peak, law.pressure(zone.contact_radius * (i + 0.5) / points, st.lambda));
  for (int i = 0; i < points; ++i) {
    const double x = zone.contact_radius * (i + 0.5) / points;
    const double fp = f * law.pressure(x, st.lambda), q = engine.traction(st, x);
    if (!(std::abs(q) <= fp + 1e-10 * f * peak)) return "|q| > f p somewhere";
    if (zone.direction != 0 && x > zone.stick_radius * (1 + 1e-6) && !(std::abs(q - zone.direction * fp) <= 1e-8 * f * peak))
      return "q != ±f p in the slip zone";
  }
  return nullptr;
}

template <class Law, class S>
void check_coulomb(const tangential_law<Law>& engine, const contact_state<S>& st) {
  const char* violation = coulomb_violation(engine, st);
  INFO(engine.law().name() << " at lambda = " << st.lambda << ", Fz = " << engine.law().force(st.lambda)
                           << ", Fx = " << st.tangential_force << ": " << (violation ? violation : "ok"));
  REQUIRE(violation == nullptr);
}

/// One step of a path: displacement control (ζ, ξ) or force control (F_z, F_x).
struct target {
  double first, second;
};

/// The vertex actually reached, to replay a force-controlled run under displacement control.
struct reached {
  double lambda, xi, fx, error_bound;
};

}  // namespace elfric::test
