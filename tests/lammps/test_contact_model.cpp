// SPDX-License-Identifier: MIT
// The elfric side of pair_style elfric (lammps/contact_model.hpp): materials, storage, steps against the engine driven directly.
#include <catch2/catch.hpp>

#include <array>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <new>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <elfric/history/tangential_law.hpp>
#include <elfric/history/vector_bands.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/winkler.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/restitution.hpp>

#include "contact_model.hpp"

namespace el = elfric::lammps;

// Every allocation of the test binary counted (operator new replaced), to show that a warmed-up
// exact contact steps without allocating.
namespace {
std::atomic<long> allocations{0};
}  // namespace
void* operator new(std::size_t size) {
  ++allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void* operator new(std::size_t size, const std::nothrow_t&) noexcept {
  ++allocations;
  return std::malloc(size == 0 ? 1 : size);
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }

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
/// make() must throw std::invalid_argument whose message contains `words`.
template <class Make>
void refused(Make make, const std::string& words) {
  try {
    make();
    FAIL("accepted");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains(words));
  }
}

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

TEST_CASE("force-relative merges equal the engine") {
  // pair_style elfric ... merge force_relative: the facade with force_relative_merge against
  // tangential_law with merge_rule::force_relative, bitwise, at capacities that merge on most
  // steps; the default rule on the same path ends elsewhere (the switch reaches the engine).
  const auto check = [](auto state) {
    constexpr int capacity = static_cast<int>(decltype(state.bands)::max_size());
    auto m = steel(capacity);
    const auto least = m;
    m.force_relative_merge = true;
    auto s = slot(m), s_least = slot(least);
    const elfric::tangential_law<elfric::hertz_law> engine(
        elfric::hertz_law(m.effective_modulus, R), F, m.kappa,
        elfric::history_options{.full_stack_merge = elfric::merge_rule::force_relative});
    // a loading ramp with random slips (every step pushes a band: the stack is full after N steps),
    // then the random path (falls, cuts, turning points)
    std::vector<segment> path;
    std::mt19937_64 rng(11 + capacity);
    std::uniform_real_distribution<double> dxi(-4e-9, 4e-9);
    for (int k = 1; k <= 200; ++k) path.push_back({k * 5e-9, dxi(rng)});
    for (const auto& step : random_path(11 + capacity, 400)) path.push_back(step);
    int differ = 0;  // steps where the two rules' F_x differ
    for (const auto& step : path) {
      const auto out = el::step_contact(m, R, s.data(), step.zeta, step.dxi);
      differ += el::step_contact(least, R, s_least.data(), step.zeta, step.dxi).tangential != out.tangential;
      engine.step(state, step.zeta, state.xi + step.dxi);
      REQUIRE(out.tangential == state.tangential_force);
    }
    CHECK(differ > 0);
  };
  check(elfric::fixed_state<4>{});
  check(elfric::fixed_state<16>{});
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

// ---- 2D exact memory (capacity exact): states held by handle, packed to doubles -----------------

namespace {
el::contact_material exact_steel() { return steel(el::exact_capacity); }
elfric::tangential_law<elfric::hertz_law> engine_of(const el::contact_material& m) {
  return elfric::tangential_law<elfric::hertz_law>(elfric::hertz_law(m.effective_modulus, R), F, m.kappa);
}
}  // namespace

TEST_CASE("exact capacity parsed and stored") {
  CHECK(el::parse_capacity("exact") == el::exact_capacity);
  CHECK(el::parse_capacity("16") == 16);
  for (const char* bad : {"0", "5", "exactly", "16x", ""})
    try {
      el::parse_capacity(bad);
      FAIL("accepted capacity " << bad);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains(std::string("capacity = '") + bad + "'"));
    }
  CHECK(el::state_doubles(el::exact_capacity) == 1);  // the handle
  CHECK(el::state_doubles_3d(el::exact_capacity) == 1);
  CHECK(exact_steel().capacity == el::exact_capacity);
  try {
    el::exact_store bad(1);
    FAIL("a 1D store");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("dimension = 1"));
  }
  el::exact_store flat(2), spatial(3);
  const double n[3] = {1, 0, 0};
  CHECK_THROWS_AS(flat.acquire_3d(n), std::invalid_argument);
  CHECK_THROWS_AS(spatial.acquire(), std::invalid_argument);
  CHECK_THROWS_AS(el::step_exact(exact_steel(), R, spatial, spatial.acquire_3d(n), 1e-6, 0), std::invalid_argument);
}

TEST_CASE("exact steps equal the engine's exact state") {
  // A path along which capacity 4 must merge: the exact store against tangential_law on its own
  // dynamic_state, bitwise, with error bound 0; capacity 4 on the same path reports a bound > 0.
  const auto m = exact_steel(), m4 = steel(4);
  const auto engine = engine_of(m);
  el::exact_store store(2);
  const double h = store.acquire();
  auto four = slot(m4);
  elfric::dynamic_state exact;
  std::size_t most = 0;
  double merged = 0;
  for (const auto& step : random_path(23, 2000)) {
    const auto out = el::step_exact(m, R, store, h, step.zeta, step.dxi);
    el::step_contact(m4, R, four.data(), step.zeta, step.dxi);
    const double before = exact.dissipation;
    engine.step(exact, step.zeta, exact.xi + step.dxi);
    REQUIRE(out.tangential == exact.tangential_force);
    REQUIRE(out.normal == engine.normal_force(exact));
    REQUIRE(out.dissipation == exact.dissipation - before);
    REQUIRE(el::report_exact(m, R, store, h).error_bound == 0);
    most = std::max(most, exact.bands.size());
    const auto rep4 = el::report_contact(m4, R, four.data());
    merged = std::max(merged, rep4.error_bound);
    REQUIRE(std::abs(rep4.tangential_force - exact.tangential_force) <=
            rep4.error_bound + 1e-12 * F * engine.normal_force(exact));
  }
  const auto rep = el::report_exact(m, R, store, h);
  CHECK(rep.error_bound == 0);
  CHECK(rep.bands == static_cast<double>(exact.bands.size()));
  CHECK(rep.tangential_force == exact.tangential_force);
  CHECK(most > 4);
  CHECK(merged > 0);  // capacity 4 had to merge on this path
}

TEST_CASE("exact state packed and unpacked continues bitwise") {
  // What exchange, newton's reverse communication and restart files do to an exact contact.
  const auto m = exact_steel();
  el::exact_store here(2), there(2);
  const double h = here.acquire();
  const auto path = random_path(29, 600);
  double moved = 0;
  for (std::size_t k = 0; k < path.size(); ++k) {
    if (k == 300) {
      const auto bands = el::report_exact(m, R, here, h).bands;
      std::vector<double> buf(here.packed_doubles(h));
      CHECK(buf.size() == 9 + 5 * static_cast<std::size_t>(bands));  // contact_model.hpp's layout
      CHECK(here.pack(h, buf.data()) == buf.size());
      CHECK(here.packed_size(buf.data()) == buf.size());
      std::size_t used = 0;
      moved = there.unpack(buf.data(), &used);
      CHECK(used == buf.size());
    }
    const auto a = el::step_exact(m, R, here, h, path[k].zeta, path[k].dxi);
    if (k >= 300) {
      const auto b = el::step_exact(m, R, there, moved, path[k].zeta, path[k].dxi);
      REQUIRE(b.tangential == a.tangential);
      REQUIRE(b.dissipation == a.dissipation);
    }
  }
  const double not_a_state[] = {-3, 0, 0, 0, 0, 0, 0, 0, 0};
  std::size_t used = 0;
  CHECK_THROWS_AS(there.unpack(not_a_state, &used), std::invalid_argument);
}

TEST_CASE("exact store: handles, sweep, clone, scratch steps") {
  const auto m = exact_steel();
  el::exact_store store(2);
  const double a = store.acquire(), b = store.acquire();
  CHECK(a > 0);
  CHECK(a != b);
  for (const auto& step : random_path(31, 50)) el::step_exact(m, R, store, a, step.zeta, step.dxi);
  // A setup force call steps a copy: the memory stays as it was.
  const auto before = el::report_exact(m, R, store, a);
  el::step_exact(m, R, store, a, 2e-6, 1e-7, true);
  CHECK(el::report_exact(m, R, store, a).tangential_force == before.tangential_force);
  // A handle claimed twice is cloned (newton off leaves one in both partners' lists); the clone is
  // an equal, independent state. Unclaimed states are released at the end of the sweep.
  store.begin_sweep();
  CHECK(store.claim(a));
  CHECK_FALSE(store.claim(a));
  const double c = store.clone(a);
  store.end_sweep();
  CHECK(el::report_exact(m, R, store, c).tangential_force == before.tangential_force);
  el::step_exact(m, R, store, c, 1e-6, 3e-7);
  CHECK(el::report_exact(m, R, store, a).tangential_force == before.tangential_force);
  CHECK_THROWS_AS(el::step_exact(m, R, store, b, 1e-6, 0), std::invalid_argument);  // b was released
  CHECK_THROWS_AS(store.release(0.5), std::invalid_argument);
  try {
    store.release(99);
    FAIL("released an unknown handle");
  } catch (const std::invalid_argument& e) {
    CHECK_THAT(e.what(), Catch::Contains("handle 99"));
  }
  // A released state is reused, virgin.
  const std::size_t held = store.states();
  store.release(c);
  const double d = store.acquire();
  CHECK(d == c);
  CHECK(store.states() == held);
  CHECK(el::report_exact(m, R, store, d).bands == 0);
}

TEST_CASE("warmed-up exact contact does not allocate") {
  // The bands' vector keeps its capacity: a contact walking a path again on a reused state (and
  // setup's scratch copy, once grown) allocates nothing; the first walk's growth is amortised.
  const auto m = exact_steel();
  el::exact_store store(2);
  // Reversals of decreasing amplitude at a fixed approach: every step adds a band.
  std::vector<segment> path{{1e-6, 0}};
  for (int k = 0; k < 1000; ++k) path.push_back({1e-6, (k % 2 ? -1 : 1) * 1e-8 * (1000 - k) / 1000});
  double h = store.acquire();
  const long first = allocations.load();
  double most = 0;
  for (const auto& step : path) {
    el::step_exact(m, R, store, h, step.zeta, step.dxi);
    most = std::max(most, el::report_exact(m, R, store, h).bands);
  }
  const long growth = allocations.load() - first;
  const auto bands = el::report_exact(m, R, store, h).bands;
  CHECK(growth > 0);
  CHECK(most > 500);
  CHECK(static_cast<double>(growth) <= 1 + std::ceil(std::log2(most)));  // the vector doubles: no allocation per step
  el::step_exact(m, R, store, h, path.back().zeta, 0, true);  // scratch grown
  store.release(h);
  h = store.acquire();
  const long again = allocations.load();
  for (const auto& step : path) el::step_exact(m, R, store, h, step.zeta, step.dxi);
  el::step_exact(m, R, store, h, path.back().zeta, 0, true);
  CHECK(allocations.load() == again);
  CHECK(el::report_exact(m, R, store, h).bands == bands);
}

TEST_CASE("exact 3D state equals capacity 64 until it fills, and survives packing") {
  // The exact 3D store against the fixed slot of capacity 64 on a random path (turning normal,
  // spin) that never fills 64 bands: the same engine and frame code, so bitwise equal; a state
  // packed at step 100 (15 + 6n doubles, contact_model.hpp) continues bitwise in another store.
  const auto m = exact_steel(), m64 = steel(64);
  const v3 n0{0, 0.6, 0.8}, axis{0.48, 0.6, -0.64};
  el::exact_store here(3), there(3);
  const double h = here.acquire_3d(n0.data());
  auto fixed = slot_3d(m64, n0);
  double moved = 0;
  const auto path = random_path_3d(41, 200);
  for (std::size_t k = 0; k < path.size(); ++k) {
    const v3 n = rotated(n0, axis, 0.01 * static_cast<double>(k)), spin = scaled(0.01, axis);
    if (k == 100) {
      std::vector<double> buf(here.packed_doubles(h));
      const auto bands = static_cast<std::size_t>(el::report_exact_3d(here, h).bands);
      CHECK(buf.size() == 15 + 6 * bands);
      CHECK(here.pack(h, buf.data()) == buf.size());
      std::size_t used = 0;
      moved = there.unpack(buf.data(), &used);
      CHECK(used == buf.size());
    }
    const el::contact_motion motion{n.data(), path[k].slip.data(), spin.data()};
    const auto a = el::step_exact_3d(m, R, here, h, path[k].zeta, motion);
    const auto b = step_3d(m64, fixed, path[k].zeta, n, path[k].slip, spin);
    REQUIRE(std::memcmp(&a, &b, sizeof a) == 0);
    REQUIRE(el::report_contact_3d(m64, fixed.data()).bands < 64);
    if (k >= 100) {
      const auto c = el::step_exact_3d(m, R, there, moved, path[k].zeta, motion);
      REQUIRE(std::memcmp(&a, &c, sizeof a) == 0);
    }
  }
  const auto rep = el::report_exact_3d(here, h);
  CHECK(rep.bands == el::report_contact_3d(m64, fixed.data()).bands);
  CHECK(rep.error_bound == -1);
  // A scratch step leaves the state alone.
  const v3 none{0, 0, 0}, slip{0, 1e-7, 0};
  el::step_exact_3d(m, R, here, h, 1e-6, {n0.data(), slip.data(), none.data()}, true);
  CHECK(el::report_exact_3d(here, h).tangential_force == rep.tangential_force);
}

// ---- normal laws other than Hertz: winkler on the pair's paraboloid gap ----

namespace {
// A 1 µm coating of modulus 1 GPa as a bed of springs: k_z = E_c/h (lammps/examples/impact.in's winkler).
constexpr double KZ = 1e15, KX = 8e14;

el::contact_material coated(int capacity = 16) { return el::make_winkler_material(KZ, KX, F, 0, capacity, true); }

elfric::tangential_law<elfric::winkler_law> winkler_engine(const el::contact_material& m) {
  return elfric::tangential_law<elfric::winkler_law>(
      elfric::winkler_law(elfric::local_profile::paraboloid("winkler", R), KZ, KX), F, m.kappa);
}

std::vector<segment> random_winkler_path(unsigned seed, int n) {  // approaches of the coating's scale
  auto path = random_path(seed, n);
  for (auto& s : path) s.zeta *= 10, s.dxi *= 10;
  return path;
}
}  // namespace

TEST_CASE("normal laws: every registry law accepted or refused by name") {
  CHECK(el::parse_law("hertz") == el::normal_law::hertz);
  CHECK(el::parse_law("winkler") == el::normal_law::winkler);
  // A law added to the registry must be decided here: accepted, or refused with its reason.
  for (const auto& info : elfric::law_catalogue()) {
    if (info.name == "hertz" || info.name == "winkler") continue;
    try {
      el::parse_law(std::string(info.name));
      FAIL("accepted law " << info.name);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains("law " + std::string(info.name) + " is refused: "));
    }
  }
  for (const char* bad : {"Hertz", "winkler2", ""})
    try {
      el::parse_law(bad);
      FAIL("accepted law " << bad);
    } catch (const std::invalid_argument& e) {
      CHECK_THAT(e.what(), Catch::Contains(std::string("law = '") + bad + "' is not a normal law"));
    }
}

TEST_CASE("winkler material and its refusals") {
  const auto m = coated();
  CHECK(m.law == el::normal_law::winkler);
  CHECK(m.kappa == KZ / KX);  // the registry's winkler law: κ = k_z/k_x
  refused([] { el::make_winkler_material(-1, KX, F, 0, 16, true); }, "kz = -1");
  refused([] { el::make_winkler_material(KZ, 0, F, 0, 16, true); }, "kx = 0");
  refused([] { el::make_winkler_material(KZ, KX, F, 1.2, 16, true); }, "kappa = 1.2: law winkler takes kappa = kz/kx");
  refused([] { el::make_winkler_material(KZ, KX, -1, 0, 16, true); }, "friction = -1");
  refused([] { el::make_winkler_material(KZ, KX, F, 0, 5, true); }, "capacity = 5");
  // Tsuji's damping is Hertz's: no restitution e < 1 and no clipping for a foundation.
  auto d = coated();
  refused([&] { el::set_restitution(d, 0.5, false); }, "restitution e = 0.5: Tsuji's damping");
  refused([&] { el::set_restitution(d, 1, true); }, "restitution e = 1, tension clip");
  el::set_restitution(d, 1, false);  // elastic: nothing to add
  CHECK(d.damping_alpha == 0);
  CHECK(el::normal_force(d, R, 1e-6, 2.5, 0.01, 1e-3) == 2.5);
}

TEST_CASE("winkler steps equal the engine") {
  // The facade with law winkler against tangential_law<winkler_law> (profile paraboloid of the
  // pair's R, k_z, k_x) on its own state, bitwise: fixed capacities and exact memory.
  for (const int capacity : {4, 16, el::exact_capacity}) {
    const auto m = coated(capacity);
    const auto engine = winkler_engine(m);
    el::exact_store store(2);
    const double h = store.acquire();
    std::vector<double> s(el::state_doubles(capacity == el::exact_capacity ? 4 : capacity));
    if (capacity != el::exact_capacity) el::reset_state(m, s.data());
    elfric::fixed_state<4> st4;
    elfric::fixed_state<16> st16;
    elfric::dynamic_state exact;
    for (const auto& step : random_winkler_path(31 + static_cast<unsigned>(capacity), 400)) {
      const auto out = capacity == el::exact_capacity ? el::step_exact(m, R, store, h, step.zeta, step.dxi)
                                                      : el::step_contact(m, R, s.data(), step.zeta, step.dxi);
      el::contact_force direct{};
      const auto on = [&](auto& st) {
        const double before = st.dissipation;
        engine.step(st, step.zeta, st.xi + step.dxi);
        direct = {engine.normal_force(st), st.tangential_force, st.dissipation - before};
      };
      if (capacity == 4) on(st4);
      if (capacity == 16) on(st16);
      if (capacity == el::exact_capacity) on(exact);
      REQUIRE(out.tangential == direct.tangential);
      REQUIRE(out.normal == direct.normal);
      REQUIRE(out.dissipation == direct.dissipation);
      // Elastic foundation under r²/(2R): a² = 2Rζ, F_z = πk_zRζ² (Johnson 1985, elastic foundation; docs/closed_forms.md §4).
      REQUIRE(out.normal == Approx(std::numbers::pi * KZ * R * step.zeta * step.zeta).epsilon(1e-14));
    }
    const auto rep = capacity == el::exact_capacity ? el::report_exact(m, R, store, h) : el::report_contact(m, R, s.data());
    const double stored = capacity == 4 ? engine.stored_energy(st4)
                          : capacity == 16 ? engine.stored_energy(st16) : engine.stored_energy(exact);
    CHECK(rep.stored_energy == stored);
    CHECK(rep.stored_energy > 0);
    if (capacity == el::exact_capacity) CHECK(rep.error_bound == 0);
  }
  // The law reaches the engine: Hertz of the same contact gives another force.
  auto a = slot(coated()), b = slot(steel());
  CHECK(el::step_contact(coated(), R, a.data(), 1e-6, 1e-8).normal != el::step_contact(steel(), R, b.data(), 1e-6, 1e-8).normal);
}

TEST_CASE("winkler 3D planar path equals the 2D contact") {
  // The two-component engine with winkler_law (two_component_law): normal x, slip along y, bit
  // for bit the 2D winkler contact, fixed and exact memory.
  const auto m = coated(), mx = coated(el::exact_capacity);
  const v3 n{1, 0, 0}, none{0, 0, 0};
  auto s3 = slot_3d(m, n);
  auto s2 = slot(m);
  el::exact_store flat(2), spatial(3);
  const double h2 = flat.acquire(), h3 = spatial.acquire_3d(n.data());
  for (const auto& step : random_winkler_path(5, 400)) {
    const v3 slip{0, step.dxi, 0};
    const auto a = el::step_contact(m, R, s2.data(), step.zeta, step.dxi);
    const auto b = step_3d(m, s3, step.zeta, n, slip, none);
    const auto ax = el::step_exact(mx, R, flat, h2, step.zeta, step.dxi);
    const auto bx = el::step_exact_3d(mx, R, spatial, h3, step.zeta, {n.data(), slip.data(), none.data()});
    for (const auto& [two, three] : {std::pair{a, b}, std::pair{ax, bx}}) {
      REQUIRE(three.normal == two.normal);
      REQUIRE(three.tangential[1] == -two.tangential);
      REQUIRE(three.tangential[0] == 0);
      REQUIRE(three.tangential[2] == 0);
      REQUIRE(three.dissipation == two.dissipation);
    }
  }
}
