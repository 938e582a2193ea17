// SPDX-License-Identifier: MIT
// Tabulated F_z(ζ) (Steffen interpolation): a sampled Hertz curve against the Hertz law, and bad files.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include <elfric/laws/hertz.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/tabulated.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/parse.hpp>

using namespace elfric;
using Catch::Matchers::Contains;
using Catch::Matchers::WithinRel;

namespace {

constexpr double zeta_min = 1e-4, zeta_max = 1.0;

/// Hertz (E* = 1, R = 1) sampled at `count` geometric ζ in [1e-4, 1]: spacing h/ζ = q − 1.
tabulated_law sampled_hertz(const hertz_law& hertz, int count) {
  std::vector<double> z, f;
  for (int i = 0; i < count; ++i) {
    const double zeta = zeta_min * std::pow(zeta_max / zeta_min, double(i) / (count - 1));
    z.push_back(zeta);
    f.push_back(hertz.force(zeta));
  }
  return {hertz.effective_modulus(), z, f};
}

struct interpolation_error {
  double force = 0, stiffness = 0, approach = 0;
};

/// The largest relative errors against Hertz on 7 points inside every sample interval
/// (the nodes themselves are exact), from the second interval on (the first cubic also
/// spans the prepended (0, 0), whose end condition is not what is measured here).
interpolation_error measure(const tabulated_law& tab, const hertz_law& hertz) {
  interpolation_error err;
  const auto& x = tab.sample_approaches();
  for (std::size_t i = 2; i + 1 < x.size(); ++i) {
    for (int j = 1; j < 8; ++j) {
      const double zeta = x[i] + (x[i + 1] - x[i]) * j / 8.0;
      const double f = hertz.force(zeta);
      err.force = std::max(err.force, std::abs(tab.force(zeta) / f - 1));
      err.stiffness = std::max(err.stiffness, std::abs(tab.stiffness(zeta) / hertz.stiffness(zeta) - 1));
      err.approach = std::max(err.approach, std::abs(approach(tab, f) / zeta - 1));
    }
  }
  return err;
}

std::string write_file(const std::string& name, const std::string& text) {
  const std::string path = "/tmp/elfric_test_" + name;
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// Steffen's cubic with parabolic node slopes is third order in the spacing for F and
// second order for F' (Steffen 1990, §3). Measured with 200 samples (h/ζ = 4.7%):
// F 2.3e-6, F' 1.1e-4, ζ(F) 1.6e-6 relative (printed below); the bounds are 1.5× those.
// The orders themselves are checked by halving the spacing (400 samples): the error ratios
// must be near 2³ and 2² (between 0.7× and 1.3× of them), which a wrong slope formula or
// a mis-evaluated cubic would not give.
TEST_CASE("tabulated: sampled Hertz curve", "[tabulated]") {
  // tabulated: a sampled Hertz curve reproduces Hertz to its interpolation error
  const hertz_law hertz(1.0, 1.0);
  const tabulated_law coarse = sampled_hertz(hertz, 200);
  const tabulated_law fine = sampled_hertz(hertz, 399);  // every coarse interval halved (geometrically)
  const interpolation_error e200 = measure(coarse, hertz), e400 = measure(fine, hertz);
  WARN("200 samples: F " << e200.force << ", F' " << e200.stiffness << ", zeta(F) " << e200.approach
                          << "; 399 samples: F " << e400.force << ", F' " << e400.stiffness << ", zeta(F) "
                          << e400.approach);
  CHECK(e200.force < 3.5e-6);
  CHECK(e200.stiffness < 1.7e-4);
  CHECK(e200.approach < 2.4e-6);
  CHECK(e200.force / e400.force > 0.7 * 8);
  CHECK(e200.force / e400.force < 1.3 * 8);
  CHECK(e200.stiffness / e400.stiffness > 0.7 * 4);
  CHECK(e200.stiffness / e400.stiffness < 1.3 * 4);
  // at the samples the interpolant is exact (to rounding of the cubic's evaluation)
  for (std::size_t i = 1; i < coarse.sample_approaches().size(); i += 17) {
    const double zeta = coarse.sample_approaches()[i];
    CHECK_THAT(coarse.force(zeta), WithinRel(hertz.force(zeta), 1e-15));
  }
}

// The MDR pressure of the interpolated curve against Hertz's p = (2E*/πR)√(a² − r²) at
// r/a = 0.01 … 0.99, for r >= 2a(ζ_min): nearer the axis p integrates over the first cubic,
// which spans the prepended (0, 0) and is not a Hertz interpolation. The weight
// 1/√(a(s)² − r²) amplifies the error of a near ζ_r, so p converges more slowly than F'.
// Measured, 200 samples: 3.5e-3 (r <= 0.9a), 1.1e-2 (r > 0.9a); 399: 1.3e-3, 3.3e-3. Bounds
// 1.5× the 200-sample values, and halving the spacing must cut both by more than 2.
TEST_CASE("tabulated: sampled Hertz pressure", "[tabulated]") {
  // tabulated: pressure of a sampled Hertz curve
  const hertz_law hertz(1.0, 1.0);
  auto worst = [&](const tabulated_law& tab, bool edge) {
    double err = 0;
    for (double zeta : {3e-3, 0.07, 0.55}) {
      const double a = hertz.contact_radius(zeta);
      for (int j = 1; j < 100; ++j) {
        const double r = a * j / 100.0;
        if (r < 2 * hertz.contact_radius(zeta_min) || (j > 90) != edge) continue;
        err = std::max(err, std::abs(tab.pressure(r, zeta) / hertz.pressure(r, zeta) - 1));
      }
    }
    return err;
  };
  const tabulated_law coarse = sampled_hertz(hertz, 200), fine = sampled_hertz(hertz, 399);
  const double inner200 = worst(coarse, false), edge200 = worst(coarse, true);
  const double inner400 = worst(fine, false), edge400 = worst(fine, true);
  WARN("pressure, 200 samples: " << inner200 << " (r <= 0.9a), " << edge200 << " (r > 0.9a); 399 samples: "
                                 << inner400 << ", " << edge400);
  CHECK(inner200 < 5.2e-3);
  CHECK(edge200 < 1.7e-2);
  CHECK(inner200 / inner400 > 2);
  CHECK(edge200 / edge400 > 2);
  for (double zeta : {3e-3, 0.07, 0.55})
    CHECK_THAT(coarse.contact_radius(zeta), WithinRel(hertz.contact_radius(zeta), 1.7e-4));
}

// Every bad file names its line (through invalid_row's 1-based data row).
TEST_CASE("tabulated: bad files name the line", "[tabulated][bad-input]") {
  // tabulated: bad files are rejected naming the line
  const std::optional<double> e_star = 1.0;
  auto load = [&](const std::string& path) { return make_law("tabulated", {{"file", path}}, e_star); };
  const auto unsorted = write_file("tab_unsorted.csv", "zeta,Fz\n0.1,1\n0.3,2\n0.2,3\n");
  CHECK_THROWS_WITH(load(unsorted), Contains(unsorted + ", line 4: tabulated: zeta at row 3 = 0.2") &&
                                        Contains("unsorted"));
  const auto duplicate = write_file("tab_duplicate.csv", "zeta,Fz\n0.1,1\n0.2,2\n0.2,2\n0.3,4\n");
  CHECK_THROWS_WITH(load(duplicate), Contains(duplicate + ", line 4: tabulated: zeta at row 3 = 0.2") &&
                                         Contains("duplicate"));
  const auto falling = write_file("tab_falling.csv", "# Fz must increase\nzeta,Fz\n0.1,1\n0.2,3\n0.3,2\n");
  CHECK_THROWS_WITH(load(falling), Contains(falling + ", line 5: tabulated: Fz at row 3 = 2") &&
                                       Contains("must increase"));
  const auto negative = write_file("tab_negative.csv", "zeta,Fz\n0.1,1\n0.2,-2\n");
  CHECK_THROWS_WITH(load(negative), Contains(negative + ", line 3: tabulated: Fz at row 2 = -2") &&
                                        Contains(">= 0"));
  const auto negative_zeta = write_file("tab_negative_zeta.csv", "zeta,Fz\n-0.1,1\n0.2,2\n");
  CHECK_THROWS_WITH(load(negative_zeta), Contains(negative_zeta + ", line 2: tabulated: zeta at row 1 = -0.1"));
  const auto concave = write_file("tab_concave.csv", "zeta,Fz\n0.1,1\n0.2,1.5\n0.3,1.6\n0.4,1.65\n");
  CHECK_THROWS_WITH(load(concave), Contains(concave + ", line ") && Contains("convex"));
  const auto missing = write_file("tab_missing.csv", "zeta,Fz\n0.1,1\n0.2\n");
  CHECK_THROWS_WITH(load(missing), Contains(missing + ", line 3: 1 fields, but the table has the 2 columns zeta,Fz"));
  const auto text = write_file("tab_text.csv", "zeta,Fz\n0.1,1\n0.2,x\n");
  CHECK_THROWS_WITH(load(text), Contains(text + ", line 3, column 2 (Fz)"));
  // and a good file is the law through its samples
  const auto good = write_file("tab_good.csv", "zeta,Fz\n0.1,1\n0.2,3\n0.3,6\n");
  const any_law law = load(good);
  CHECK(std::get<tabulated_law>(law).force(0.2) == 3.0);
}
