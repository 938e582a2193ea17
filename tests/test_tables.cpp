// SPDX-License-Identifier: MIT
// Lookup tables: nodes against closed forms, recorded interpolation errors against random points, refinement, formats.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include <unistd.h>

#include <catch2/catch.hpp>

#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>
#include <elfric/models/material.hpp>
#include <elfric/tables/atomic_file.hpp>
#include <elfric/tables/loading_table.hpp>
#include <elfric/tables/normal_table.hpp>
#include <elfric/tables/table_format.hpp>
#include <elfric/tables/unloading_table.hpp>

using namespace elfric;

namespace {
// N, mm, MPa: steel spheres, R = 5 mm.
const double e_star = contact_pair::equal(material(210000, 0.3)).effective_modulus();
const double kappa = contact_pair::equal(material(210000, 0.3)).compliance_ratio();
constexpr double f = 0.3;
const hertz_law hertz(e_star, 5.0);

/// Cattaneo–Mindlin, independent of the engine: F_x = sign(ξ) f [F(ζ) − F(ζ − |ξ|/(fκ))].
double mindlin_loading(double zeta, double xi) {
  const double star = std::max(0.0, zeta - std::abs(xi) / (f * kappa));
  return std::copysign(f * (hertz.force(zeta) - hertz.force(star)), xi);
}
/// Masing unloading from ξ_t: F_x = F_t − 2 sign(ξ_t) f [F(ζ) − F(ζ − |ξ_t − ξ|/(2fκ))].
double mindlin_unloading(double zeta, double xi_t, double xi) {
  const double star = std::max(0.0, zeta - std::abs(xi_t - xi) / (2 * f * kappa));
  return mindlin_loading(zeta, xi_t) - std::copysign(2 * f * (hertz.force(zeta) - hertz.force(star)), xi_t - xi);
}

template <class Table, class Exact>
double worst_random_error(const Table& t, Exact exact, int samples) {
  std::mt19937_64 rng(12345);
  std::uniform_real_distribution<double> uz(t.zeta.front(), t.zeta.back()), ux(t.xi.front(), t.xi.back());
  double worst = 0;
  for (int k = 0; k < samples; ++k) {
    const double z = uz(rng), x = ux(rng);
    worst = std::max(worst, std::abs(t.tangential_force(z, x) - exact(z, x)));
  }
  return worst;
}
}  // namespace

TEST_CASE("axes: uniform and geometric nodes", "[tables]") {
  // axes: uniform and geometric nodes, bad input named
  const axis u = uniform_axis("zeta", 0, 1, 5);
  CHECK(u.nodes() == std::vector<double>{0, 0.25, 0.5, 0.75, 1});
  const axis g = geometric_axis("xi", 0, 7, 4, 2);  // intervals 1, 2, 4
  CHECK_THAT(g[1], Catch::WithinRel(1.0, 1e-15));   // expm1 forms: a few ulps
  CHECK_THAT(g[2], Catch::WithinRel(3.0, 1e-15));
  CHECK(g.back() == 7);
  CHECK(u.interval(1.0) == 3);
  CHECK(u.interval(0.3) == 1);
  CHECK_THROWS_WITH(axis("zeta", {0, 1, 1}), Catch::Contains("zeta: node = 1"));
  CHECK_THROWS_WITH(uniform_axis("xi", 1, 0, 3), Catch::Contains("xi: upper end = 0"));
  CHECK_THROWS_AS(geometric_axis("xi", 0, 1, 3, -2), invalid_parameter);
}

TEST_CASE("loading table: exact nodes", "[tables]") {
  // loading table: nodes are the exact Cattaneo-Mindlin values
  const tangential_law engine(hertz, f, kappa);
  const auto t = tabulate_loading(engine, uniform_axis("zeta", 0, 0.002, 9), uniform_axis("xi", -0.0008, 0.0008, 17));
  for (std::size_t i = 0; i < t.zeta.size(); ++i)
    for (std::size_t j = 0; j < t.xi.size(); ++j) {
      const double scale = f * hertz.force(t.zeta[i]);
      // The engine's force_difference is cancellation-free; the closed form here is the
      // plain difference, good to ~1e-15 of f·F_z.
      CHECK(std::abs(t.node_fx(i, j) - mindlin_loading(t.zeta[i], t.xi[j])) <= 1e-13 * scale);
      const double star = std::max(0.0, t.zeta[i] - std::abs(t.xi[j]) / (f * kappa));
      CHECK(std::abs(t.node_stick(i, j) - hertz.contact_radius(star)) <= 1e-13 * hertz.contact_radius(t.zeta[i]));
    }
}

TEST_CASE("loading table: error bound holds", "[tables]") {
  // loading table: the recorded error bounds the error at random points
  const tangential_law engine(hertz, f, kappa);
  for (const std::size_t n : {5u, 9u, 17u}) {
    const auto t = tabulate_loading(engine, uniform_axis("zeta", 0, 0.002, n), uniform_axis("xi", -0.0008, 0.0008, 2 * n));
    const double observed = worst_random_error(t, mindlin_loading, 20000);
    CAPTURE(n, observed, t.fx_error.absolute);
    CHECK(observed <= t.fx_error.absolute);
    CHECK(observed >= 0.5 * t.fx_error.absolute);  // and it is not a loose over-estimate
  }
  const power_law quartic(e_star, 0.01, 4);
  const tangential_law e4(quartic, f, kappa);
  const auto t4 = tabulate_loading(e4, geometric_axis("zeta", 0, 0.002, 12, 0.9), uniform_axis("xi", 0, 0.0008, 15));
  const auto exact4 = [&](double z, double x) { return branch_sample(e4, {}, z, x).fx; };
  CHECK(worst_random_error(t4, exact4, 20000) <= t4.fx_error.absolute);
}

TEST_CASE("loading table: refinement", "[tables]") {
  // loading table: refinement reaches the target error
  const tangential_law engine(hertz, f, kappa);
  for (const double target : {1e-2, 1e-3}) {
    const auto t = tabulate_loading(engine, uniform_axis("zeta", 0, 0.002, 3), uniform_axis("xi", 0, 0.0008, 3),
                                    refinement_options{target, 4097});
    CHECK(t.fx_error.relative <= target);
    CHECK(t.fx_error.relative > target / 100);  // refinement stops near the target, not far below
    CHECK(worst_random_error(t, mindlin_loading, 5000) <= t.fx_error.absolute);
  }
  CHECK_THROWS_AS(tabulate_loading(engine, uniform_axis("zeta", 0, 0.002, 3), uniform_axis("xi", 0, 0.0008, 3),
                                   refinement_options{1e-9, 65}),
                  model_error);
}

TEST_CASE("unloading table: Masing branches", "[tables]") {
  // unloading table: Masing branches at the nodes
  const tangential_law engine(hertz, f, kappa);
  const double xi_t = 0.0004;
  const auto t = tabulate_unloading(engine, uniform_axis("zeta", 0.0005, 0.002, 7), uniform_axis("xi", -xi_t, xi_t, 21), {xi_t});
  for (std::size_t i = 0; i < t.zeta.size(); ++i)
    for (std::size_t j = 0; j < t.xi.size(); ++j)
      CHECK(std::abs(t.node_fx(i, j) - mindlin_unloading(t.zeta[i], xi_t, t.xi[j])) <= 1e-12 * f * hertz.force(t.zeta[i]));
  const auto exact = [&](double z, double x) { return mindlin_unloading(z, xi_t, x); };
  CHECK(worst_random_error(t, exact, 20000) <= t.fx_error.absolute);
  CHECK_THROWS_AS(tabulate_unloading(engine, uniform_axis("zeta", 0.1, 1, 3), uniform_axis("xi", 0, 1, 3), {}),
                  invalid_parameter);
}

TEST_CASE("normal table: error bounds", "[tables]") {
  // normal table: nodes exact, recorded errors bound random points
  const auto t = tabulate_normal(hertz, uniform_axis("zeta", 0, 0.002, 11));
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> uz(0, 0.002);
  double worst = 0;
  for (int k = 0; k < 20000; ++k) {
    const double z = uz(rng);
    worst = std::max(worst, std::abs(t.force_at(z) - hertz.force(z)));
  }
  CHECK(worst <= t.force_error.absolute);
  CHECK(worst >= 0.99 * t.force_error.absolute);
  CHECK(t.force[10] == hertz.force(0.002));
}

TEST_CASE("formats: CSV round-trip and JSON", "[tables]") {
  // formats: CSV values round-trip bit for bit, header and JSON carry the error
  const tangential_law engine(hertz, f, kappa);
  const auto t = tabulate_loading(engine, uniform_axis("zeta", 0, 0.002, 4), uniform_axis("xi", -0.0008, 0.0008, 5));
  const std::string csv = to_csv(t, {"R=5", "E=210000,nu=0.3", ""});
  std::istringstream in(csv);
  std::string line;
  std::size_t row = 0;
  bool header = false;
  while (std::getline(in, line)) {
    if (line.starts_with('#')) continue;
    if (!header) {
      CHECK(line == "zeta,xi,Fx,c");
      header = true;
      continue;
    }
    double z, x, fx, c;
    char comma;
    std::istringstream(line) >> z >> comma >> x >> comma >> fx >> comma >> c;
    CHECK(z == t.zeta[row / 5]);
    CHECK(x == t.xi[row % 5]);
    CHECK(fx == t.fx[row]);
    CHECK(c == t.stick[row]);
    ++row;
  }
  CHECK(row == 20);
  CHECK_THAT(csv, Catch::Contains(fmt::format("absolute {:.3e}", t.fx_error.absolute)));
  CHECK_THAT(to_json(t, {}), Catch::Contains("\"interpolation_error\""));
  CHECK_THAT(to_c_header(t, {}, "tbl"), Catch::Contains("#define TBL_FX_ERROR"));
  CHECK_THROWS_WITH(to_c_header(t, {}, "9bad"), Catch::Contains("--name = '9bad'"));
}

TEST_CASE("atomic file: whole file or nothing", "[tables]") {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / fmt::format("elfric-atomic-{}", ::getpid());
  fs::create_directories(dir);
  const std::string target = (dir / "t.csv").string();
  write_file_atomically(target, "first\n");
  write_file_atomically(target, "second\n");
  std::ifstream in(target);
  std::string text((std::istreambuf_iterator<char>(in)), {});
  CHECK(text == "second\n");
  CHECK(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);  // no temporary left
  CHECK_THROWS_WITH(write_file_atomically((dir / "missing" / "t.csv").string(), "x"), Catch::Contains("missing/t.csv"));
  fs::remove_all(dir);
}
