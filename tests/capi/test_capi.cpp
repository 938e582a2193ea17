// SPDX-License-Identifier: MIT
// The C API against the C++ library it wraps: bit-identical results, batch = single steps, state blocks, errors.
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/capi/elfric.h>
#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/material.hpp>

#include "capi_fixtures.hpp"

namespace {

using namespace elfric;
using namespace capi_test;

/// A random walk in (ζ, ξ) with exact coincidences: back to a turning point, back to an earlier level, zero steps.
std::vector<std::pair<double, double>> path_with_coincidences(unsigned seed, int n) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> dz(-0.4e-6, 0.5e-6), dx(-0.3e-6, 0.3e-6);
  std::vector<std::pair<double, double>> p;
  double z = 1e-6, x = 0;
  for (int i = 0; i < n; ++i) {
    switch (i % 7) {
      case 3: break;                               // a zero step
      case 5: p.push_back(p[p.size() - 2]); continue;  // back exactly to the vertex before last
      default: z = std::max(0.0, z + dz(rng)), x += dx(rng);
    }
    p.emplace_back(z, x);
  }
  return p;
}

}  // namespace

TEST_CASE("capi laws", "[capi]") {
  // Every law the C API names gives the registry's C++ values bit for bit.
  handles h;
  REQUIRE(elfric_pair_equal(E, nu, &h.pair) == ELFRIC_OK);
  const struct {
    const char *name, *text;
    std::map<std::string, std::string> params;
  } laws[] = {{"hertz", "R=0.005", {{"R", "0.005"}}},
              {"power", "c=3,n=2.5", {{"c", "3"}, {"n", "2.5"}}},
              {"cone", "theta=0.1", {{"theta", "0.1"}}},
              {"flat-punch", "a=0.001", {{"a", "0.001"}}},
              {"rounded-punch", "b=0.001,R=0.01", {{"b", "0.001"}, {"R", "0.01"}}},
              {"cylinder", "R=0.01", {{"R", "0.01"}}},
              {"cylinder", "R=0.01,d=0.02", {{"R", "0.01"}, {"d", "0.02"}}},
              {"winkler", "profile=paraboloid,R=0.01,kz=1e12,kx=8e11",
               {{"profile", "paraboloid"}, {"R", "0.01"}, {"kz", "1e12"}, {"kx", "8e11"}}}};
  for (const auto& l : laws) {
    CAPTURE(l.name, l.text);
    elfric_law* law = nullptr;
    REQUIRE(elfric_law_create(l.name, l.text, h.pair, &law) == ELFRIC_OK);
    const std::unique_ptr<elfric_law, void (*)(elfric_law*)> owner(law, elfric_law_destroy);
    const any_law cpp = make_law(l.name, l.params, steel.effective_modulus(), steel.plane_strain_lateral_compliance());
    CHECK(std::string(elfric_law_name(law)) == std::string(law_name(cpp)));
    std::visit(
        [&](const auto& ref) {
          CHECK(elfric_law_has_finite_approach(law) == (std::decay_t<decltype(ref)>::has_finite_approach ? 1 : 0));
          for (double lambda : {0.0, 1e-7, 3e-6, 2e-4}) {
            double fz, a, k, p, dfz, z;
            REQUIRE(elfric_law_force(law, lambda, &fz) == ELFRIC_OK);
            REQUIRE(elfric_law_contact_radius(law, lambda, &a) == ELFRIC_OK);
            REQUIRE(elfric_law_stiffness(law, lambda, &k) == ELFRIC_OK);
            REQUIRE(elfric_law_pressure(law, 0.3 * ref.contact_radius(lambda), lambda, &p) == ELFRIC_OK);
            REQUIRE(elfric_law_force_difference(law, lambda, 0.5 * lambda, &dfz) == ELFRIC_OK);
            REQUIRE(elfric_law_approach(law, ref.force(lambda), &z) == ELFRIC_OK);
            CHECK(fz == ref.force(lambda));
            CHECK(a == ref.contact_radius(lambda));
            CHECK(k == ref.stiffness(lambda));
            CHECK(p == ref.pressure(0.3 * ref.contact_radius(lambda), lambda));
            CHECK(dfz == force_difference(ref, lambda, 0.5 * lambda));
            CHECK(z == approach(ref, ref.force(lambda)));
          }
        },
        cpp);
  }
}

TEST_CASE("capi steps", "[capi]") {
  // Single C steps along paths with coincidences give the C++ engine's state bit for bit.
  handles h;
  make_hertz(h);
  const tangential_law engine(hertz, f, steel.compliance_ratio());
  for (unsigned seed : {1u, 2u, 3u}) {
    block st(h.engine, 8);
    fixed_state<8> ref;
    for (const auto& [z, x] : path_with_coincidences(seed, 300)) {
      elfric_step_result r;
      REQUIRE(elfric_step(h.engine, st.data(), z, x, &r) == ELFRIC_OK);
      const step_result want = engine.step(ref, z, x);
      CHECK(r.regime == static_cast<int>(want.regime));
      CHECK(r.sliding == want.sliding);
      const elfric_contact c = contact_of(h.engine, st.data());
      REQUIRE(c.tangential_force == ref.tangential_force);
      REQUIRE(c.dissipation == ref.dissipation);
      REQUIRE(c.error_bound == ref.error_bound);
      REQUIRE(c.xi == ref.xi);
      REQUIRE(c.bands == static_cast<int>(ref.bands.size()));
      const slip_zone s = engine.slip(ref);
      CHECK(c.stick_radius == s.stick_radius);
      CHECK(c.slip_direction == s.direction);
      const tangent_stiffness k = engine.stiffness(ref);
      CHECK(c.dfx_dxi_forward == k.dfx_dxi_forward);
      CHECK(c.dfx_dzeta_unloading == k.dfx_dzeta_unloading);
    }
    const double x[3] = {0, 0.5 * hertz.contact_radius(ref.lambda), 2 * hertz.contact_radius(ref.lambda)};
    double q[3], p[3];
    REQUIRE(elfric_traction(h.engine, st.data(), 3, x, q) == ELFRIC_OK);
    REQUIRE(elfric_pressure(h.engine, st.data(), 3, x, p) == ELFRIC_OK);
    for (int i = 0; i < 3; ++i) CHECK(q[i] == engine.traction(ref, x[i]));
    for (int i = 0; i < 3; ++i) CHECK(p[i] == engine.pressure(ref, x[i]));
  }
  // Normal, tangential and force steps.
  block st(h.engine, 16);
  fixed_state<16> ref;
  REQUIRE(elfric_step_normal(h.engine, st.data(), 2e-6, nullptr) == ELFRIC_OK);
  engine.step_normal(ref, 2e-6);
  REQUIRE(elfric_step_tangential(h.engine, st.data(), 1e-7, nullptr) == ELFRIC_OK);
  engine.step_tangential(ref, 1e-7);
  const double fz = hertz.force(2e-6);
  REQUIRE(elfric_step_force(h.engine, st.data(), fz, -0.2 * f * fz, nullptr) == ELFRIC_OK);
  engine.step_force(ref, fz, -0.2 * f * fz);
  CHECK(contact_of(h.engine, st.data()).tangential_force == ref.tangential_force);
  CHECK(contact_of(h.engine, st.data()).xi == ref.xi);
}

TEST_CASE("capi batch", "[capi]") {
  // One batch call over n contacts (SoA and AoS strides) leaves every block byte-identical to single steps.
  handles h;
  make_hertz(h);
  constexpr int n = 40, cap = 4;
  const std::size_t size = elfric_state_size(h.engine, cap);
  REQUIRE(size % 8 == 0);
  std::vector<double> batch(n * size / 8), single(n * size / 8);
  for (int i = 0; i < n; ++i) {
    REQUIRE(elfric_state_init(h.engine, cap, &batch[i * size / 8], size) == ELFRIC_OK);
    REQUIRE(elfric_state_init(h.engine, cap, &single[i * size / 8], size) == ELFRIC_OK);
  }
  struct host_contact {  // AoS: the host's own record per contact
    double zeta, id, xi, fx;
  };
  std::vector<host_contact> aos(n);
  std::vector<double> zeta(n), xi(n), fx(n);
  std::vector<std::vector<std::pair<double, double>>> paths;
  for (int i = 0; i < n; ++i) paths.push_back(path_with_coincidences(100 + i, 60));
  for (int t = 0; t < 60; ++t) {
    for (int i = 0; i < n; ++i) zeta[i] = paths[i][t].first, xi[i] = paths[i][t].second;
    std::size_t done = 0;
    REQUIRE(elfric_step_batch(h.engine, ELFRIC_DISPLACEMENT, n, batch.data(), 0, zeta.data(), 0, xi.data(), 0,
                              fx.data(), 0, &done) == ELFRIC_OK);
    CHECK(done == n);
    for (int i = 0; i < n; ++i) {
      REQUIRE(elfric_step(h.engine, &single[i * size / 8], zeta[i], xi[i], nullptr) == ELFRIC_OK);
      REQUIRE(fx[i] == contact_of(h.engine, &single[i * size / 8]).tangential_force);
    }
  }
  CHECK(std::memcmp(batch.data(), single.data(), n * size) == 0);
  // AoS input, force control, state stride larger than the block.
  const std::size_t stride = size + 16;
  std::vector<double> padded(n * stride / 8), one(n * stride / 8);
  for (int i = 0; i < n; ++i) {
    REQUIRE(elfric_state_init(h.engine, cap, &padded[i * stride / 8], size) == ELFRIC_OK);
    REQUIRE(elfric_state_init(h.engine, cap, &one[i * stride / 8], size) == ELFRIC_OK);
  }
  for (int t = 0; t < 20; ++t) {
    for (int i = 0; i < n; ++i) {
      const double fz = 1 + i + 0.1 * (t % 5);
      aos[i] = {fz, double(i), 0.5 * f * fz * std::sin(0.7 * t + i), 0};
    }
    REQUIRE(elfric_step_batch(h.engine, ELFRIC_FORCE, n, padded.data(), stride, &aos[0].zeta, sizeof(host_contact),
                              &aos[0].xi, sizeof(host_contact), &aos[0].fx, sizeof(host_contact),
                              nullptr) == ELFRIC_OK);
    for (int i = 0; i < n; ++i) {
      REQUIRE(elfric_step_force(h.engine, &one[i * stride / 8], aos[i].zeta, aos[i].xi, nullptr) == ELFRIC_OK);
      REQUIRE(aos[i].fx == contact_of(h.engine, &one[i * stride / 8]).tangential_force);
      CHECK(aos[i].id == i);  // the host's other fields are untouched
    }
  }
  CHECK(std::memcmp(padded.data(), one.data(), n * stride) == 0);
}

TEST_CASE("capi state blocks", "[capi]") {
  // A block is plain bytes: memcpy'd (restart, migration) it goes on identically; foreign blocks are refused.
  handles h, other;
  make_hertz(h);
  make_hertz(other, 0.25);
  CHECK(elfric_state_size(h.engine, 16) == 24 + sizeof(fixed_state<16>));
  block a(h.engine, 16);
  for (const auto& [z, x] : path_with_coincidences(7, 50)) REQUIRE(elfric_step(h.engine, a.data(), z, x, nullptr) == 0);
  std::vector<double> restart(a.storage);  // "written to a file and read back"
  REQUIRE(elfric_step(h.engine, a.data(), 2e-6, 1e-7, nullptr) == ELFRIC_OK);
  REQUIRE(elfric_step(h.engine, restart.data(), 2e-6, 1e-7, nullptr) == ELFRIC_OK);
  CHECK(std::memcmp(a.data(), restart.data(), a.bytes()) == 0);
  // Same configuration in a second engine (another process reading the restart): accepted.
  handles twin;
  make_hertz(twin);
  CHECK(elfric_state_check(twin.engine, restart.data()) == ELFRIC_OK);
  // Another f: refused, and the message says why.
  CHECK(elfric_state_check(other.engine, a.data()) == ELFRIC_BAD_STATE);
  CHECK_THAT(elfric_last_error(), Catch::Contains("another law, f, kappa or options"));
  CHECK(elfric_step(other.engine, a.data(), 1e-6, 0, nullptr) == ELFRIC_BAD_STATE);
  // Garbage, another layout version, misaligned, too small, a capacity not offered.
  require_damaged_refused(elfric_state_check, h.engine, a, ELFRIC_STATE_LAYOUT_VERSION);
  CHECK(elfric_state_check(h.engine, reinterpret_cast<unsigned char*>(a.data()) + 4) == ELFRIC_BAD_STATE);
  CHECK(elfric_state_init(h.engine, 16, a.data(), 100) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::Contains("size = 100"));
  CHECK(elfric_state_size(h.engine, 5) == 0);
  CHECK_THAT(elfric_last_error(), Catch::Equals("capacity = 5 must be one of 4, 8, 16, 32, 64"));
  CHECK(elfric_state_init(h.engine, -1, a.data(), a.bytes()) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_state_check(h.engine, nullptr) == ELFRIC_BAD_STATE);
}

TEST_CASE("capi bad input", "[capi][bad-input]") {
  // The C++ bad-input cases through the C API: a status, the C++ message, no handle written.
  elfric_pair* pair = nullptr;
  const struct {
    double e, nu;
    const char* message;
  } materials[] = {{-1, 0.3, "material: E = -1, but must be finite and > 0"},
                   {0, 0.3, "material: E = 0, but must be finite and > 0"},
                   {std::nan(""), 0.3, "material: E = nan, but must be finite and > 0"},
                   {2e11, 0.7, "material: nu = 0.7, but must be in (-1, 0.5]"},
                   {2e11, -1, "material: nu = -1, but must be in (-1, 0.5]"},
                   {2e11, std::nan(""), "material: nu = nan, but must be in (-1, 0.5]"},
                   {2e11, 0.5000001, "material: nu = 0.5000001, but must be in (-1, 0.5]"}};
  for (const auto& m : materials) {
    CHECK(elfric_pair_equal(m.e, m.nu, &pair) == ELFRIC_INVALID_ARGUMENT);
    CHECK(std::string(elfric_last_error()) == m.message);
    CHECK(pair == nullptr);
  }
  REQUIRE(elfric_pair_dissimilar(1.0, 0.3, 1.0, 0.3, &pair) == ELFRIC_OK);  // E* = 1/(2·0.91)
  const std::unique_ptr<elfric_pair, void (*)(elfric_pair*)> owner(pair, elfric_pair_destroy);
  const struct {
    const char *name, *params, *message;
  } laws[] = {{"hertz", "R=-1", "hertz: radius R = -1, but must be finite and > 0"},
              {"hertz", "R=0", "hertz: radius R = 0, but must be finite and > 0"},
              {"hertz", "R=nan", "--param R"},
              {"hertz", "R=1e", "--param R"},
              {"hertz", "", "--param R is missing"},
              {"hertz", "R=1,q=2", "--param q = '2' is not a parameter of law hertz"},
              {"nope", "", "--law = 'nope' is not a known law"},
              {"power", "c=1,n=0", "power: exponent n = 0"},
              {"power", "c=1,n=-2", "power: exponent n = -2"},
              {"cone", "theta=0", "cone: "},
              {"cone", "theta=2", "cone: "},
              {"flat-punch", "a=-3e-3", "flat-punch: radius a = -0.003"},
              {"hertz", "R", "parameters"}};
  for (const auto& l : laws) {
    CAPTURE(l.name, l.params);
    elfric_law* law = nullptr;
    CHECK(elfric_law_create(l.name, l.params, pair, &law) == ELFRIC_INVALID_ARGUMENT);
    CHECK_THAT(elfric_last_error(), Catch::Contains(l.message));
    CHECK(law == nullptr);
  }
  elfric_law* law = nullptr;
  CHECK(elfric_law_create("hertz", "R=1", nullptr, &law) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::Contains("needs the bodies"));
  CHECK(elfric_law_create(nullptr, "R=1", pair, &law) == ELFRIC_INVALID_ARGUMENT);
  CHECK(std::string(elfric_last_error()) == "name = NULL");
  CHECK(elfric_law_create("hertz", "R=1", pair, nullptr) == ELFRIC_INVALID_ARGUMENT);
  REQUIRE(elfric_law_create("hertz", "R=1", pair, &law) == ELFRIC_OK);
  const std::unique_ptr<elfric_law, void (*)(elfric_law*)> law_owner(law, elfric_law_destroy);
  double out = 7;
  CHECK(elfric_law_force(law, std::nan(""), &out) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_law_approach(law, -1, &out) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_law_force(nullptr, 1, &out) == ELFRIC_INVALID_ARGUMENT);
  CHECK(out == 7);  // nothing written on failure

  elfric_engine* engine = nullptr;
  CHECK(elfric_engine_create(law, -0.1, 1, nullptr, &engine) == ELFRIC_INVALID_ARGUMENT);
  CHECK(std::string(elfric_last_error()) ==
        "tangential law: friction coefficient f = -0.1, but must be 0 or finite and >= 2.2e-308 (a normal double)");
  CHECK(elfric_engine_create(law, 0.3, 0.0, nullptr, &engine) == ELFRIC_INVALID_ARGUMENT);
  CHECK(std::string(elfric_last_error()) ==
        "tangential law: kappa = 0, but must be finite and >= 2.2e-308 (a normal double > 0)");
  CHECK(elfric_engine_create(law, 0.3, 1e-320, nullptr, &engine) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::Contains("kappa = 1e-320"));
  const elfric_engine_options bad_merge{-1, 1, ELFRIC_MERGE_LEAST_BOUND};
  CHECK(elfric_engine_create(law, 0.3, 1, &bad_merge, &engine) == ELFRIC_INVALID_ARGUMENT);
  CHECK(engine == nullptr);
  REQUIRE(elfric_engine_create(law, 0.3, 1.0, nullptr, &engine) == ELFRIC_OK);
  const std::unique_ptr<elfric_engine, void (*)(elfric_engine*)> engine_owner(engine, elfric_engine_destroy);
  block st(engine, 4);
  REQUIRE(elfric_step_force(engine, st.data(), 1.0, 0.0, nullptr) == ELFRIC_OK);
  const std::vector<double> before(st.storage);
  CHECK(elfric_step_force(engine, st.data(), 1.0, 0.3, nullptr) == ELFRIC_MODEL_ERROR);
  CHECK(elfric_step_force(engine, st.data(), 1.0, 0.5, nullptr) == ELFRIC_MODEL_ERROR);
  CHECK_THAT(elfric_last_error(), Catch::Contains("the contact slides"));
  CHECK(elfric_step_force(engine, st.data(), std::nan(""), 0.0, nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_step(engine, st.data(), std::nan(""), 0.0, nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK(std::string(elfric_last_error()) == "step: zeta = nan, but must be finite");
  CHECK(elfric_step_tangential(engine, st.data(), std::numeric_limits<double>::infinity(), nullptr) ==
        ELFRIC_INVALID_ARGUMENT);
  CHECK(st.storage == before);  // refused steps leave the block alone
  // A batch stops at the first bad contact and says which.
  std::vector<double> two(2 * st.storage.size());
  const std::size_t size = st.storage.size() * sizeof(double);
  REQUIRE(elfric_state_init(engine, 4, two.data(), size) == ELFRIC_OK);
  REQUIRE(elfric_state_init(engine, 4, two.data() + st.storage.size(), size) == ELFRIC_OK);
  const double fz[2] = {1, 1}, fx[2] = {0.1, 0.9};
  std::size_t done = 99;
  CHECK(elfric_step_batch(engine, ELFRIC_FORCE, 2, two.data(), size, fz, 0, fx, 0, nullptr, 0, &done) ==
        ELFRIC_MODEL_ERROR);
  CHECK(done == 1);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("contact 1: force control"));
  CHECK(elfric_step_batch(engine, 7, 2, two.data(), size, fz, 0, fx, 0, nullptr, 0, &done) == ELFRIC_INVALID_ARGUMENT);
  CHECK(done == 0);
  // Displacement control for a law without a finite approach.
  elfric_law* cylinder = nullptr;
  REQUIRE(elfric_law_create("cylinder", "R=1", pair, &cylinder) == ELFRIC_OK);
  elfric_engine* cyl_engine = nullptr;
  REQUIRE(elfric_engine_create(cylinder, 0.3, 1.0, nullptr, &cyl_engine) == ELFRIC_OK);
  block cst(cyl_engine, 4);
  CHECK(elfric_step(cyl_engine, cst.data(), 1e-3, 0, nullptr) == ELFRIC_UNSUPPORTED);
  CHECK_THAT(elfric_last_error(), Catch::Contains("no finite approach"));
  CHECK(elfric_step_force(cyl_engine, cst.data(), 1.0, 0.1, nullptr) == ELFRIC_OK);
  elfric_engine_destroy(cyl_engine);
  elfric_law_destroy(cylinder);
}

TEST_CASE("capi message per thread", "[capi]") {
  // elfric_last_error is the calling thread's: a failure elsewhere does not overwrite it.
  elfric_pair* pair = nullptr;
  CHECK(elfric_pair_equal(-1, 0.3, &pair) == ELFRIC_INVALID_ARGUMENT);
  std::string other;
  std::thread([&] {
    other = elfric_last_error();
    elfric_pair* p = nullptr;
    (void)elfric_pair_equal(1, 0.7, &p);
  }).join();
  CHECK(other.empty());
  CHECK(std::string(elfric_last_error()) == "material: E = -1, but must be finite and > 0");
}
