// SPDX-License-Identifier: MIT
// Plane-strain laws: ∂p/∂a >= 0 for the rounded punch 2D (Ciavarella, Hills & Monno 1998) from
// its closed form, ∫p dx = P(a), and dζ/da > 0 for the reference-depth approach
// (laws/reference_depth.hpp) that makes the 2D laws displacement-controlled; the half-plane
// law with a tabulated slope follows by linearity.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <utility>
#include <vector>

#include <catch2/catch.hpp>
#include <ginac/ginac.h>

#include <elfric/laws/cylinder.hpp>
#include <elfric/laws/half_plane.hpp>
#include <elfric/laws/reference_depth.hpp>
#include <elfric/laws/rounded_punch_2d.hpp>

#include "symbolic_support.hpp"

using namespace GiNaC;
using namespace elfric::symbolic;

namespace {

const possymbol E("E"), R("R"), a("a"), b("b"), x("x"), t("t"), tau("tau");
// The radicals of the closed form, kept as symbols (ang is ψ: GiNaC has a function psi): c = √(a² − x²) (= a cos φ),
// s = √(a² − b²) (= a cos φ0), ψ = arccos(b/a) (= π/2 − φ0).
const possymbol c("c"), s("s"), ang("psi");

// d/da at fixed x and b, through the radicals: dc/da = a/c, ds/da = a/s, dψ/da = b/(a s).
ex d_da(const ex& e) { return e.diff(a) + a / c * e.diff(c) + a / s * e.diff(s) + b / (a * s) * e.diff(ang); }

// e = 0 wherever c² = a² − x² and s² = a² − b²: the numerator of e, reduced by these relations
// to degree < 2 in c and in s, vanishes as a polynomial. (ψ must not occur in e.)
bool zero_on_radicals(const ex& e) {
  ex numerator = expand(numer(normal(e)));
  numerator = rem(numerator, c * c - (a * a - x * x), c);
  numerator = rem(expand(numerator), s * s - (a * a - b * b), s);
  return expand(numerator).is_zero();
}

// The header's p(φ), times a (a cos φ = c, a(sin φ ∓ sin φ0) = x ∓ b), its logs written through
// cos(φ ± φ0) = (cs ∓ xb)/a²: ln|cos((φ+φ0)/2)/sin((φ−φ0)/2)| = ½ ln[(1 + cos(φ+φ0))/(1 − cos(φ−φ0))],
// ln|sin((φ+φ0)/2)/cos((φ−φ0)/2)| = ½ ln[(1 − cos(φ+φ0))/(1 + cos(φ−φ0))].
const ex cos_sum = (c * s - x * b) / (a * a), cos_dif = (c * s + x * b) / (a * a);
const ex log_1 = log((1 + cos_sum) / (1 - cos_dif)) / 2, log_2 = log((1 - cos_sum) / (1 + cos_dif)) / 2;
const ex pressure_2d = E / (2 * Pi * R) * (2 * ang * c + (x - b) * log_1 + (x + b) * log_2);
// At x = b the first log's factor is 0 (0·ln → 0 in the header): c = s, and ln|…| = ln(b/a).
const ex pressure_at_b = E / (Pi * R) * (ang * s + b * log(b / a));
// P(a) = (E*a²/(4R))(2ψ − sin 2ψ), sin 2ψ = 2bs/a², and its derivative the header states.
const ex load_2d = E / (4 * R) * (2 * ang * a * a - 2 * b * s);
const ex load_rate = E * a * ang / R;

// Every symbol above at a point, the radicals at 40 digits: evaluated in double, the closed
// form cancels as ψ → 0 (terms O(ψ), p O(ψ³)), which is why the code has a second branch.
exmap point(double ev, double rv, double av, double xv, double bv) {
  const numeric an(av), xn(xv), bn(bv);
  exmap v;
  v[E] = ev, v[R] = rv, v[a] = an, v[x] = xn, v[b] = bn;
  v[c] = sqrt((an - xn) * (an + xn)), v[s] = sqrt((an - bn) * (an + bn)), v[ang] = acos(bn / an);
  return v;
}

}  // namespace

TEST_CASE("symbolic: rounded punch 2D dp/da >= 0", "[symbolic][monotone][rounded-punch-2d]") {
  // symbolic: rounded punch 2D, dp/da = (dP/da)/(pi sqrt(a^2 - x^2)) >= 0 from the closed form
  // The 2D derivative identity, read off the closed form itself: the ψ-terms give 2ψa/c and the
  // rest cancels exactly on the radicals (for x ≠ b, and at x = b with the 0·ln term dropped).
  const ex increment = load_rate / (Pi * c);
  CHECK(zero_on_radicals(d_da(pressure_2d) - increment));
  CHECK(zero_on_radicals(d_da(pressure_at_b) - increment.subs(c == s)));
  CHECK(zero_on_radicals(d_da(load_2d) - load_rate));
  // Nonnegative on the open contact: x = a t/(1 + t), t > 0, and ψ = 2 atan τ with
  // τ = √((a − b)/(a + b)) > 0 (a > b: the contact is wider than the flat). The centre separately.
  const ex on_area = normal(increment.subs(lst{ang == 2 * atan(tau), c == sqrt(a * a - x * x)}).subs(x == a * t / (1 + t)));
  CHECK(certified_sign(on_area) == 1);
  CHECK(certified_sign(normal(increment.subs(lst{ang == 2 * atan(tau), c == a}))) == 1);
  // The certificate refuses the opposite sign (it is not a rubber stamp).
  CHECK(certified_sign(-on_area) == -1);

  // Tie to the code, on the closed-form branch (ψ >= 0.1) and the quadrature branch (ψ < 0.1):
  // p within 1e-14 (measured <= 1e-15), the central difference of p in a within 1e-6.
  const double ev = 666.7, bv = 5.0, rv = 80.0;
  const elfric::rounded_punch_2d_law law(ev, bv, rv);
  const thirty_digits scope;
  for (const double av : {7.5, 5.02}) {
    INFO("a = " << av);
    for (const double rho : {0.0, 0.3, 0.66, 0.999, 1.001, 0.5 * (1 + av / bv), 0.97 * av / bv}) {
      const double xv = rho * bv;
      if (!(xv < av)) continue;
      INFO("x = " << xv);
      const exmap v = point(ev, rv, av, xv, bv);
      CHECK_THAT(law.pressure(xv, av), Catch::Matchers::WithinRel(to_double(pressure_2d, v), 1e-14));
      const double hv = 1e-3 * (av - std::max(xv, bv));  // the rate's scale: the distance to where p starts
      const double rate = (law.pressure(xv, av + hv) - law.pressure(xv, av - hv)) / (2 * hv);
      CHECK_THAT(rate, Catch::Matchers::WithinRel(to_double(increment, v), 1e-6));
    }
    const exmap v = point(ev, rv, av, 0, bv);
    CHECK_THAT(law.force(av), Catch::Matchers::WithinRel(to_double(load_2d, v), 1e-13));
    CHECK_THAT(law.stiffness(av), Catch::Matchers::WithinRel(to_double(load_rate, v), 1e-14));
  }
}

TEST_CASE("symbolic: rounded punch 2D integral", "[symbolic][force][rounded-punch-2d]") {
  // symbolic: rounded punch 2D, the integral of p is P(a)
  // p vanishes where contact begins: at a = b (s = ψ = 0) inside the flat, at a = x beyond it.
  CHECK(normal(pressure_2d.subs(lst{a == b, s == 0, ang == 0})).is_zero());
  CHECK(normal(pressure_2d.subs(lst{a == x, c == 0})).is_zero());
  CHECK(normal(load_2d.subs(lst{a == b, s == 0, ang == 0})).is_zero());
  // With the identity, p(x;a) = (1/π)∫_{max(|x|,b)}^{a} P'(u)/√(u² − x²) du, and by Tonelli
  // ∫_{−a}^{a} p dx = ∫_b^a P'(u) [(1/π)∫_{−u}^{u} dx/√(u² − x²)] du: the bracket is 1 (primitive
  // asin(x/u), verified), so ∫p dx = P(a) − P(b) = P(a).
  // d/dx asin(x/u)/π = 1/(π√(u² − x²)): both sides are positive on the area (certified with
  // x = u t/(1 + t)) and their squares agree as rational functions (robust where GiNaC may or
  // may not pull u² out of √(1 − x²/u²)).
  const possymbol u("u");
  const ex primitive = asin(x / u) / Pi, density = 1 / (Pi * sqrt(u * u - x * x));
  CHECK(normal(pow(primitive.diff(x), 2) - pow(density, 2)).is_zero());
  CHECK(certified_sign(normal(primitive.diff(x).subs(x == u * t / (1 + t)))) == 1);
  CHECK(certified_sign(normal(density.subs(x == u * t / (1 + t)))) == 1);
  CHECK(identical(primitive.subs(x == u) - primitive.subs(x == -u), 1));

  // Independently, the closed form integrated at 40 digits (b/a = 1/2, E* = 1, R = 3), with
  // sin(φ − φ0) = (x² − b²)/(xs + bc) so that no digit is lost near x = b.
  const thirty_digits scope;
  const numeric tol = numeric(1, 10000000) * numeric(1, 100000000000) * numeric(1, 10000000000);  // 1e-28
  const numeric aa = 1, bb = numeric(1, 2), rc = 3, pi = num(Pi);
  const numeric ss = sqrt(aa * aa - bb * bb), ps = acos(bb / aa);
  auto pressure = [&](const numeric& xx) {
    const numeric cc = sqrt(aa * aa - xx * xx);
    const numeric sum = (cc * ss - xx * bb) / (aa * aa), dif = (cc * ss + xx * bb) / (aa * aa);
    numeric l1 = 0;
    if (xx != bb) {
      const numeric sin_dif = (xx * xx - bb * bb) / (xx * ss + bb * cc);
      l1 = log((1 + sum) * (1 + dif) / (sin_dif * sin_dif)) / 2;
    }
    const numeric l2 = log((1 - sum) / (1 + dif)) / 2;
    return (2 * ps * cc + (xx - bb) * l1 + (xx + bb) * l2) / (2 * pi * rc);
  };
  const numeric got = 2 * (tanh_sinh(pressure, 0, bb, tol) + tanh_sinh(pressure, bb, aa, tol));
  const numeric want = (2 * ps * aa * aa - 2 * bb * ss) / (4 * rc);
  CHECK(abs(got / want - 1) < tol);
}

TEST_CASE("symbolic: reference depth dzeta/dP", "[symbolic][monotone][reference-depth]") {
  // symbolic: reference depth, dzeta/dP = delta_1(a) > 0, so dp/dzeta >= 0 wherever dp/da >= 0
  // πE*δ₁ = 2 asinh(u) − k u/√(1 + u²), u = d/a > 0, k = E*(1/E* + χ) = 2 − m with m >= 0
  // (ν ∈ (−1, ½]): πE*δ₁ = 2h(u) + m u/√(1 + u²), h(u) = asinh u − u/√(1 + u²).
  // h(0) = 0 and h'(u) = u²/(1 + u²)^{3/2} >= 0 (certified), so h >= 0 and δ₁ > 0.
  const possymbol u("u"), m("m");
  const ex h = asinh(u) - u / sqrt(1 + u * u);
  const ex h_rate = pow(u, 2) * pow(1 + u * u, numeric(-3, 2));
  CHECK(identical(h.diff(u), h_rate));
  CHECK(certified_sign(h_rate) == 1);
  CHECK(h.subs(u == 0).is_zero());
  const ex scaled_compliance = 2 * asinh(u) - (2 - m) * u / sqrt(1 + u * u);
  CHECK(identical(scaled_compliance, 2 * h + m * u / sqrt(1 + u * u)));
  CHECK(certified_sign(m * u / sqrt(1 + u * u)) == 1);
  // So dζ/da = P'(a)δ₁(a) > 0 for the cylinder (P' = πE*a/(2R)) and the rounded punch 2D
  // (P' = E*aψ/R, above), and ∂p/∂ζ = (∂p/∂a)/(dζ/da) = 1/(πδ₁√(a² − x²)) >= 0.

  // Tie to the code: flat_compliance is δ₁. Equal bodies with Poisson's ratio ν: E_body =
  // 2(1 − ν²)E*, χ = 2ν(1 + ν)/E_body = ν/((1 − ν)E*), k = 1/(1 − ν) (m = 0 at ν = ½).
  const double ev = 2.0e5, dv = 3.0, av = 0.4;
  const elfric::cylinder_law cylinder(ev, 0.05);
  for (const double nu : {0.3, -0.99, 0.5}) {
    INFO("nu = " << nu);
    const double chi = nu / ((1 - nu) * ev);
    const elfric::with_reference_depth<elfric::cylinder_law> law(cylinder, dv, chi);
    const double expect = to_double(scaled_compliance, {{u, dv / av}, {m, 2 - 1 / (1 - nu)}}) / (std::numbers::pi * ev);
    CHECK_THAT(law.flat_compliance(av), Catch::Matchers::WithinRel(expect, 1e-14));
  }
}

// ---- half-plane with a piecewise-linear slope: a sum of the laws above --------------------

TEST_CASE("symbolic: half-plane table dp/da", "[symbolic][monotone][half-plane]") {
  // symbolic: half-plane table, dp/da = (dP/da)/(pi sqrt(a^2 - x^2)) by linearity, dP/da >= 0
  // p, P and the equations that fix them are linear in the slope h'. A piecewise-linear slope
  // through (sₖ, h'ₖ) with segment slopes βₖ is h'(s) = h'(0) + β₀s + Σ_{j>=1} Dⱼ(s − sⱼ)₊,
  // Dⱼ = βⱼ − βⱼ₋₁: a wedge (h' = h'(0)), a cylinder (1/R = β₀) and rounded punches 2D
  // (b = sⱼ, 1/R = Dⱼ, any sign). Each satisfies ∂p/∂a = (dP/da)/(π√(a² − x²)) (proven above for
  // the rounded punch 2D, its b = 0 case the cylinder, and here for the wedge), so the sum does.
  const ex wedge_p = E * t / Pi * acosh(a / x), wedge_load = E * t * a;  // h' = t sign(s)
  // ∂p/∂a = E*t/(π√(a² − x²)): both sides positive on the area (certified), and their squares
  // agree as rational functions.
  const ex wedge_rate = wedge_p.diff(a), wedge_increment = wedge_load.diff(a) / (Pi * sqrt(a * a - x * x));
  CHECK(normal(pow(wedge_rate, 2) - pow(wedge_increment, 2)).is_zero());
  const possymbol rho("rho");  // x = a ρ/(1 + ρ), ρ > 0: the open area without the apex
  CHECK(certified_sign(normal(wedge_rate.subs(x == a * rho / (1 + rho)))) == 1);
  CHECK(certified_sign(normal(wedge_increment.subs(x == a * rho / (1 + rho)))) == 1);
  // dP/da = E*[h'(0) + a∫_0^{π/2} h''(a sin φ) dφ] >= 0: the table is rejected unless h'(0) >= 0
  // and h' is non-decreasing (h'' = βₖ >= 0), test_laws_half_plane.cpp.

  // Tie to the code: the half-plane law equals the sum of the component laws, for a table with
  // increasing curvature (Dⱼ > 0) and one with decreasing curvature (Dⱼ < 0).
  const double ev = 3.0;
  struct table {
    std::vector<double> x, slope;
  };
  for (const table& tb : {table{{0.0, 0.2, 0.6, 1.5}, {0.1, 0.15, 0.3, 2.0}}, table{{0.0, 0.5, 1.0, 2.0}, {0.0, 0.3, 0.45, 0.5}}}) {
    const elfric::half_plane_law law(ev, elfric::piecewise_linear_slope(tb.x, tb.slope));
    std::vector<std::pair<double, elfric::rounded_punch_2d_law>> parts;  // (sign of Dⱼ, law)
    double previous = 0;
    for (std::size_t k = 0; k + 1 < tb.x.size(); ++k) {
      const double beta = (tb.slope[k + 1] - tb.slope[k]) / (tb.x[k + 1] - tb.x[k]), jump = beta - previous;
      previous = beta;
      if (jump != 0) parts.emplace_back(jump > 0 ? 1.0 : -1.0, elfric::rounded_punch_2d_law(ev, tb.x[k], 1 / std::abs(jump)));
    }
    const double k0 = tb.slope[0];
    for (const double av : {0.15, 0.55, 1.2, 3.0}) {
      INFO("a = " << av);
      double load = ev * k0 * av, rate = ev * k0;
      for (const auto& [sign, part] : parts) load += sign * part.force(av), rate += sign * part.stiffness(av);
      CHECK_THAT(law.force(av), Catch::Matchers::WithinRel(load, 1e-13));
      CHECK_THAT(law.stiffness(av), Catch::Matchers::WithinRel(rate, 1e-13));
      CHECK(rate > 0);
      const double scale = law.force(av) / av;  // the mean pressure
      for (const double rho_v : {0.01, 0.3, 0.5, 0.9, 0.999}) {
        const double xv = rho_v * av;
        double p = k0 > 0 ? ev * k0 / std::numbers::pi * std::acosh(av / xv) : 0.0;
        for (const auto& [sign, part] : parts) p += sign * part.pressure(xv, av);
        INFO("x = " << xv);
        CHECK_THAT(law.pressure(xv, av), Catch::Matchers::WithinAbs(p, 1e-13 * scale));
      }
    }
  }
}
