// SPDX-License-Identifier: MIT
// The C API's two-component form against the C++ vector engine it wraps: bit-identical states,
// batch = single steps, vector blocks as their own kind, refusals that name the parameter.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/capi/elfric.h>
#include <elfric/history/vector_frame.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/models/law_registry.hpp>

#include "capi_fixtures.hpp"

namespace {

using namespace elfric;
using namespace capi_test;

constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();

struct vertex {
  double zeta, x, y;
};

/// Loading while ξ turns (a band per step: capacity 4 merges), a zero step, a partial-slip circular
/// orbit, a gross-slip orbit, a return exactly to a turning point, a separation and a new contact.
std::vector<vertex> vector_path() {
  std::vector<vertex> p;
  for (int k = 1; k <= 30; ++k) p.push_back({k * 2e-6 / 30, 0.01e-6 * std::cos(k), 0.01e-6 * std::sin(k)});
  p.push_back(p.back());
  p.push_back({2e-6, 0, 0});
  for (double r : {0.1e-6, 1e-6})
    for (int k = 1; k <= 2 * 48; ++k) {
      const double t = 2 * M_PI * k / 48;
      p.push_back({2e-6, r * (std::cos(t) - 1), r * std::sin(t)});
    }
  const vertex turn{1.8e-6, 0.2e-6, -0.1e-6};
  p.insert(p.end(), {turn, {1.9e-6, 0.05e-6, 0.1e-6}, turn, turn, {1.5e-6, 0.3e-6, 0}});
  p.insert(p.end(), {{-1e-7, 0.3e-6, 0.1e-6}, {1e-6, 0.35e-6, 0.15e-6}, {1.2e-6, 0.4e-6, 0.1e-6}});
  return p;
}

block vector_block(const elfric_engine* e, int capacity) {
  return block(e, capacity, elfric_vector_state_size, elfric_vector_state_init);
}

elfric_vector_contact vector_contact_of(const elfric_engine* e, const void* st) {
  elfric_vector_contact c{};
  REQUIRE(elfric_vector_contact_get(e, st, &c) == ELFRIC_OK);
  return c;
}

/// What a path went through: the regimes of its steps and the most bands held.
struct coverage {
  bool regime[4] = {};
  int most_bands = 0;
};

/// Steps the C block and the C++ state along `path`, requiring the same result, contact and bytes at every vertex.
template <class Engine, class State>
coverage follow(const elfric_engine* c_engine, block& st, const Engine& engine, State& ref,
                const std::vector<vertex>& path) {
  coverage seen;
  for (const vertex& v : path) {
    CAPTURE(v.zeta, v.x, v.y);
    elfric_vector_step_result r;
    REQUIRE(elfric_vector_step(c_engine, st.data(), v.zeta, v.x, v.y, &r) == ELFRIC_OK);
    const vector_step_result want = engine.step(ref, v.zeta, vec2{v.x, v.y});
    CHECK(r.regime == static_cast<int>(want.regime));
    CHECK(r.sliding_x == want.sliding.x);
    CHECK(r.sliding_y == want.sliding.y);
    const elfric_vector_contact c = vector_contact_of(c_engine, st.data());
    CHECK(c.lambda == ref.lambda);
    CHECK(c.xi_x == ref.xi.x);
    CHECK(c.xi_y == ref.xi.y);
    CHECK(c.normal_force == engine.normal_force(ref));
    CHECK(c.tangential_force_x == ref.tangential_force.x);
    CHECK(c.tangential_force_y == ref.tangential_force.y);
    CHECK(c.dissipation == ref.dissipation);
    CHECK(c.bands == static_cast<int>(ref.bands.size()));
    REQUIRE(same_payload(st, ref));
    seen.regime[r.regime] = true;
    seen.most_bands = std::max(seen.most_bands, c.bands);
  }
  return seen;
}

const contact_frame lab{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
/// lab tilted by `a` about t1, its tangent basis then turned by `b` about the new normal.
contact_frame tilted(double a, double b) {
  const double ca = std::cos(a), sa = std::sin(a), cb = std::cos(b), sb = std::sin(b);
  return {{cb, sb * ca, sb * sa}, {-sb, cb * ca, cb * sa}, {0, -sa, ca}};
}
std::vector<double> rows_of(const contact_frame& fr) {
  return {fr.t1[0], fr.t1[1], fr.t1[2], fr.t2[0], fr.t2[1], fr.t2[2], fr.n[0], fr.n[1], fr.n[2]};
}

}  // namespace

TEST_CASE("capi vector steps", "[capi][vector]") {
  // Every capacity (4 merges on the orbits), dissipation tracked or not: the C++ engine's bytes.
  for (int track : {1, 0}) {
    handles h;
    make_hertz(h, f, track);
    const vector_tangential_law engine(hertz, f, steel.compliance_ratio(), track != 0);
    block b4 = vector_block(h.engine, 4), b16 = vector_block(h.engine, 16), b64 = vector_block(h.engine, 64);
    fixed_vector_state<4> r4;
    fixed_vector_state<16> r16;
    fixed_vector_state<64> r64;
    CHECK(follow(h.engine, b4, engine, r4, vector_path()).most_bands == 4);  // full: merging
    follow(h.engine, b16, engine, r16, vector_path());
    const coverage all = follow(h.engine, b64, engine, r64, vector_path());
    for (int regime = ELFRIC_STUCK; regime <= ELFRIC_SEPARATED; ++regime) CHECK(all.regime[regime]);
    CHECK(all.most_bands > 16);
  }
}

TEST_CASE("capi vector other law", "[capi][vector]") {
  // The dispatch over laws: a power law through the registry.
  handles h;
  REQUIRE(elfric_pair_equal(E, nu, &h.pair) == ELFRIC_OK);
  REQUIRE(elfric_law_create("power", "c=3e10,n=1.7", h.pair, &h.law) == ELFRIC_OK);
  REQUIRE(elfric_engine_create(h.law, f, 0.8, nullptr, &h.engine) == ELFRIC_OK);
  const any_law law = make_law("power", {{"c", "3e10"}, {"n", "1.7"}}, steel.effective_modulus());
  const vector_tangential_law engine(std::get<power_law>(law), f, 0.8);
  block st = vector_block(h.engine, 8);
  fixed_vector_state<8> ref;
  follow(h.engine, st, engine, ref, vector_path());
}

TEST_CASE("capi vector twist tilt", "[capi][vector]") {
  // Twist and tilt rotate the block's memory as twist_memory and tilt_memory do; stepping goes on identically.
  handles h;
  make_hertz(h);
  const vector_tangential_law engine(hertz, f, steel.compliance_ratio());
  block st = vector_block(h.engine, 16);
  fixed_vector_state<16> ref;
  std::vector<vertex> path = vector_path();
  path.resize(60);
  follow(h.engine, st, engine, ref, path);
  REQUIRE(elfric_vector_twist(h.engine, st.data(), 0.7) == ELFRIC_OK);
  twist_memory(ref, 0.7);
  REQUIRE(same_payload(st, ref));
  const std::vector<double> from = rows_of(lab), to = rows_of(tilted(0.2, 0.5));
  const std::vector<double> untilted(st.storage);
  REQUIRE(elfric_vector_tilt(h.engine, st.data(), from.data(), to.data()) == ELFRIC_OK);
  tilt_memory(ref, lab, tilted(0.2, 0.5));
  REQUIRE(same_payload(st, ref));
  CHECK(st.storage != untilted);
  follow(h.engine, st, engine, ref, {{2e-6, 0.1e-6, 0.2e-6}, {1.7e-6, -0.1e-6, 0}});
}

TEST_CASE("capi vector state blocks", "[capi][vector]") {
  // Plain bytes: memcpy'd they go on identically; the size is the header and fixed_vector_state<N>.
  handles h, other;
  make_hertz(h);
  make_hertz(other, 0.25);
  CHECK(elfric_vector_state_size(h.engine, 4) == 24 + sizeof(fixed_vector_state<4>));
  CHECK(elfric_vector_state_size(h.engine, 8) == 24 + sizeof(fixed_vector_state<8>));
  CHECK(elfric_vector_state_size(h.engine, 16) == 24 + sizeof(fixed_vector_state<16>));
  CHECK(elfric_vector_state_size(h.engine, 32) == 24 + sizeof(fixed_vector_state<32>));
  CHECK(elfric_vector_state_size(h.engine, 64) == 24 + sizeof(fixed_vector_state<64>));
  // docs/c_api.md's table: 48N + 96 bytes
  for (const auto& [capacity, bytes] : {std::pair{4, 288}, {8, 480}, {16, 864}, {32, 1632}, {64, 3168}})
    CHECK(elfric_vector_state_size(h.engine, capacity) == std::size_t(bytes));
  block a = vector_block(h.engine, 16);
  for (const vertex& v : vector_path()) REQUIRE(elfric_vector_step(h.engine, a.data(), v.zeta, v.x, v.y, nullptr) == 0);
  std::vector<double> restart(a.storage);
  REQUIRE(elfric_vector_step(h.engine, a.data(), 2e-6, 1e-7, 2e-7, nullptr) == ELFRIC_OK);
  REQUIRE(elfric_vector_step(h.engine, restart.data(), 2e-6, 1e-7, 2e-7, nullptr) == ELFRIC_OK);
  CHECK(std::memcmp(a.data(), restart.data(), a.bytes()) == 0);
  handles twin;
  make_hertz(twin);
  CHECK(elfric_vector_state_check(twin.engine, restart.data()) == ELFRIC_OK);
  CHECK(elfric_vector_state_check(other.engine, a.data()) == ELFRIC_BAD_STATE);
  CHECK_THAT(elfric_last_error(), Catch::Contains("another law, f, kappa or options"));
  require_damaged_refused(elfric_vector_state_check, h.engine, a, ELFRIC_VECTOR_STATE_LAYOUT_VERSION);
}

TEST_CASE("capi vector kinds", "[capi][vector]") {
  // A scalar block to a vector function, and a vector block to a scalar one: ELFRIC_BAD_STATE, named.
  handles h;
  make_hertz(h);
  block scalar(h.engine, 16), vector = vector_block(h.engine, 16);
  const std::vector<double> scalar_before(scalar.storage), vector_before(vector.storage);
  const std::string to_vector = "state: a scalar block (made by elfric_state_init), but this function takes a "
                                "two-component (vector) block (made by elfric_vector_state_init)";
  const std::string to_scalar = "state: a two-component (vector) block (made by elfric_vector_state_init), but "
                                "this function takes a scalar block (made by elfric_state_init)";
  const std::vector<double> frame = rows_of(lab);
  elfric_vector_contact vc;
  const double zero = 0;
  std::size_t done = 9;
  CHECK(elfric_vector_state_check(h.engine, scalar.data()) == ELFRIC_BAD_STATE);
  CHECK(elfric_last_error() == to_vector);
  CHECK(elfric_vector_step(h.engine, scalar.data(), 1e-6, 0, 0, nullptr) == ELFRIC_BAD_STATE);
  CHECK(elfric_last_error() == to_vector);
  CHECK(elfric_vector_contact_get(h.engine, scalar.data(), &vc) == ELFRIC_BAD_STATE);
  CHECK(elfric_vector_twist(h.engine, scalar.data(), 0.1) == ELFRIC_BAD_STATE);
  CHECK(elfric_vector_tilt(h.engine, scalar.data(), frame.data(), frame.data()) == ELFRIC_BAD_STATE);
  CHECK(elfric_vector_step_batch(h.engine, 1, scalar.data(), 0, &zero, 0, &zero, 0, &zero, 0, nullptr, 0, nullptr, 0,
                                 &done) == ELFRIC_BAD_STATE);
  CHECK(elfric_last_error() == to_vector);
  CHECK(done == 0);
  elfric_contact c;
  CHECK(elfric_state_check(h.engine, vector.data()) == ELFRIC_BAD_STATE);
  CHECK(elfric_last_error() == to_scalar);
  CHECK(elfric_step(h.engine, vector.data(), 1e-6, 0, nullptr) == ELFRIC_BAD_STATE);
  CHECK(elfric_contact_get(h.engine, vector.data(), &c) == ELFRIC_BAD_STATE);
  CHECK(elfric_step_batch(h.engine, ELFRIC_DISPLACEMENT, 1, vector.data(), 0, &zero, 0, &zero, 0, nullptr, 0, &done) ==
        ELFRIC_BAD_STATE);
  CHECK_THAT(elfric_last_error(), Catch::EndsWith(to_scalar));
  CHECK(scalar.storage == scalar_before);
  CHECK(vector.storage == vector_before);
}

TEST_CASE("capi vector batch", "[capi][vector]") {
  // SoA and AoS batches leave every block byte-identical to single steps; F is the state's.
  handles h;
  make_hertz(h);
  constexpr int n = 24, cap = 8;
  const std::size_t size = elfric_vector_state_size(h.engine, cap), stride = size + 16;
  REQUIRE(size % 8 == 0);
  std::vector<double> soa(n * size / 8), aos_states(n * stride / 8), single(n * size / 8);
  for (int i = 0; i < n; ++i) {
    REQUIRE(elfric_vector_state_init(h.engine, cap, &soa[i * size / 8], size) == ELFRIC_OK);
    REQUIRE(elfric_vector_state_init(h.engine, cap, &aos_states[i * stride / 8], size) == ELFRIC_OK);
    REQUIRE(elfric_vector_state_init(h.engine, cap, &single[i * size / 8], size) == ELFRIC_OK);
  }
  struct host_contact {  // the host's own record per contact
    double xi_y, zeta, id, xi_x, fy, fx;
  };
  std::vector<host_contact> aos(n);
  std::vector<double> zeta(n), xi_x(n), xi_y(n), fx(n), fy(n);
  const std::vector<vertex> path = vector_path();
  for (std::size_t t = 0; t < path.size(); ++t) {
    for (int i = 0; i < n; ++i) {
      const vertex& v = path[(t + 5 * i) % path.size()];  // every contact at its own point of the path
      zeta[i] = v.zeta, xi_x[i] = v.x * (1 + 0.1 * i), xi_y[i] = v.y;
      aos[i] = {xi_y[i], zeta[i], double(i), xi_x[i], 0, 0};
    }
    std::size_t done = 0;
    REQUIRE(elfric_vector_step_batch(h.engine, n, soa.data(), 0, zeta.data(), 0, xi_x.data(), 0, xi_y.data(), 0,
                                     fx.data(), 0, fy.data(), 0, &done) == ELFRIC_OK);
    CHECK(done == n);
    const std::size_t s = sizeof(host_contact);
    REQUIRE(elfric_vector_step_batch(h.engine, n, aos_states.data(), stride, &aos[0].zeta, s, &aos[0].xi_x, s,
                                     &aos[0].xi_y, s, &aos[0].fx, s, &aos[0].fy, s, nullptr) == ELFRIC_OK);
    for (int i = 0; i < n; ++i) {
      REQUIRE(elfric_vector_step(h.engine, &single[i * size / 8], zeta[i], xi_x[i], xi_y[i], nullptr) == ELFRIC_OK);
      const elfric_vector_contact c = vector_contact_of(h.engine, &single[i * size / 8]);
      REQUIRE(fx[i] == c.tangential_force_x);
      REQUIRE(fy[i] == c.tangential_force_y);
      REQUIRE(aos[i].fx == c.tangential_force_x);
      REQUIRE(aos[i].fy == c.tangential_force_y);
      CHECK(aos[i].id == i);  // the host's other fields are untouched
      REQUIRE(std::memcmp(&aos_states[i * stride / 8], &single[i * size / 8], size) == 0);
    }
  }
  CHECK(std::memcmp(soa.data(), single.data(), n * size) == 0);
  // No outputs wanted, and n = 0 with NULL arrays.
  std::size_t done = 9;
  REQUIRE(elfric_vector_step_batch(h.engine, n, soa.data(), 0, zeta.data(), 0, xi_x.data(), 0, xi_y.data(), 0, nullptr,
                                   0, nullptr, 0, &done) == ELFRIC_OK);
  CHECK(done == n);
  REQUIRE(elfric_vector_step_batch(h.engine, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0,
                                   &done) == ELFRIC_OK);
  CHECK(done == 0);
}

TEST_CASE("capi vector batch failure", "[capi][vector]") {
  // A bad contact stops the batch: the ones before it are stepped, it and the later ones are not.
  handles h;
  make_hertz(h);
  const std::size_t size = elfric_vector_state_size(h.engine, 4);
  std::vector<double> states(3 * size / 8);
  for (int i = 0; i < 3; ++i) REQUIRE(elfric_vector_state_init(h.engine, 4, &states[i * size / 8], size) == ELFRIC_OK);
  const std::vector<double> virgin(states);
  const double zeta[3] = {1e-6, 1e-6, 1e-6}, xi_x[3] = {1e-8, 1e-8, 1e-8}, xi_y[3] = {0, not_a_number, 0};
  double fx[3] = {7, 7, 7}, fy[3] = {7, 7, 7};
  std::size_t done = 99;
  CHECK(elfric_vector_step_batch(h.engine, 3, states.data(), 0, zeta, 0, xi_x, 0, xi_y, 0, fx, 0, fy, 0, &done) ==
        ELFRIC_INVALID_ARGUMENT);
  CHECK(done == 1);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("contact 1: displacement control: xi_y = nan, but must be finite"));
  CHECK(std::memcmp(&states[size / 8], &virgin[size / 8], 2 * size) == 0);  // contacts 1 and 2 untouched
  CHECK(std::memcmp(states.data(), virgin.data(), size) != 0);              // contact 0 stepped
  CHECK(fx[1] == 7);
  CHECK(fy[2] == 7);
  // A block of another capacity in the middle.
  REQUIRE(elfric_vector_state_init(h.engine, 8, &states[size / 8], 2 * size) == ELFRIC_OK);
  const double ok[3] = {0, 0, 0};
  CHECK(elfric_vector_step_batch(h.engine, 3, states.data(), size, zeta, 0, xi_x, 0, ok, 0, fx, 0, fy, 0, &done) ==
        ELFRIC_BAD_STATE);
  CHECK(done == 1);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("contact 1: state: capacity 8, but contact 0 has 4"));
}

TEST_CASE("capi vector bad input", "[capi][vector][bad-input]") {
  // Each refusal: the status, a message naming the parameter and its value, the block unchanged.
  handles h;
  make_hertz(h);
  block st = vector_block(h.engine, 4);
  REQUIRE(elfric_vector_step(h.engine, st.data(), 2e-6, 1e-7, 0, nullptr) == ELFRIC_OK);
  const std::vector<double> before(st.storage);
  const std::string finite = ", but must be finite";
  CHECK(elfric_vector_step(h.engine, st.data(), not_a_number, 0, 0, nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == "displacement control: zeta = nan" + finite);
  CHECK(elfric_vector_step(h.engine, st.data(), inf, 0, 0, nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == "displacement control: zeta = inf" + finite);
  CHECK(elfric_vector_step(h.engine, st.data(), 1e-6, -inf, 0, nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("displacement control: xi_x = -inf" + finite));
  CHECK(elfric_vector_step(h.engine, st.data(), 1e-6, 0, not_a_number, nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("displacement control: xi_y = nan" + finite));
  CHECK(elfric_vector_twist(h.engine, st.data(), not_a_number) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == "twist_memory: angle = nan" + finite);
  // Frames: NULL, not orthonormal, left-handed, non-finite, a normal turned over.
  const std::vector<double> good = rows_of(lab);
  std::vector<double> skew = good, left = good, nonfinite = good;
  skew[3] = 0.1;              // t2 = (0.1, 1, 0)
  left[8] = -1;               // n = -(t1 x t2)
  nonfinite[4] = not_a_number;
  CHECK(elfric_vector_tilt(h.engine, st.data(), nullptr, good.data()) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == std::string("from = NULL"));
  CHECK(elfric_vector_tilt(h.engine, st.data(), good.data(), nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == std::string("to = NULL"));
  CHECK(elfric_vector_tilt(h.engine, st.data(), skew.data(), good.data()) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("tilt_rotation: from frame = 0.1") &&
                                      Catch::Contains("orthonormal right-handed"));
  CHECK(elfric_vector_tilt(h.engine, st.data(), good.data(), left.data()) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("tilt_rotation: to frame = 2"));
  CHECK(elfric_vector_tilt(h.engine, st.data(), good.data(), nonfinite.data()) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("tilt_rotation: to frame = nan"));
  const std::vector<double> flipped = rows_of({{1, 0, 0}, {0, -1, 0}, {0, 0, -1}});
  CHECK(elfric_vector_tilt(h.engine, st.data(), good.data(), flipped.data()) == ELFRIC_MODEL_ERROR);
  CHECK_THAT(elfric_last_error(), Catch::Contains("180 degrees"));
  // NULL handles and outputs, capacities not offered, a block too small.
  elfric_vector_contact c{};
  c.bands = 77;
  CHECK(elfric_vector_step(nullptr, st.data(), 1e-6, 0, 0, nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == std::string("engine = NULL"));
  CHECK(elfric_vector_step(h.engine, nullptr, 1e-6, 0, 0, nullptr) == ELFRIC_BAD_STATE);
  CHECK(elfric_last_error() == std::string("state = NULL"));
  CHECK(elfric_vector_contact_get(h.engine, st.data(), nullptr) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == std::string("out = NULL"));
  CHECK(elfric_vector_contact_get(nullptr, st.data(), &c) == ELFRIC_INVALID_ARGUMENT);
  CHECK(c.bands == 77);  // nothing written on failure
  CHECK(elfric_vector_twist(h.engine, nullptr, 0.1) == ELFRIC_BAD_STATE);
  CHECK(elfric_vector_state_check(h.engine, static_cast<unsigned char*>(st.data()) + 4) == ELFRIC_BAD_STATE);
  CHECK_THAT(elfric_last_error(), Catch::Contains("not 8-byte aligned"));
  for (int capacity : {0, 5, 128, -4}) {
    CHECK(elfric_vector_state_size(h.engine, capacity) == 0);
    CHECK(elfric_last_error() == "capacity = " + std::to_string(capacity) + " must be one of 4, 8, 16, 32, 64");
    CHECK(elfric_vector_state_init(h.engine, capacity, st.data(), st.bytes()) == ELFRIC_INVALID_ARGUMENT);
  }
  CHECK(elfric_vector_state_size(nullptr, 16) == 0);
  CHECK(elfric_vector_state_init(h.engine, 16, st.data(), 100) == ELFRIC_INVALID_ARGUMENT);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("size = 100, but a capacity-16 two-component (vector) state needs"));
  CHECK(elfric_vector_state_init(h.engine, 4, nullptr, 1000) == ELFRIC_INVALID_ARGUMENT);
  const double zero = 0;
  std::size_t done = 9;
  CHECK(elfric_vector_step_batch(h.engine, 1, st.data(), 0, &zero, 0, nullptr, 0, &zero, 0, nullptr, 0, nullptr, 0,
                                 &done) == ELFRIC_INVALID_ARGUMENT);
  CHECK(elfric_last_error() == std::string("xi_x = NULL"));
  CHECK(done == 0);
  CHECK(st.storage == before);
}

TEST_CASE("capi vector unsupported", "[capi][vector]") {
  // Laws without two components (2D, by half-width or with a reference depth), and a merging engine.
  handles h;
  REQUIRE(elfric_pair_equal(E, nu, &h.pair) == ELFRIC_OK);
  for (const char* params : {"R=0.01", "R=0.01,d=0.02"}) {
    elfric_law* law = nullptr;
    REQUIRE(elfric_law_create("cylinder", params, h.pair, &law) == ELFRIC_OK);
    elfric_engine* engine = nullptr;
    REQUIRE(elfric_engine_create(law, f, 1.0, nullptr, &engine) == ELFRIC_OK);
    std::vector<double> storage(64);
    CHECK(elfric_vector_state_size(engine, 4) == 0);
    CHECK(elfric_last_error() == std::string("two tangential components: law cylinder is not axisymmetric (3D) with "
                                             "a finite approach; the vector form needs one"));
    CHECK(elfric_vector_state_init(engine, 4, storage.data(), storage.size() * 8) == ELFRIC_UNSUPPORTED);
    CHECK(elfric_vector_step(engine, storage.data(), 1e-6, 0, 0, nullptr) == ELFRIC_UNSUPPORTED);
    CHECK(elfric_vector_step_batch(engine, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0,
                                   nullptr) == ELFRIC_UNSUPPORTED);
    elfric_engine_destroy(engine);
    elfric_law_destroy(law);
  }
  handles merging;
  make_hertz(merging, f, 1, 1e-3);
  CHECK(elfric_vector_state_size(merging.engine, 16) == 0);
  CHECK_THAT(elfric_last_error(), Catch::StartsWith("two tangential components: engine merge_tolerance = 0.001"));
  std::vector<double> storage(1000);
  CHECK(elfric_vector_state_init(merging.engine, 16, storage.data(), storage.size() * 8) == ELFRIC_UNSUPPORTED);
  // The vector engine has no merge rule either: an engine with force_relative is refused the same way.
  handles relative;
  make_hertz(relative, f, 1, 0, ELFRIC_MERGE_FORCE_RELATIVE);
  CHECK(elfric_vector_state_size(relative.engine, 16) == 0);
  CHECK(elfric_last_error() ==
        std::string("two tangential components: engine full_stack_merge = ELFRIC_MERGE_FORCE_RELATIVE (1), but "
                    "the vector engine has no merge rule (a full block merges its cheapest pair); create the "
                    "engine with ELFRIC_MERGE_LEAST_BOUND"));
  CHECK(elfric_vector_state_init(relative.engine, 16, storage.data(), storage.size() * 8) == ELFRIC_UNSUPPORTED);
  CHECK(elfric_vector_step(relative.engine, storage.data(), 1e-6, 0, 0, nullptr) == ELFRIC_UNSUPPORTED);
  CHECK(elfric_vector_step_batch(relative.engine, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0, nullptr, 0,
                                 nullptr, 0, nullptr) == ELFRIC_UNSUPPORTED);
}

TEST_CASE("capi vector collinear", "[capi][vector]") {
  // Along x the vector functions give the scalar functions' F_x and dissipation (docs/c_api.md).
  handles h;
  make_hertz(h);
  for (int capacity : {4, 64}) {
    block scalar(h.engine, capacity), vector = vector_block(h.engine, capacity);
    for (const vertex& v : vector_path()) {
      REQUIRE(elfric_step(h.engine, scalar.data(), v.zeta, v.x, nullptr) == ELFRIC_OK);
      REQUIRE(elfric_vector_step(h.engine, vector.data(), v.zeta, v.x, 0, nullptr) == ELFRIC_OK);
      elfric_contact s;
      REQUIRE(elfric_contact_get(h.engine, scalar.data(), &s) == ELFRIC_OK);
      const elfric_vector_contact c = vector_contact_of(h.engine, vector.data());
      REQUIRE(c.tangential_force_x == s.tangential_force);
      REQUIRE(c.tangential_force_y == 0);
      REQUIRE(c.dissipation == s.dissipation);
      REQUIRE(c.bands == s.bands);
    }
  }
}
