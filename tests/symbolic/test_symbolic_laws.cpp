// SPDX-License-Identifier: MIT
// Coulomb's inequalities rest on ∂p/∂λ >= 0 on the contact area (docs/theory.md): proven here for every
// closed-form law by GiNaC, with ∫p dA = F_z, and tied to the laws' code by evaluation.
#include <cmath>
#include <numbers>

#include <boost/numeric/interval.hpp>
#include <catch2/catch.hpp>
#include <ginac/ginac.h>

#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>
#include <elfric/laws/rounded_punch.hpp>

#include "symbolic_support.hpp"

using namespace GiNaC;
using elfric::symbolic::certified_sign;
using elfric::symbolic::identical;
using elfric::symbolic::num;
using elfric::symbolic::thirty_digits;
using elfric::symbolic::to_double;

namespace {

// Every symbol is a positive parameter or a coordinate of the normalised contact area.
const possymbol E("E"), R("R"), zt("zeta"), a("a"), c("c"), kn("kappa_n"), n("n"), b("b");
const possymbol x("x"), t("t"), tanth("tan_theta");
const realsymbol r("r");

// ρ = r/a ∈ (0, 1) ⇔ t ∈ (0, ∞): ρ = t/(1 + t). On t > 0 a certificate is a proof on the
// whole open contact area (the centre ρ = 0 is checked on its own where p is finite there).
ex on_area(const ex& e, const ex& radius) { return normal(e.subs(r == radius * t / (1 + t))); }

// The universal increment: ∂p/∂ζ of every axisymmetric half-space law is the flat punch of
// radius a(ζ) per unit approach (derived below), E*/(π√(a² − r²)).
ex flat_increment(const ex& radius) { return E / (Pi * sqrt(radius * radius - r * r)); }

// Identities between expressions in √(A² − r²) and its odd powers: with r = √(A² − s²), s > 0,
// every such radical becomes a power of s and the check is rational (GiNaC's normal() does not
// relate √Q to Q^{3/2} or 1/√Q by itself).
const possymbol s_root("s");
bool identical_radical(const ex& lhs, const ex& rhs, const ex& radius, const ex& coordinate = r) {
  const ex back = sqrt(radius * radius - s_root * s_root);
  return identical(lhs.subs(coordinate == back), rhs.subs(coordinate == back));
}

// Central difference of the code's pressure in ζ: the tie between the symbols and the law.
template <class Law>
double pressure_rate(const Law& law, double rr, double z) {
  const double h = 1e-5 * z;
  return (law.pressure(rr, z + h) - law.pressure(rr, z - h)) / (2 * h);
}

}  // namespace

// A user function for the abstract profile: g1(x) is the MDR profile, ζ = g1(a).
DECLARE_FUNCTION_1P(g1)
REGISTER_FUNCTION(g1, dummy())

TEST_CASE("symbolic: derivative identity", "[symbolic][monotone]") {
  // symbolic: the derivative identity dp/dzeta = E*/(pi sqrt(a^2 - r^2)) for any profile
  // p(r;a) = (E*/π) ∫_r^a g1'(s)/√(s² − r²) ds (Sneddon; MDR form, docs/closed_forms.md §5). The lower
  // limit and the integrand do not depend on a, so ∂p/∂a = (E*/π) g1'(a)/√(a² − r²) (fundamental
  // theorem), and ζ = g1(a) gives dζ/da = g1'(a): whenever g1' > 0, ∂p/∂ζ is the flat increment.
  const ex integrand_at_a = g1(x).diff(x).subs(x == a) / sqrt(a * a - r * r);
  const ex dp_da = E / Pi * integrand_at_a;
  const ex dzeta_da = g1(a).diff(a);
  CHECK(identical(dp_da / dzeta_da, flat_increment(a)));
  // The flat increment is positive on the open contact area and at the centre.
  CHECK(certified_sign(on_area(flat_increment(a), a)) == 1);
  CHECK(certified_sign(normal(flat_increment(a).subs(r == 0))) == 1);
  // The certificate is not a rubber stamp: it refuses what it cannot prove.
  CHECK(certified_sign(-flat_increment(a).subs(r == 0)) == -1);
  CHECK(certified_sign(1 - t) == 0);
  CHECK(certified_sign(sqrt(a - r)) == 0);
}

TEST_CASE("symbolic: Hertz dp/dzeta >= 0", "[symbolic][monotone][hertz]") {
  // symbolic: Hertz dp/dzeta >= 0 from the closed form
  const ex radius = sqrt(R * zt);
  const ex p = 2 * E / (Pi * R) * sqrt(R * zt - r * r);  // hertz.hpp
  const ex dp = p.diff(zt);
  CHECK(identical(dp, flat_increment(radius)));
  const ex on = on_area(dp, radius);
  INFO("dp/dzeta on the normalised area: " << on);
  CHECK(certified_sign(on) == 1);
  CHECK(certified_sign(normal(dp.subs(r == 0))) == 1);

  const elfric::hertz_law law(2.0e11, 0.01);
  const double z = 1e-6, aa = law.contact_radius(z);
  for (double rho : {0.0, 0.3, 0.7, 0.95}) {
    const exmap v{{E, 2.0e11}, {R, 0.01}, {zt, z}, {r, rho * aa}};
    CHECK_THAT(law.pressure(rho * aa, z), Catch::Matchers::WithinRel(to_double(p, v), 1e-13));
    CHECK_THAT(pressure_rate(law, rho * aa, z), Catch::Matchers::WithinRel(to_double(dp, v), 1e-7));
  }
}

TEST_CASE("symbolic: power law general n", "[symbolic][monotone][power]") {
  // symbolic: power law, general n: monotone profile, identity, and the code
  // g1 = κₙ c xⁿ: g1'(a) = n κₙ c a^{n−1} > 0 is certified for every n > 0.
  const ex profile = kn * c * pow(x, n);
  const ex slope = profile.diff(x).subs(x == a);
  CHECK(certified_sign(slope) == 1);
  const ex dp = E / Pi * slope / sqrt(a * a - r * r) / profile.diff(x).subs(x == a);
  CHECK(identical(dp, flat_increment(a)));

  // The code's p is the same function: its rate in ζ is the flat increment for any n.
  for (double nn : {0.5, 1.5, 3.0, 7.0}) {
    const elfric::power_law law(1.0e5, 0.2, nn);
    const double z = 0.01, aa = law.contact_radius(z);
    for (double rho : {0.1, 0.5, 0.9}) {
      const double expect = to_double(flat_increment(a), {{E, 1.0e5}, {a, aa}, {r, rho * aa}});
      CHECK_THAT(pressure_rate(law, rho * aa, z), Catch::Matchers::WithinRel(expect, 1e-7));
    }
  }
  // κₙ = √π Γ(n/2 + 1)/Γ(n/2 + 1/2) exactly (integer n: Γ at integers and half-integers is
  // closed-form in GiNaC; its floating tgamma is only good to ~1e-12), against the code's a(ζ).
  for (int nn : {1, 2, 3, 5, 8}) {
    const elfric::power_law law(1.0e5, 0.2, nn);
    const ex kappa_n = sqrt(Pi) * tgamma(numeric(nn, 2) + 1) / tgamma(numeric(nn, 2) + numeric(1, 2));
    REQUIRE(!has(kappa_n, tgamma(wild())));
    const double a_ref = std::pow(0.01 / (to_double(kappa_n, {}) * 0.2), 1.0 / nn);
    CHECK_THAT(law.contact_radius(0.01), Catch::Matchers::WithinRel(a_ref, 2e-15));
  }
}

namespace {
// p for n = 1, 2, 4 from the general integral with a verified antiderivative A(s) of
// s^{n−1}/√(s² − r²), A(r) = 0: p = (n κₙ c E*/π) A(a).
ex antiderivative(int nn) {
  const ex root = sqrt(x * x - r * r);
  switch (nn) {
    case 1: return acosh(x / r);                    // r > 0
    case 2: return root;
    case 4: return root * (x * x + 2 * r * r) / 3;
    default: return 0;
  }
}
ex closed_pressure(int nn, const ex& cc) {
  const ex k = evalf(sqrt(Pi) * tgamma(numeric(nn, 2) + 1) / tgamma(numeric(nn, 2) + numeric(1, 2)));
  const ex k_exact = nn == 1 ? ex(Pi / 2) : (nn == 2 ? ex(2) : ex(numeric(8, 3)));
  REQUIRE(abs(ex_to<numeric>(evalf(k - k_exact))) < numeric(1, 1000000) * numeric(1, 1000000));
  return nn * k_exact * cc * E / Pi * antiderivative(nn).subs(x == a);
}
}  // namespace

TEST_CASE("symbolic: cone and n = 2 and 4", "[symbolic][monotone][power][cone]") {
  // symbolic: n = 1 (cone), 2, 4: closed forms, dp/dzeta >= 0
  for (int nn : {1, 2, 4}) {
    INFO("n = " << nn);
    const ex root = sqrt(x * x - r * r);
    const ex integrand = pow(x, nn - 1) / root;
    const ex dA = antiderivative(nn).diff(x);
    // The cone's acosh derivative carries √(x/r − 1)√(x/r + 1): compare squares on x > r > 0.
    if (nn == 1) {
      const ex sq = normal(pow(dA, 2).subs(r == x * t / (1 + t)) - pow(integrand, 2).subs(r == x * t / (1 + t)));
      CHECK(sq.is_zero());
      CHECK(certified_sign(on_area(dA, x)) == 1);
    } else {
      CHECK(identical_radical(dA, integrand, x));
      CHECK(normal(antiderivative(nn).subs(x == r)).is_zero());
    }
    const ex p = closed_pressure(nn, c);
    const ex zeta_of_a = (nn == 1 ? ex(Pi / 2) : (nn == 2 ? ex(2) : ex(numeric(8, 3)))) * c * pow(a, nn);
    const ex dp = p.diff(a) / zeta_of_a.diff(a);  // ∂p/∂ζ at fixed r through a(ζ), da/dζ > 0
    CHECK(certified_sign(zeta_of_a.diff(a)) == 1);
    const ex on = on_area(dp, a);
    INFO("dp/dzeta on the normalised area: " << on);
    CHECK(certified_sign(on) == 1);
    // The closed forms obey the identity (the cone through squares: both sides are positive).
    if (nn == 1) CHECK(normal(pow(on, 2) - pow(on_area(flat_increment(a), a), 2)).is_zero());
    else CHECK(identical_radical(dp, flat_increment(a), a));

    // The code: cone_law for n = 1 (c = tanθ), power_law otherwise.
    const double e_val = 7.0e4, c_val = nn == 1 ? std::tan(0.3) : 0.4, z = 0.02;
    elfric::power_law power(e_val, c_val, nn);
    elfric::cone_law cone(e_val, 0.3);
    const double aa = nn == 1 ? cone.contact_radius(z) : power.contact_radius(z);
    for (double rho : {0.2, 0.6, 0.9}) {
      const exmap v{{E, e_val}, {c, c_val}, {a, aa}, {r, rho * aa}};
      const double code = nn == 1 ? cone.pressure(rho * aa, z) : power.pressure(rho * aa, z);
      CHECK_THAT(code, Catch::Matchers::WithinRel(to_double(p, v), 1e-13));
    }
  }
  // n = 2 with c = 1/(2R) is Hertz.
  CHECK(identical(closed_pressure(2, 1 / (2 * R)).subs(a == sqrt(R * zt)),
                  2 * E / (Pi * R) * sqrt(R * zt - r * r)));
}

TEST_CASE("symbolic: flat punch dp/dzeta >= 0", "[symbolic][monotone][flat-punch]") {
  const ex p = E * zt / (Pi * sqrt(a * a - r * r));  // power_law.hpp, flat_punch_law
  const ex dp = p.diff(zt);
  CHECK(identical(dp, flat_increment(a)));
  CHECK(certified_sign(on_area(dp, a)) == 1);
  const elfric::flat_punch_law law(3.0e4, 0.5);
  for (double rho : {0.0, 0.5, 0.99})
    CHECK_THAT(law.pressure(rho * 0.5, 1e-3),
               Catch::Matchers::WithinRel(to_double(p, {{E, 3.0e4}, {a, 0.5}, {zt, 1e-3}, {r, rho * 0.5}}), 1e-14));
}

// ---- rounded punch (3D): the identity holds once ζ(a) is increasing, i.e. G(a) > 0 ----------

namespace {
using interval = boost::numeric::interval<
    double, boost::numeric::interval_lib::policies<
                boost::numeric::interval_lib::save_state<boost::numeric::interval_lib::rounded_arith_std<double>>,
                boost::numeric::interval_lib::checking_strict<double>>>;

// G(a)/(2bτ) with a = b(1 + τ²)/(1 − τ²), θ = arccos(b/a) = 2 atan τ, τ ∈ (0, 1):
// G = 2√(a² − b²) − bθ = b[4τ/(1 − τ²) − 2 atan τ], so G/(2bτ) = 2/(1 − τ²) − atan(τ)/τ.
// atan(τ)/τ is enclosed by its alternating series, 1 − τ²/3 <= atan(τ)/τ <= 1 on [0, 1];
// everything else is rounded outward by Boost.Interval (no libm transcendental is used).
interval excess_slope(const interval& tau) {
  using boost::numeric::square;
  const interval t2 = square(tau);
  const interval atan_ratio = boost::numeric::hull(interval(1.0) - boost::numeric::upper(t2) / interval(3.0), interval(1.0));
  return interval(2.0) / (interval(1.0) - t2) - atan_ratio;
}

// Bisects [lo, hi] until every box's lower bound is >= 0; returns the number of boxes.
int cover_nonnegative(double lo, double hi, int depth = 0) {
  const interval box(lo, hi);
  if (boost::numeric::lower(excess_slope(box)) >= 0) return 1;
  REQUIRE(depth < 40);
  const double mid = 0.5 * (lo + hi);
  return cover_nonnegative(lo, mid, depth + 1) + cover_nonnegative(mid, hi, depth + 1);
}
}  // namespace

TEST_CASE("symbolic: rounded punch dp/dzeta >= 0", "[symbolic][monotone][rounded-punch][interval]") {
  // symbolic: rounded punch dzeta/da = G(a)/R and dp/dzeta >= 0 (interval cover of G > 0)
  // Rational parametrisation of a > b: a = b(1 + τ²)/(1 − τ²), √(a² − b²) = 2bτ/(1 − τ²), θ = 2 atan τ.
  const possymbol tau("tau");
  const ex av = b * (1 + tau * tau) / (1 - tau * tau), sv = 2 * b * tau / (1 - tau * tau), th = 2 * atan(tau);
  const ex zeta_a = av / R * (sv - b * th);            // rounded_punch.hpp, ζ(a)
  const ex G = 2 * sv - b * th;                        // the integrand's numerator at x = a
  // dζ/da by the chain rule in τ equals G(a)/R: the law's dF/dζ = 2E*a and the identity need it.
  CHECK(normal(zeta_a.diff(tau) / av.diff(tau) - G / R).is_zero());
  // F = E*[aζ + (a² − b²)^{3/2}/(3R)]: dF/da = 2E*a dζ/da, i.e. dF/dζ = 2E*a.
  const ex F = E * (av * zeta_a + pow(sv, 3) / (3 * R));
  CHECK(normal(F.diff(tau) - 2 * E * av * zeta_a.diff(tau)).is_zero());
  // G/(2bτ) >= 0 on τ ∈ [0, 1 − 2⁻⁵³], i.e. b <= a <= 2⁵³ b: a rigorous interval cover
  // (cover_nonnegative fails the test if 40 bisections do not reach a nonnegative lower bound).
  const int boxes = cover_nonnegative(0.0, std::nextafter(1.0, 0.0));
  WARN("rounded punch G(a) > 0: " << boxes << " interval box(es)");
  // With g1' = G/R > 0, the derivative identity gives ∂p/∂ζ = E*/(π√(a² − r²)); the code agrees,
  // inside the flat (r < b) and on the rounded part.
  const elfric::rounded_punch_law law(1.0e5, 0.5, 20.0);
  const double z = 2e-3, aa = law.contact_radius(z);
  for (double rr : {0.0, 0.25, 0.49, 0.51, 0.5 * (0.5 + aa), 0.97 * aa}) {
    const double expect = to_double(flat_increment(a), {{E, 1.0e5}, {a, aa}, {r, rr}});
    CHECK_THAT(pressure_rate(law, rr, z), Catch::Matchers::WithinRel(expect, 1e-6));
  }
}

// ---- tabulated: the MDR form with a(ζ) = F'(ζ)/(2E*) from the interpolant -------------------

#include <elfric/laws/tabulated.hpp>

TEST_CASE("symbolic: tabulated dp/dzeta", "[symbolic][monotone][tabulated]") {
  // symbolic: tabulated law, dp/dzeta = E*/(pi sqrt(a^2 - r^2)) once a(zeta) does not decrease
  // p(r;ζ) = (E*/π)∫_{ζ_r}^{ζ} ds/√(a(s)² − r²) with a(ζ_r) = r: the lower limit does not move with
  // ζ, so ∂p/∂ζ is the integrand at s = ζ, the flat increment (certified positive above). It needs
  // a(ζ) = F'(ζ)/(2E*) non-decreasing, i.e. F'' >= 0: F'' is linear on each cubic, and the
  // constructor rejects a table unless F'' >= 0 at both ends of every cubic (test_laws_tabulated.cpp),
  // within a relative 1e-12 of the segment's slope.
  const double ev = 1.0e5, rv = 0.01;
  const elfric::hertz_law hertz(ev, rv);
  std::vector<double> zs, fs;
  for (int i = 0; i < 200; ++i) {
    zs.push_back(1e-3 * std::pow(1e-4, (199 - i) / 199.0));
    fs.push_back(hertz.force(zs.back()));
  }
  const elfric::tabulated_law law(ev, zs, fs);
  for (const double z : {2e-6, 3e-5, 5e-4}) {
    const double aa = law.contact_radius(z);
    for (const double rho : {0.0, 0.5, 0.9}) {
      INFO("zeta = " << z << ", r/a = " << rho);
      const double expect = to_double(flat_increment(a), {{E, ev}, {a, aa}, {r, rho * aa}});
      CHECK_THAT(pressure_rate(law, rho * aa, z), Catch::Matchers::WithinRel(expect, 1e-6));
    }
  }
}

// ---- ∫ p dA = F_z ---------------------------------------------------------------------------

TEST_CASE("symbolic: integral of p is F_z", "[symbolic][force]") {
  // symbolic: integral of p over the disc equals F_z (Hertz, flat punch, n = 4, general n)
  // F from ∫_0^a 2πr p dr with an antiderivative verified by differentiation (r ∈ [0, a]).
  const possymbol rr("r");
  auto disc_integral = [&](const ex& p_of_r, const ex& primitive) {
    REQUIRE(identical_radical(primitive.diff(rr), 2 * Pi * rr * p_of_r, a, rr));
    return normal(primitive.subs(rr == a) - primitive.subs(rr == 0));
  };
  // Hertz in a: p = (2E*/(πR))√(a² − r²), F = 4E*a³/(3R).
  const ex hertz_p = 2 * E / (Pi * R) * sqrt(a * a - rr * rr);
  CHECK(identical(disc_integral(hertz_p, -4 * E / (3 * R) * pow(a * a - rr * rr, numeric(3, 2))), 4 * E * pow(a, 3) / (3 * R)));
  // Flat punch: F = 2E*aζ.
  const ex punch_p = E * zt / (Pi * sqrt(a * a - rr * rr));
  CHECK(identical(disc_integral(punch_p, -2 * E * zt * sqrt(a * a - rr * rr)), 2 * E * a * zt));
  // n = 4: p = (4κ₄cE*/π)√(a² − r²)(a² + 2r²)/3, F = (8/5)E*κ₄c a⁵.
  const ex k4 = numeric(8, 3);
  const ex p4 = 4 * k4 * c * E / Pi * sqrt(a * a - rr * rr) * (a * a + 2 * rr * rr) / 3;
  const ex u = a * a - rr * rr;
  const ex prim4 = 4 * k4 * c * E / Pi * 2 * Pi / 3 * (-a * a * pow(u, numeric(3, 2)) + numeric(2, 5) * pow(u, numeric(5, 2)));
  CHECK(identical(disc_integral(p4, prim4), numeric(8, 5) * E * k4 * c * pow(a, 5)));

  // General n by Tonelli (the integrand g1'(s)/√(s² − r²) >= 0): ∫_0^a 2πr ∫_r^a … ds dr =
  // ∫_0^a g1'(s) ∫_0^s 2πr/√(s² − r²) dr ds. Inner: primitive −2π√(s² − r²), value 2πs.
  const ex inner_prim = -2 * Pi * sqrt(x * x - rr * rr);
  CHECK(identical(inner_prim.diff(rr), 2 * Pi * rr / sqrt(x * x - rr * rr)));
  const ex inner = normal(inner_prim.subs(rr == x) - inner_prim.subs(rr == 0));
  CHECK(identical(inner, 2 * Pi * x));
  // Outer: (E*/π) ∫_0^a n κₙ c s^{n−1} · 2πs ds, primitive 2E*nκₙc s^{n+1}/(n+1) (0 at s = 0, n > −1).
  const ex outer_prim = 2 * E * n * kn * c * pow(x, n + 1) / (n + 1);
  CHECK(identical(outer_prim.diff(x), E / Pi * n * kn * c * pow(x, n - 1) * inner));
  const ex force_law = 2 * n / (n + 1) * E * (kn * c * pow(a, n)) * a;  // power_law.hpp: (2n/(n+1))E*ζa
  CHECK(identical(outer_prim.subs(x == a), force_law));
}


TEST_CASE("symbolic: integral of p to 28 digits", "[symbolic][force][digits]") {
  // symbolic: integral of p equals F_z to 28 digits (cone, n = 1/2, rounded punch)
  const thirty_digits scope;
  const numeric tol = numeric(1, 10000000) * numeric(1, 100000000000) * numeric(1, 10000000000);  // 1e-28
  const numeric e_val = 1, pi = num(Pi);
  using elfric::symbolic::tanh_sinh;

  SECTION("cone: F = (pi/2) E* a^2 tan(theta)") {
    const numeric k = num(tan(numeric(3, 10))), aa = numeric(3, 2);
    auto integrand = [&](const numeric& rr) { return 2 * pi * rr * e_val * k / 2 * acosh(aa / rr); };
    const numeric got = tanh_sinh(integrand, 0, aa, tol);
    const numeric want = pi / 2 * e_val * aa * aa * k;
    CHECK(abs(got / want - 1) < tol);
  }
  SECTION("power law n = 1/2: p from its shape integral, F = (2/3) E* zeta a") {
    // p(ρ) = (n E* ζ/(π a)) ∫_ρ^1 s^{n−1}/√(s² − ρ²) ds; κₙ cancels, so ζ = 1, a = 1.
    // With s = ρ cosh w (not the code's substitution): ∫_0^{acosh(1/ρ)} (ρ cosh w)^{n−1} dw.
    const numeric nn = numeric(1, 2), z = 1, aa = 1;
    auto pressure = [&](const numeric& rho) {
      auto shape = [&](const numeric& w) { return pow(rho * cosh(w), nn - 1); };
      return nn * e_val * z / (pi * aa) * tanh_sinh(shape, 0, acosh(1 / rho), tol / 100);
    };
    const numeric got = tanh_sinh([&](const numeric& rho) { return 2 * pi * rho * aa * aa * pressure(rho); }, 0, 1, tol);
    const numeric want = 2 * nn / (nn + 1) * e_val * z * aa;
    CHECK(abs(got / want - 1) < tol);
  }
  SECTION("rounded punch b = 1/2, a = 1: F = E*[a zeta + (a^2 - b^2)^{3/2}/(3R)]") {
    const numeric bb = numeric(1, 2), aa = 1, rc = 3;
    const numeric z = aa / rc * (sqrt(aa * aa - bb * bb) - bb * acos(bb / aa));
    // p(r) = (E*/(πR)) ∫ G(s)/s du over s = √(r² + u²) from max(r, b) to a (rounded_punch.hpp form).
    auto pressure = [&](const numeric& rr) {
      const numeric lo = rr < bb ? bb : rr;
      const numeric u_lo = sqrt(lo * lo - rr * rr), u_hi = sqrt(aa * aa - rr * rr);
      auto g = [&](const numeric& uu) {
        const numeric s = sqrt(rr * rr + uu * uu);
        const numeric d = s * s - bb * bb;
        const numeric root = d.is_positive() ? sqrt(d) : numeric(0);
        return (2 * root - bb * acos(bb / s > 1 ? numeric(1) : bb / s)) / s;
      };
      return e_val / (pi * rc) * tanh_sinh(g, u_lo, u_hi, tol / 100);
    };
    auto ring = [&](const numeric& rr) { return 2 * pi * rr * pressure(rr); };
    const numeric got = tanh_sinh(ring, 0, bb, tol) + tanh_sinh(ring, bb, aa, tol);
    const numeric want = e_val * (aa * z + pow(aa * aa - bb * bb, numeric(3, 2)) / (3 * rc));
    CHECK(abs(got / want - 1) < tol);
  }
}

// ---- 2D Hertz line contact and the local (Winkler, brush) laws ------------------------------

#include <elfric/laws/brush.hpp>
#include <elfric/laws/cylinder.hpp>
#include <elfric/laws/winkler.hpp>

TEST_CASE("symbolic: cylinder dp/da >= 0", "[symbolic][monotone][force][cylinder]") {
  // symbolic: cylinder (2D Hertz, lambda = a): dp/da >= 0 and the integral of p is P(a)
  const ex p = E / (2 * R) * sqrt(a * a - r * r);  // cylinder.hpp
  const ex dp = p.diff(a);
  CHECK(certified_sign(on_area(dp, a)) == 1);
  CHECK(certified_sign(normal(dp.subs(r == 0))) == 1);
  // ∫_{−a}^{a} p dx with a primitive verified by differentiation: P = πE*a²/(4R).
  const ex prim = E / (2 * R) * (r * sqrt(a * a - r * r) / 2 + a * a / 2 * asin(r / a));
  CHECK(identical_radical(prim.diff(r), p, a));
  CHECK(identical(prim.subs(r == a) - prim.subs(r == -a), Pi * E * a * a / (4 * R)));
  const elfric::cylinder_law law(2.0e5, 0.05);
  const double aa = 1e-3;
  CHECK_THAT(law.force(aa), Catch::Matchers::WithinRel(to_double(Pi * E * a * a / (4 * R), {{E, 2.0e5}, {R, 0.05}, {a, aa}}), 1e-14));
  for (double rho : {0.0, 0.5, 0.9})
    CHECK_THAT(law.pressure(rho * aa, aa),
               Catch::Matchers::WithinRel(to_double(p, {{E, 2.0e5}, {R, 0.05}, {a, aa}, {r, rho * aa}}), 1e-13));
}

TEST_CASE("symbolic: Winkler and brush", "[symbolic][monotone][force][winkler][brush]") {
  // symbolic: Winkler and brush (local laws): dp/dzeta = k_z for any profile, and the forces of the
  // closed-form profiles
  const possymbol kz("k_z");
  // p = k_z(ζ − g(r)) inside the contact, for an arbitrary profile g: ∂p/∂ζ = k_z > 0.
  const ex p = kz * (zt - g1(r));
  CHECK(identical(p.diff(zt), kz));
  CHECK(certified_sign(p.diff(zt)) == 1);
  // Paraboloid g = r²/(2R): a = √(2Rζ); GiNaC integrates the polynomial itself.
  const possymbol rr("r");
  const ex pz = kz * (zt - rr * rr / (2 * R));
  const ex winkler_f = integral(rr, 0, sqrt(2 * R * zt), 2 * Pi * rr * pz).eval_integ();
  CHECK(identical(winkler_f, Pi * kz * R * zt * zt));       // docs/closed_forms.md §4
  const ex brush_f = integral(rr, -sqrt(2 * R * zt), sqrt(2 * R * zt), pz).eval_integ();
  CHECK(identical(brush_f, numeric(4, 3) * kz * zt * sqrt(2 * R * zt)));
  const elfric::winkler_law winkler(elfric::local_profile::paraboloid("winkler", 0.02), 3.0e12, 1.5e12);
  const elfric::brush_law brush(elfric::local_profile::paraboloid("brush", 0.02), 3.0e12, 1.5e12);
  const exmap v{{kz, 3.0e12}, {R, 0.02}, {zt, 1e-6}};
  CHECK_THAT(winkler.force(1e-6), Catch::Matchers::WithinRel(to_double(winkler_f, v), 1e-14));
  CHECK_THAT(brush.force(1e-6), Catch::Matchers::WithinRel(to_double(brush_f, v), 1e-14));
  // Winkler cone g = r tanθ (a = ζ/tanθ), GiNaC integrates: F = πk_zζ³/(3tan²θ).
  const possymbol tn("tan_theta_w");
  const ex cone_f = integral(rr, 0, zt / tn, 2 * Pi * rr * kz * (zt - rr * tn)).eval_integ();
  CHECK(identical(cone_f, Pi * kz * pow(zt, 3) / (3 * tn * tn)));
  // Winkler power g = c rⁿ, symbolic n: a primitive verified by differentiation, then c aⁿ = ζ
  // gives F = πk_z(n/(n + 2))ζa² (winkler.hpp).
  const ex power_prim = 2 * Pi * kz * (zt * rr * rr / 2 - c * pow(rr, n + 2) / (n + 2));
  CHECK(identical(power_prim.diff(rr), 2 * Pi * rr * kz * (zt - c * pow(rr, n))));
  const ex power_f = power_prim.subs(rr == a).subs(c == zt * pow(a, -n));
  CHECK(identical(power_f, Pi * kz * n / (n + 2) * zt * a * a));
  // Brush rounded punch h = ((|x| − b)₊)²/(2R) (a = b + √(2Rζ)): F' = 2k_z[bζ + (2/3)ζ√(2Rζ)] (brush.hpp).
  const ex w = sqrt(2 * R * zt);
  const ex punch_f = 2 * (integral(rr, 0, b, kz * zt).eval_integ() +
                          integral(rr, b, b + w, kz * (zt - pow(rr - b, 2) / (2 * R))).eval_integ());
  CHECK(identical(punch_f, 2 * kz * (b * zt + numeric(2, 3) * zt * w)));
  {
    const elfric::winkler_law wc(elfric::local_profile::cone("winkler", 0.3), 3.0e12, 1.5e12);
    const elfric::winkler_law wp(elfric::local_profile::power("winkler", 40.0, 3.0), 3.0e12, 1.5e12);
    const elfric::brush_law bp(elfric::local_profile::rounded_punch("brush", 1e-3, 0.02), 3.0e12, 1.5e12);
    const exmap vc{{kz, 3.0e12}, {tn, std::tan(0.3)}, {zt, 1e-6}};
    CHECK_THAT(wc.force(1e-6), Catch::Matchers::WithinRel(to_double(cone_f, vc), 1e-14));
    const exmap vp{{kz, 3.0e12}, {n, 3.0}, {zt, 1e-6}, {a, wp.contact_radius(1e-6)}};
    CHECK_THAT(wp.force(1e-6), Catch::Matchers::WithinRel(to_double(power_f, vp), 1e-13));
    const exmap vb{{kz, 3.0e12}, {b, 1e-3}, {R, 0.02}, {zt, 1e-6}};
    CHECK_THAT(bp.force(1e-6), Catch::Matchers::WithinRel(to_double(punch_f, vb), 1e-14));
  }
  for (double rho : {0.0, 0.4, 0.9}) {
    const double rv = rho * std::sqrt(2 * 0.02 * 1e-6);
    const double expect = to_double(kz * (zt - r * r / (2 * R)), {{kz, 3.0e12}, {R, 0.02}, {zt, 1e-6}, {r, rv}});
    CHECK_THAT(winkler.pressure(rv, 1e-6), Catch::Matchers::WithinRel(expect, 1e-13));
    CHECK_THAT(brush.pressure(rv, 1e-6), Catch::Matchers::WithinRel(expect, 1e-13));
    CHECK_THAT(pressure_rate(winkler, rv, 1e-6), Catch::Matchers::WithinRel(3.0e12, 1e-7));
  }
}
