// SPDX-License-Identifier: MIT
// The elfric side of pair_style elfric (lammps/contact_model.hpp): materials, storage, steps against the engine driven directly.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstring>
#include <random>
#include <stdexcept>
#include <vector>

#include <elfric/history/tangential_law.hpp>
#include <elfric/history/vector_bands.hpp>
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
    // p6: the tangential energy stored is the engine's own on the same (bitwise equal) state.
    const double stored = capacity == 4 ? engine.stored_energy(st4) : capacity == 16 ? engine.stored_energy(st16)
                                                                                    : engine.stored_energy(st64);
    CHECK(rep.stored_energy == stored);
    CHECK(rep.stored_energy > 0);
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

// ---- 3D: the two-component engine and its frame ----------------------------------------------

namespace {
using v3 = std::array<double, 3>;
v3 cross(const v3& a, const v3& b) { return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]}; }
double dot(const v3& a, const v3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
v3 scaled(double s, const v3& a) { return {s * a[0], s * a[1], s * a[2]}; }
v3 sum(const v3& a, const v3& b) { return {a[0] + b[0], a[1] + b[1], a[2] + b[2]}; }
/// x turned about the unit axis k by the angle (Rodrigues), computed afresh for each angle.
v3 rotated(const v3& x, const v3& k, double angle) {
  return sum(sum(scaled(std::cos(angle), x), scaled(std::sin(angle), cross(k, x))), scaled((1 - std::cos(angle)) * dot(k, x), k));
}

std::vector<double> slot_3d(const el::contact_material& m, const v3& n) {
  std::vector<double> s(el::state_doubles_3d(m.capacity), -1.0);
  el::reset_state_3d(m, s.data(), n.data());
  return s;
}
el::contact_force_3d step_3d(const el::contact_material& m, std::vector<double>& s, double zeta, const v3& n,
                             const v3& slip, const v3& spin) {
  return el::step_contact_3d(m, R, s.data(), zeta, {n.data(), slip.data(), spin.data()});
}
/// A random 3D contact path in the body frame: the normal x, slips in the tangent plane (y, z)
/// with a normal part the contact ignores, approach in (1e-7, 2e-6).
struct segment_3d {
  double zeta;
  v3 slip;
};
std::vector<segment_3d> random_path_3d(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> zeta(1e-7, 2e-6), dxi(-3e-7, 3e-7);
  std::vector<segment_3d> path;
  for (int k = 0; k < n; ++k) path.push_back({zeta(rng), {dxi(rng), dxi(rng), dxi(rng)}});
  return path;
}
}  // namespace

TEST_CASE("3D state storage") {
  // The vector state (48 N + 8 bytes of bands) in whole doubles, then the frame's t1 and n.
  for (const int capacity : {4, 16, 64}) {
    const std::size_t state = capacity == 4 ? sizeof(elfric::fixed_vector_state<4>)
                              : capacity == 16 ? sizeof(elfric::fixed_vector_state<16>)
                                               : sizeof(elfric::fixed_vector_state<64>);
    CHECK(el::state_doubles_3d(capacity) == (state + sizeof(double) - 1) / sizeof(double) + 6);
  }
  CHECK(el::state_doubles_3d(16) * sizeof(double) == 888);
}

TEST_CASE("3D planar path equals the 2D contact") {
  const auto m = steel();
  SECTION("normal x, slip along y: bit for bit") {
    const v3 n{1, 0, 0}, none{0, 0, 0};
    auto s3 = slot_3d(m, n);
    auto s2 = slot(m);
    for (const auto& step : random_path(5, 400)) {
      const auto a = el::step_contact(m, R, s2.data(), step.zeta, step.dxi);
      const auto b = step_3d(m, s3, step.zeta, n, {0, step.dxi, 0}, none);
      // 2D: force on i = F_n n - F_x t with t = z x n = y
      REQUIRE(b.normal == a.normal);
      REQUIRE(b.tangential[1] == -a.tangential);
      REQUIRE(b.tangential[0] == 0);
      REQUIRE(b.tangential[2] == 0);
      REQUIRE(b.dissipation == a.dissipation);
    }
  }
  SECTION("the pair turning in the xy plane and spinning about z: to round-off") {
    // The 2D contact's t = z x n turns with n; the 3D frame follows by tilt and mean spin.
    // 60 steps: no merges at capacity 64, so round-off cannot change which bands merge.
    const auto m64 = steel(64);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> turn(-0.2, 0.2), spin(-0.5, 0.5);
    double angle = 0.3;
    const v3 z{0, 0, 1};
    v3 n{std::cos(angle), std::sin(angle), 0};
    auto s3 = slot_3d(m64, n);
    auto s2 = slot(m64);
    for (const auto& step : random_path(9, 60)) {
      angle += turn(rng);
      n = {std::cos(angle), std::sin(angle), 0};
      const v3 t = cross(z, n);
      const auto a = el::step_contact(m64, R, s2.data(), step.zeta, step.dxi);
      const auto b = step_3d(m64, s3, step.zeta, n, sum(scaled(step.dxi, t), scaled(2e-7, n)), {0, 0, spin(rng)});
      const double scale = F * a.normal;
      for (int k = 0; k < 3; ++k) REQUIRE(std::abs(b.tangential[k] + a.tangential * t[k]) <= 1e-13 * scale);
      REQUIRE(b.dissipation == Approx(a.dissipation).epsilon(1e-12).margin(1e-25));
      REQUIRE(el::report_contact_3d(m64, s3.data()).bands < 64);  // never full: nothing merged
    }
  }
}

TEST_CASE("3D rigid rotation of the pair") {
  // The same body-frame path, once at rest and once with the whole pair turning about a fixed
  // axis at a constant rate (0.3 rad and 1e-4 rad per step): the forces turn with the pair, the
  // friction work is the same. 60 steps at capacity 64: no merges.
  const auto m = steel(64);
  const v3 n0{1, 0, 0}, none{0, 0, 0};
  const v3 axis{0.48, 0.6, 0.64};  // unit, not along n
  const auto path = random_path_3d(21, 60);
  for (const double rate : {0.3, 1e-4}) {
    auto rest = slot_3d(m, n0);
    auto moving = slot_3d(m, n0);
    double work_rest = 0, work_moving = 0;
    for (std::size_t k = 0; k < path.size(); ++k) {
      const double angle = rate * static_cast<double>(k + 1);
      const auto a = step_3d(m, rest, path[k].zeta, n0, path[k].slip, none);
      const auto b = step_3d(m, moving, path[k].zeta, rotated(n0, axis, angle), rotated(path[k].slip, axis, angle),
                             scaled(rate, axis));
      work_rest += a.dissipation, work_moving += b.dissipation;
      const v3 expected = rotated({a.tangential[0], a.tangential[1], a.tangential[2]}, axis, angle);
      REQUIRE(b.normal == a.normal);
      for (int i = 0; i < 3; ++i) REQUIRE(std::abs(b.tangential[i] - expected[i]) <= 1e-12 * F * a.normal);
      REQUIRE(el::report_contact_3d(m, moving.data()).bands < 64);  // never full: nothing merged
    }
    CHECK(work_rest > 0);
    CHECK(work_moving == Approx(work_rest).epsilon(1e-12));
  }
}

TEST_CASE("3D copied bytes, zero step, report") {
  const auto m = steel();
  const v3 n{0, 0.6, 0.8}, none{0, 0, 0};
  auto whole = slot_3d(m, n);
  const auto path = random_path_3d(13, 200);
  std::vector<double> moved;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k == 100) moved = whole;  // what the history fix's exchange and restart do: the bytes
    const auto a = step_3d(m, whole, path[k].zeta, n, path[k].slip, {1e-3, 0, 0});
    if (k >= 100) {
      const auto b = step_3d(m, moved, path[k].zeta, n, path[k].slip, {1e-3, 0, 0});
      REQUIRE(std::memcmp(&a, &b, sizeof a) == 0);
    }
  }
  const auto before = el::report_contact_3d(m, whole.data());
  CHECK(before.stored_energy == -1);  // not available in 3D
  // A zero step (a setup force call) does no work and keeps the force.
  const auto same = step_3d(m, whole, path.back().zeta, n, none, none);
  CHECK(same.dissipation == 0);
  CHECK(std::hypot(same.tangential[0], same.tangential[1], same.tangential[2]) ==
        Approx(before.tangential_force).epsilon(1e-14));
  CHECK(before.bands >= 1);
  CHECK(before.bands <= 16);
  CHECK(before.stick_level == -1);
  CHECK(before.error_bound == -1);
  // Far beyond the stick limit: gross slip, |F_t| = f F_z, along the slip (against it on a).
  const auto slide = step_3d(m, whole, 1e-6, n, {0, 8 * F * m.kappa * 1e-6, -6 * F * m.kappa * 1e-6}, none);
  CHECK(std::hypot(slide.tangential[0], slide.tangential[1], slide.tangential[2]) == Approx(F * slide.normal).epsilon(1e-12));
  CHECK(slide.tangential[1] / slide.tangential[2] == Approx(-8.0 / 6.0).epsilon(1e-12));
  CHECK(slide.tangential[1] < 0);
  // A frame that is not orthonormal is refused with a message, not a silent step.
  whole[whole.size() - 1] = 2;
  CHECK_THROWS_AS(step_3d(m, whole, 1e-6, n, none, none), std::invalid_argument);
}
