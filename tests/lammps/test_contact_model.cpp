// SPDX-License-Identifier: MIT
// The elfric side of pair_style elfric (lammps/contact_model.hpp): materials, storage, steps against the engine driven directly.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/restitution.hpp>

#include "contact_model.hpp"

namespace el = elfric::lammps;

namespace {
constexpr double E = 2.1e11, NU = 0.3, F = 0.3, R = 0.005;

el::contact_material steel(int capacity = 16) { return el::make_material(E, NU, F, 0, capacity, true); }

std::vector<double> slot(const el::contact_material& m) {
  std::vector<double> s(el::state_doubles(m.capacity), -1.0);  // garbage until reset_state
  el::reset_state(m, s.data());
  return s;
}

struct segment {
  double zeta, dxi;
};
std::vector<segment> random_path(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> zeta(1e-7, 2e-6), dxi(-3e-7, 3e-7);
  std::vector<segment> path;
  for (int k = 0; k < n; ++k) path.push_back({zeta(rng), dxi(rng)});
  return path;
}
}  // namespace

TEST_CASE("contact material") {
  // Equal bodies: E* = E/(2(1 - nu^2)), kappa = (2 - nu)/(2(1 - nu)) (Johnson 1985, §4.2 and §7.1).
  const auto m = steel();
  CHECK(m.effective_modulus == Approx(E / (2 * (1 - NU * NU))).epsilon(1e-15));
  CHECK(m.kappa == Approx((2 - NU) / (2 * (1 - NU))).epsilon(1e-15));
  CHECK(el::make_material(E, NU, F, 1.5, 16, true).kappa == 1.5);
  // Against a rigid plane only the body's own compliance: E* = E/(1 - nu^2) (Johnson 1985, §4.2), the same kappa.
  const auto plane = el::make_material(E, NU, F, 0, 16, true, true);
  CHECK(plane.effective_modulus == Approx(E / (1 - NU * NU)).epsilon(1e-15));
  CHECK(plane.kappa == Approx((2 - NU) / (2 * (1 - NU))).epsilon(1e-15));
  const auto refused = [](auto make, const char* word) {
    try {
      make();
      FAIL("accepted");
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains(word));
    }
  };
  refused([] { el::make_material(-1, NU, F, 0, 16, true); }, "-1");
  refused([] { el::make_material(E, 0.7, F, 0, 16, true); }, "0.7");
  refused([] { el::make_material(E, NU, -0.1, 0, 16, true); }, "friction");
  refused([] { el::make_material(E, NU, F, -2, 16, true); }, "kappa");
  refused([] { el::make_material(E, NU, F, 0, 5, true); }, "capacity = 5");
}

TEST_CASE("state storage") {
  // Whole doubles, at most one more than the state needs.
  CHECK(el::state_doubles(16) * sizeof(double) >= sizeof(elfric::fixed_state<16>));
  CHECK(el::state_doubles(16) * sizeof(double) < sizeof(elfric::fixed_state<16>) + sizeof(double));
  CHECK(el::state_doubles(4) < el::state_doubles(64));
}

TEST_CASE("steps equal the engine") {
  // The facade on LAMMPS-style storage against tangential_law on its own state, bitwise.
  for (const int capacity : {4, 16, 64}) {
    const auto m = steel(capacity);
    auto s = slot(m);
    const elfric::tangential_law<elfric::hertz_law> engine(elfric::hertz_law(m.effective_modulus, R), F, m.kappa);
    elfric::dynamic_state exact;
    elfric::fixed_state<4> st4;
    elfric::fixed_state<16> st16;
    elfric::fixed_state<64> st64;
    double work = 0;
    for (const auto& step : random_path(7 + capacity, 400)) {
      const auto out = el::step_contact(m, R, s.data(), step.zeta, step.dxi);
      work += out.dissipation;
      double fx = 0, dissipation = 0;
      const auto direct = [&](auto& st) {
        engine.step(st, step.zeta, st.xi + step.dxi);
        fx = st.tangential_force;
        dissipation = st.dissipation;
      };
      if (capacity == 4) direct(st4);
      if (capacity == 16) direct(st16);
      if (capacity == 64) direct(st64);
      engine.step(exact, step.zeta, exact.xi + step.dxi);
      REQUIRE(out.tangential == fx);
      // Hertz 1882 (Johnson 1985, eq. 4.23): F_z = (4/3) E* sqrt(R) zeta^(3/2).
      REQUIRE(out.normal == Approx(4.0 / 3.0 * m.effective_modulus * std::sqrt(R) * std::pow(step.zeta, 1.5)).epsilon(1e-15));
      REQUIRE(work == Approx(dissipation).epsilon(1e-12));
    }
    const auto rep = el::report_contact(m, R, s.data());
    CHECK(rep.dissipation == Approx(work).epsilon(1e-12));
    CHECK(rep.bands <= capacity);
    // The merges' bound covers what the fixed memory lost against the exact engine.
    CHECK(std::abs(rep.tangential_force - exact.tangential_force) <= rep.error_bound + 1e-12 * F * engine.normal_force(exact));
  }
}

TEST_CASE("copied bytes continue the contact") {
  // LAMMPS moves a contact's doubles with memcpy (exchange, restart, newton reverse comm).
  const auto m = steel();
  auto whole = slot(m);
  const auto path = random_path(11, 300);
  std::vector<double> moved;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k == 150) {
      moved.assign(whole.size(), 0.0);
      std::memcpy(moved.data(), whole.data(), whole.size() * sizeof(double));
    }
    const auto a = el::step_contact(m, R, whole.data(), path[k].zeta, path[k].dxi);
    if (k >= 150) REQUIRE(el::step_contact(m, R, moved.data(), path[k].zeta, path[k].dxi).tangential == a.tangential);
  }
}

TEST_CASE("zero step and gross slip") {
  const auto m = steel();
  auto s = slot(m);
  el::step_contact(m, R, s.data(), 1e-6, 1e-8);
  const auto before = el::report_contact(m, R, s.data());
  // A zero step (what a setup force call would be) changes nothing and does no work.
  const auto same = el::step_contact(m, R, s.data(), 1e-6, 0.0);
  CHECK(same.tangential == before.tangential_force);
  CHECK(same.dissipation == 0);
  // Far beyond the stick limit f kappa zeta the contact slides: F_x = f F_z, stuck nowhere.
  const auto slide = el::step_contact(m, R, s.data(), 1e-6, 10 * F * m.kappa * 1e-6);
  CHECK(slide.tangential == Approx(F * slide.normal).epsilon(1e-14));
  CHECK(slide.dissipation > 0);
  const auto rep = el::report_contact(m, R, s.data());
  CHECK(rep.stick_level == 0);
  CHECK(rep.bands == 1);
  // Apart: the memory is cleared and no force remains.
  const auto apart = el::step_contact(m, R, s.data(), -1e-9, 0.0);
  CHECK(apart.normal == 0);
  CHECK(apart.tangential == 0);
  CHECK(el::report_contact(m, R, s.data()).bands == 0);
}

TEST_CASE("restitution damping") {
  // Tsuji et al. 1992 (Powder Technol. 71:239): F_n = F_e + alpha sqrt(M K) zeta^(1/4) zeta_dot,
  // K = (4/3) E* sqrt(R), alpha from elfric's exact e(alpha) (the value elfric chung-ooi uses).
  auto m = steel();
  CHECK(el::normal_force(m, R, 1e-6, 5.0, 0.03, 0.2) == 5.0);  // e = 1: the elastic force itself
  el::set_restitution(m, 0.5, false);
  CHECK(m.damping_alpha == elfric::tsuji_damping_for(0.5).alpha);
  CHECK(m.damping_alpha == Approx(0.481769).epsilon(1e-5));  // docs/chung_ooi.md's table
  const double K = 4.0 / 3.0 * m.effective_modulus * std::sqrt(R), M = 0.03, zeta = 1e-6, rate = 0.2;
  const double fe = K * std::pow(zeta, 1.5);
  const double damped = fe + m.damping_alpha * std::sqrt(M * K) * std::pow(zeta, 0.25) * rate;
  CHECK(el::normal_force(m, R, zeta, fe, M, rate) == Approx(damped).epsilon(1e-14));
  // Separating fast: the viscous pull exceeds F_e; 'clip' keeps the total at 0 (its own alpha).
  CHECK(el::normal_force(m, R, zeta, fe, M, -100.0) < 0);
  el::set_restitution(m, 0.5, true);
  CHECK(m.damping_alpha == elfric::tsuji_damping_for(0.5, true).alpha);
  CHECK(el::normal_force(m, R, zeta, fe, M, -100.0) == 0);
  for (const double bad : {0.0, 1.5, -0.2})
    try {
      el::set_restitution(m, bad, false);
      FAIL("accepted e = " << bad);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains("restitution e"));
    }
}
