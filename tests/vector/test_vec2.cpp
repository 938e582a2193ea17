// SPDX-License-Identifier: MIT
// fast_norm (vec2.hpp), the fast engine's norm: exactly hypot's on the axes (the collinear bit-identity rests on it), within an ulp of it elsewhere, hypot's outside its range.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

#include <elfric/history/vec2.hpp>

using namespace elfric;

TEST_CASE("Vector fast norm") {
  std::mt19937_64 rng(23);
  std::uniform_real_distribution<double> mantissa(1, 2);
  std::uniform_int_distribution<int> exponent(-1074, 1023), sign(0, 1);
  const auto draw = [&] {
    const double v = std::ldexp(mantissa(rng), exponent(rng));
    return sign(rng) ? -v : v;
  };
  SECTION("on an axis it is |x|, bit for bit, at every scale (subnormal and huge ones by hypot)") {
    for (int i = 0; i < 200000; ++i) {
      const double x = draw();
      REQUIRE(fast_norm({x, 0}) == std::abs(x));
      REQUIRE(fast_norm({0, x}) == std::abs(x));
      REQUIRE(fast_norm({x, -0.0}) == std::hypot(x, -0.0));
    }
    const double tiny = std::numeric_limits<double>::denorm_min(), big = std::numeric_limits<double>::max();
    CHECK(fast_norm({tiny, 0}) == tiny);
    CHECK(fast_norm({big, 0}) == big);
    CHECK(fast_norm({0, 0}) == 0);
  }
  SECTION("off the axes: within an ulp of hypot, and hypot itself where the squares leave the range") {
    double worst = 0;
    for (int i = 0; i < 200000; ++i) {
      const double x = draw(), y = x * std::ldexp(mantissa(rng), exponent(rng) % 40);  // up to 2³⁹ apart
      const double h = std::hypot(x, y), n = fast_norm({x, y});
      if (!std::isfinite(h)) {
        REQUIRE(n == h);
        continue;
      }
      if (h < std::ldexp(1.0, -485)) REQUIRE(n == h);  // s = x² + y² < 2⁻⁹⁶⁸: hypot's own answer
      worst = std::max(worst, std::abs(n - h) / h);
    }
    CHECK(worst <= 2 * std::numeric_limits<double>::epsilon());
    CHECK(worst > 0);  // the two do differ in the last bits: the sampling reaches them
  }
  SECTION("inf and NaN as hypot") {
    const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
    CHECK(fast_norm({inf, nan}) == inf);
    CHECK(fast_norm({-inf, 1}) == inf);
    CHECK(std::isnan(fast_norm({nan, 1})));
    CHECK(fast_norm({1e200, 1e200}) == std::hypot(1e200, 1e200));  // the squares overflow: hypot, finite
  }
}
