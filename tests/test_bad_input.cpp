// SPDX-License-Identifier: MIT
// Bad parameters: construction throws elfric::invalid_parameter whose message names the law, parameter, value and requirement.
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include <elfric/laws/errors.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/material.hpp>
#include <elfric/models/parse.hpp>

using namespace elfric;
using Catch::Matchers::Equals;

namespace {
constexpr double not_a_number = std::numeric_limits<double>::quiet_NaN();
constexpr double infinite = std::numeric_limits<double>::infinity();

// The exception type and its full text, and the parameter() accessor.
template <class F>
void check_throws(F&& make, const std::string& message, const std::string& parameter) {
  try {
    make();
    FAIL("no exception; expected: " << message);
  } catch (const invalid_parameter& e) {
    CHECK_THAT(std::string(e.what()), Equals(message));
    CHECK(e.parameter() == parameter);
  }
}
}  // namespace

TEST_CASE("hertz: bad radius and modulus", "[bad-input]") {
  check_throws([] { hertz_law(1.0, -1.0); }, "hertz: radius R = -1, but must be finite and > 0", "radius R");
  check_throws([] { hertz_law(1.0, 0.0); }, "hertz: radius R = 0, but must be finite and > 0", "radius R");
  check_throws([] { hertz_law(1.0, not_a_number); }, "hertz: radius R = nan, but must be finite and > 0", "radius R");
  check_throws([] { hertz_law(1.0, infinite); }, "hertz: radius R = inf, but must be finite and > 0", "radius R");
  check_throws([] { hertz_law(-2.5, 1.0); },
               "hertz: effective modulus E* = -2.5, but must be finite and > 0", "effective modulus E*");
  check_throws([] { hertz_law(0.0, 1.0); },
               "hertz: effective modulus E* = 0, but must be finite and > 0", "effective modulus E*");
}

TEST_CASE("power law, cone and flat punch: bad input", "[bad-input]") {
  check_throws([] { power_law(1.0, 1.0, 0.0); }, "power: exponent n = 0, but must be finite and > 0", "exponent n");
  check_throws([] { power_law(1.0, 1.0, -2.0); }, "power: exponent n = -2, but must be finite and > 0", "exponent n");
  check_throws([] { power_law(1.0, not_a_number, 2.0); }, "power: coefficient c = nan, but must be finite and > 0",
               "coefficient c");
  check_throws([] { power_law(-1.0, 1.0, 2.0); },
               "power: effective modulus E* = -1, but must be finite and > 0", "effective modulus E*");
  check_throws([] { cone_law(1.0, 0.0); }, "cone: theta = 0, but must be in (0, pi/2) radians", "theta");
  check_throws([] { cone_law(1.0, 2.0); }, "cone: theta = 2, but must be in (0, pi/2) radians", "theta");
  check_throws([] { cone_law(1.0, not_a_number); }, "cone: theta = nan, but must be in (0, pi/2) radians", "theta");
  check_throws([] { flat_punch_law(1.0, -3e-3); }, "flat-punch: radius a = -0.003, but must be finite and > 0",
               "radius a");
}

TEST_CASE("material: bad E or nu", "[bad-input][materials]") {  // E <= 0, nu outside (-1, 1/2]
  check_throws([] { material(-1.0, 0.3); }, "material: E = -1, but must be finite and > 0", "E");
  check_throws([] { material(0.0, 0.3); }, "material: E = 0, but must be finite and > 0", "E");
  check_throws([] { material(not_a_number, 0.3); }, "material: E = nan, but must be finite and > 0", "E");
  check_throws([] { material(2e11, 0.7); }, "material: nu = 0.7, but must be in (-1, 0.5]", "nu");
  check_throws([] { material(2e11, -1.0); }, "material: nu = -1, but must be in (-1, 0.5]", "nu");
  check_throws([] { material(2e11, not_a_number); }, "material: nu = nan, but must be in (-1, 0.5]", "nu");
  check_throws([] { material(2e11, 0.5000001); }, "material: nu = 0.5000001, but must be in (-1, 0.5]", "nu");
  CHECK_NOTHROW(material(2e11, 0.5));
  CHECK_NOTHROW(material(2e11, -0.999));
  check_throws([] { material::from_shear_modulus(-5.0, 0.3); }, "material: G = -5, but must be finite and > 0", "G");
  check_throws([] { material::from_shear_modulus(8e10, 0.51); }, "material: nu = 0.51, but must be in (-1, 0.5]",
               "nu");
  const auto pair = contact_pair::equal(material(2e11, 0.3));
  check_throws([&] { (void)pair.with_compliance_ratio(0.0); },
               "contact pair: kappa = 0, but must be finite and > 0", "kappa");
}

TEST_CASE("registry: unknown law or parameter", "[bad-input][registry]") {
  // registry: unknown law, unknown/missing/malformed parameter
  using params = std::map<std::string, std::string>;
  CHECK_THROWS_MATCHES(make_law("nope", params{}, 1.0), input_error,
                       Catch::Matchers::Message("--law = 'nope' is not a known law (see elfric laws)"));
  CHECK_THROWS_MATCHES(make_law("hertz", params{}, 1.0), input_error,
                       Catch::Matchers::Message("--param R is missing (law hertz needs it)"));
  CHECK_THROWS_MATCHES(make_law("hertz", params{{"R", "1e"}}, 1.0), input_error,
                       Catch::Matchers::Message("--param R = '1e' is not a number"));
  CHECK_THROWS_MATCHES(make_law("hertz", params{{"R", "1"}, {"q", "2"}}, 1.0), input_error,
                       Catch::Matchers::Message("--param q = '2' is not a parameter of law hertz"));
  CHECK_THROWS_MATCHES(make_law("hertz", params{{"R", "-1"}}, 1.0), invalid_parameter,
                       Catch::Matchers::Message("hertz: radius R = -1, but must be finite and > 0"));
  CHECK_THROWS_AS(make_law("hertz", params{{"R", "1"}}, std::nullopt), input_error);
}
