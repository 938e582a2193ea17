// SPDX-License-Identifier: MIT
// General symmetric half-plane profile (docs/closed_forms.md §3a): P(a), dP/da, p by inversion, the CSV table.
#include <cmath>
#include <fstream>
#include <numbers>

#include <catch2/catch.hpp>
#include <boost/math/quadrature/gauss_kronrod.hpp>

#include <elfric/laws/cylinder.hpp>
#include <elfric/laws/half_plane.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/rounded_punch_2d.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/parse.hpp>

using namespace elfric;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

namespace {
std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/elfric_test_" + name;
  std::ofstream(path) << text;
  return path;
}
}  // namespace

// h' = x/R as a two-row table is exactly the cylinder: P, dP/da, p to rounding.
TEST_CASE("half-plane: table reproduces cylinder", "[half-plane]") {
  // half-plane: table h' = x/R reproduces the cylinder
  const double e = 1.5, r = 4.0;
  const half_plane_law law(e, piecewise_linear_slope({0.0, 1.0}, {0.0, 1 / r}));
  const cylinder_law cyl(e, r);
  for (double a : {1e-4, 0.3, 1.0, 7.0}) {  // 7 > last row: the extension
    INFO("a = " << a);
    CHECK_THAT(law.force(a), WithinRel(cyl.force(a), 1e-14));
    CHECK_THAT(law.stiffness(a), WithinRel(cyl.stiffness(a), 1e-14));
    for (double rho : {0.0, 0.4, 0.9, 0.999})
      CHECK_THAT(law.pressure(rho * a, a), WithinRel(cyl.pressure(rho * a, a), 1e-12));
  }
}

// h' = (x − b)_+/R as the table (0,0), (b,0), (2b,b/R) is exactly the 2D rounded punch.
TEST_CASE("half-plane: table rounded punch 2d", "[half-plane]") {
  // half-plane: table reproduces the rounded punch 2d closed forms
  const double e = 1.0, b = 1.0, r = 10.0;
  const half_plane_law law(e, piecewise_linear_slope({0.0, b, 2 * b}, {0.0, 0.0, b / r}));
  const rounded_punch_2d_law punch(e, b, r);
  CHECK(law.initial_half_width() == b);
  // The table's per-segment moments (a²ψ − b√(a² − b²) for this profile) and its inversion
  // integral cancel as a → b like the unreduced closed form (terms O(ψ), result O(ψ³)), so
  // the comparison starts at a = 1.1 b; the rounded-punch law itself uses series there.
  for (double a : {1.1, 1.5, 3.0, 10.0}) {
    INFO("a = " << a);
    CHECK_THAT(law.force(a), WithinRel(punch.force(a), 1e-12));
    CHECK_THAT(law.stiffness(a), WithinRel(punch.stiffness(a), 1e-12));
    const double p0 = punch.pressure(0.0, a);
    for (double rho : {0.0, 0.5 / a, 0.99 / a, 1.01 / a, 0.5 * (1 + 1 / a), 0.95})
      CHECK_THAT(law.pressure(rho * a, a), WithinAbs(punch.pressure(rho * a, a), 1e-11 * p0));
  }
  for (double a : {1.3, 4.0}) {
    for (double rel : {0.3, 1e-6, 1e-12})
      CHECK_THAT(law.force_difference(a, a * (1 - rel)), WithinRel(punch.force_difference(a, a * (1 - rel)), 1e-12));
  }
}

// The same through callables (adaptive quadrature path).
TEST_CASE("half-plane: callable rounded punch 2d", "[half-plane]") {
  // half-plane: callable h', h'' reproduce the rounded punch 2d
  const double b = 0.5, r = 3.0;
  const auto law = make_half_plane_law(
      2.0, [=](double x) { return x > b ? (x - b) / r : 0.0; }, [=](double x) { return x > b ? 1 / r : 0.0; },
      std::vector<double>{b}, b);
  const rounded_punch_2d_law punch(2.0, b, r);
  for (double a : {0.6, 1.0, 4.0}) {
    CHECK_THAT(law.force(a), WithinRel(punch.force(a), 1e-12));
    CHECK_THAT(law.stiffness(a), WithinRel(punch.stiffness(a), 1e-12));
    const double p0 = punch.pressure(0.0, a);
    for (double rho : {0.0, 0.3, 0.7, 0.95}) CHECK_THAT(law.pressure(rho * a, a), WithinAbs(punch.pressure(rho * a, a), 1e-11 * p0));
  }
}

// A convex three-segment slope with no closed form: ∫p dx = P and dP/da by differences.
TEST_CASE("half-plane: general table", "[half-plane]") {
  // half-plane: general table, force integral and stiffness
  const half_plane_law law(3.0, piecewise_linear_slope({0.0, 0.2, 0.6, 1.5}, {0.0, 0.05, 0.3, 2.0}));
  for (double a : {0.1, 0.4, 1.0, 3.0}) {
    std::vector<double> cuts{0.0, a};
    for (double x : {0.2, 0.6, 1.5})
      if (x < a) cuts.push_back(x);
    std::sort(cuts.begin(), cuts.end());
    double q = 0;
    for (std::size_t i = 0; i + 1 < cuts.size(); ++i)
      q += boost::math::quadrature::gauss_kronrod<double, 31>::integrate(
          [&](double x) { return 2 * law.pressure(x, a); }, cuts[i], cuts[i + 1], 15, 1e-14);
    INFO("a = " << a);
    CHECK_THAT(q, WithinRel(law.force(a), 1e-11));
    const double h = 1e-6 * a;  // a not at a node: P is smooth there
    CHECK_THAT(law.stiffness(a), WithinRel((law.force(a + h) - law.force(a - h)) / (2 * h), 1e-8));
  }
}

TEST_CASE("half-plane: bad tables", "[half-plane][bad-input]") {
  // half-plane: bad tables name the file, line and column
  const std::optional<double> e = 1.0;
  const auto path = write_file("hp_bad_number.csv", "x,dh\n0,0\n1,abc\n");
  CHECK_THROWS_WITH(make_law("half-plane", {{"file", path}}, e),
                    Contains(path + ", line 3, column 2 (dh)") && Contains("'abc' is not a number"));
  const auto unsorted = write_file("hp_unsorted.csv", "x,dh\n0,0\n1,0.5\n0.5,1\n");
  CHECK_THROWS_WITH(make_law("half-plane", {{"file", unsorted}}, e),
                    Contains(unsorted + ", line 4:") && Contains("x at row 3 = 0.5") && Contains("unsorted"));
  const auto duplicate = write_file("hp_duplicate.csv", "0,0\n1,0.5\n1,1\n");
  CHECK_THROWS_WITH(make_law("half-plane", {{"file", duplicate}}, e), Contains(", line 3:") && Contains("duplicate"));
  const auto negative = write_file("hp_negative.csv", "x,dh\n0,0\n1,-1\n");
  CHECK_THROWS_WITH(make_law("half-plane", {{"file", negative}}, e), Contains("dh at row 2 = -1"));
  const auto concave = write_file("hp_concave.csv", "x,dh\n0,0\n1,1\n2,0.5\n");
  CHECK_THROWS_WITH(make_law("half-plane", {{"file", concave}}, e), Contains("convex"));
  const auto fields = write_file("hp_fields.csv", "x,dh\n0,0,3\n");
  CHECK_THROWS_AS(make_law("half-plane", {{"file", fields}}, e), input_error);
  CHECK_THROWS_WITH(make_law("half-plane", {{"file", "/nonexistent/x.csv"}}, e), Contains("cannot open"));
  CHECK_THROWS_AS(piecewise_linear_slope({0.0, 1.0}, {0.0, -1.0}), invalid_row);
  // a good file through the registry, with and without a reference depth
  const auto good = write_file("hp_good.csv", "x,dh\n0,0\n1,0.25\n");
  const any_law plain = make_law("half-plane", {{"file", good}}, e);
  CHECK(std::holds_alternative<half_plane_law>(plain));
  CHECK_THROWS_WITH(make_law("half-plane", {{"file", good}, {"d", "10"}}, e), Contains("needs both bodies"));
  const any_law deep = make_law("half-plane", {{"file", good}, {"d", "10"}}, e, 0.3);
  CHECK(std::holds_alternative<with_reference_depth<half_plane_law>>(deep));
}
