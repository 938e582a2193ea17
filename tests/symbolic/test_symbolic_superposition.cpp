// SPDX-License-Identifier: MIT
// The reduced closed forms (Cattaneo–Mindlin, the paper's eqs. 17–21, Mindlin's ξ(Q) and cyclic energy)
// derived symbolically from the engine's band sums, for any F_z and then Hertz and the power law;
// the engine itself is compared numerically with the same expressions.
#include <cmath>
#include <vector>

#include <catch2/catch.hpp>
#include <ginac/ginac.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>

#include "symbolic_support.hpp"

using namespace GiNaC;
using elfric::symbolic::identical;

// An abstract normal law: Fz(λ) and a primitive Gz with Gz' = Fz (∫F enters the energy).
DECLARE_FUNCTION_1P(Fz)
REGISTER_FUNCTION(Fz, dummy())
static ex primitive_derivative(const ex& s, unsigned) { return Fz(s); }
DECLARE_FUNCTION_1P(Gz)
REGISTER_FUNCTION(Gz, derivative_func(primitive_derivative))

namespace {

const possymbol f("f"), kappa("kappa"), zt("zeta"), xi("xi"), E("E"), R("R"), gstar("Gstar");
const possymbol level1("zeta1_star"), level2("zeta2_star"), u("u"), v("v"), n("n"), C("C");

// The engine's state as symbols: bands (level_j, w_j) bottom to top, the top band ending at λ.
struct sym_band {
  ex level, weight;
};
// F_x = Σ w_j [F(λ_{j+1}) − F(λ_j)] and ξ = κ Σ w_j (λ_{j+1} − λ_j) (tangential_law.hpp, docs/theory.md).
ex band_force(const std::vector<sym_band>& bands, const ex& top) {
  ex sum = 0;
  for (std::size_t j = 0; j < bands.size(); ++j) {
    const ex upper = j + 1 < bands.size() ? bands[j + 1].level : top;
    sum += bands[j].weight * (Fz(upper) - Fz(bands[j].level));
  }
  return sum;
}
ex band_displacement(const std::vector<sym_band>& bands, const ex& top) {
  ex sum = 0;
  for (std::size_t j = 0; j < bands.size(); ++j) {
    const ex upper = j + 1 < bands.size() ? bands[j + 1].level : top;
    sum += kappa * bands[j].weight * (upper - bands[j].level);
  }
  return sum;
}
// The slip front where the band sums give the imposed ξ (linear in the level).
ex front_for(const std::vector<sym_band>& bands, const ex& top, const ex& imposed, const symbol& front) {
  return lsolve(band_displacement(bands, top) == imposed, front);
}

// Hertz F = (4/3)E*√R ζ^{3/2} and the power law F = C ζ^m, m = (n+1)/n, with their primitives.
const ex hertz_c = numeric(4, 3) * E * sqrt(R);
ex as_hertz(const ex& e) {
  return elfric::symbolic::canonical_arguments(e).subs(lst{Gz(wild(0)) == numeric(2, 5) * hertz_c * pow(wild(0), numeric(5, 2)),
                    Fz(wild(0)) == hertz_c * pow(wild(0), numeric(3, 2))});
}
const ex power_m = (n + 1) / n;
ex as_power(const ex& e) {
  return elfric::symbolic::canonical_arguments(e).subs(lst{Gz(wild(0)) == C * pow(wild(0), power_m + 1) / (power_m + 1),
                    Fz(wild(0)) == C * pow(wild(0), power_m)});
}

// The paper's numbers (ζ* = 0.8 example and §5): f = 0.2, κ = 1.5, ζ1 = 1; Hertz with E* = R = 1.
constexpr double f_val = 0.2, kappa_val = 1.5, zeta_val = 1.0;
const elfric::hertz_law hertz(1.0, 1.0);
const elfric::power_law power_lw(1.0, 0.8, 1.5);
template <class Law>
exmap numbers(const Law& law) {
  // C for the power law from the code's own F at ζ = 1 (F = C ζ^m defines C); R = 1 for Hertz.
  return {{f, f_val}, {kappa, kappa_val}, {zt, zeta_val}, {E, 1.0}, {R, 1.0}, {n, 1.5}, {C, law.force(1.0)}};
}
template <class Law>
double evaluate(const Law& law, const ex& e, const exmap& extra = {}) {
  exmap values = numbers(law);
  for (const auto& [k, val] : extra) values[k] = val;
  const ex concrete = std::is_same_v<Law, elfric::hertz_law> ? as_hertz(e) : as_power(e);
  const ex val = evalf(concrete.subs(values));
  REQUIRE(is_a<numeric>(val));
  return ex_to<numeric>(val).to_double();
}

}  // namespace

TEST_CASE("symbolic: Cattaneo-Mindlin band sums", "[symbolic][superposition]") {
  // symbolic: Cattaneo-Mindlin loading from the band sums, F_x = f[F(zeta) - F(zeta*)]
  // Normal step to ζ (one band w = 0), tangential step to ξ: the overwrite leaves w = f above ζ*.
  const std::vector<sym_band> bands{{0, 0}, {level1, f}};
  const ex front = front_for(bands, zt, xi, level1);
  CHECK(identical(front, zt - xi / (f * kappa)));
  const ex fx = band_force(bands, zt).subs(level1 == front);
  CHECK(identical(fx, f * (Fz(zt) - Fz(zt - xi / (f * kappa)))));

  // The engine, for Hertz and the power law: the same F_x and the same front level.
  auto run = [&](const auto& law) {
    const elfric::tangential_law engine(law, f_val, kappa_val);
    for (double xi_val : {0.01, 0.1, 0.22, 0.29}) {
      elfric::dynamic_state st;
      engine.step_normal(st, zeta_val);
      engine.step_tangential(st, xi_val);
      REQUIRE(st.bands.size() == 2);
      CHECK_THAT(st.tangential_force, Catch::Matchers::WithinRel(evaluate(law, fx, {{xi, xi_val}}), 1e-13));
      CHECK_THAT(st.bands[1].level, Catch::Matchers::WithinRel(evaluate(law, front, {{xi, xi_val}}), 1e-14));
    }
  };
  run(hertz);
  run(power_lw);
}

TEST_CASE("symbolic: paper's eqs. 17-21", "[symbolic][superposition][paper]") {
  // symbolic: the paper's eqs. (17)-(21) from a two-band superposition
  const possymbol xi1("xi1"), xi2("xi2");
  // (17): loading to ξ1 at ζ1 = ζ: one band w = f above ζ1*.
  const ex z1 = front_for({{0, 0}, {level1, f}}, zt, xi1, level1);
  CHECK(identical(z1, zt - xi1 / (f * kappa)));
  // Unloading to ξ2 < ξ1 (partial overlap): w = −f overwrites the top down to ζ2*.
  const std::vector<sym_band> bands{{0, 0}, {z1, f}, {level2, -f}};
  const ex z2 = front_for(bands, zt, xi2, level2);
  CHECK(identical(z2, zt + (xi2 - xi1) / (2 * f * kappa)));  // (20)
  // (19): the increment of the second step.
  const ex fx1 = band_force({{0, 0}, {z1, f}}, zt);
  const ex fx2 = band_force(bands, zt).subs(level2 == z2);
  CHECK(identical(fx2 - fx1, -2 * f * (Fz(zt) - Fz(z2))));
  CHECK(identical(xi2 - xi1, -2 * f * kappa * (zt - z2)));
  // (21)
  const ex eq21 = -f * Fz(zt) - f * Fz(zt - xi1 / (f * kappa)) + 2 * f * Fz(zt + (xi2 - xi1) / (2 * f * kappa));
  CHECK(identical(fx2, eq21));
  CHECK(identical(as_hertz(fx2), as_hertz(eq21)));
  CHECK(identical(as_power(fx2), as_power(eq21)));

  // The engine on the paper's path ξ1 = 0.22, ξ2 = 0.1 (ζ2* = 0.8).
  auto run = [&](const auto& law) {
    const elfric::tangential_law engine(law, f_val, kappa_val);
    elfric::dynamic_state st;
    engine.step_normal(st, zeta_val);
    engine.step_tangential(st, 0.22);
    engine.step_tangential(st, 0.1);
    REQUIRE(st.bands.size() == 3);
    const exmap path{{xi1, 0.22}, {xi2, 0.1}};
    CHECK_THAT(st.bands[2].level, Catch::Matchers::WithinRel(evaluate(law, z2, path), 1e-14));
    CHECK_THAT(st.bands[2].level, Catch::Matchers::WithinRel(0.8, 1e-14));
    CHECK_THAT(st.tangential_force, Catch::Matchers::WithinRel(evaluate(law, eq21, path), 1e-13));
  };
  run(hertz);
  run(power_lw);
}

TEST_CASE("symbolic: Mindlin's xi(Q)", "[symbolic][superposition][mindlin]") {
  // symbolic: Mindlin's xi(Q) for Hertz and its power-law analogue
  const ex fx = f * (Fz(zt) - Fz(zt - xi / (f * kappa)));  // from the band sums (above)
  // Hertz: u = (1 − Q/(fP))^{1/3} ∈ (0, 1), so Q/(fP) = 1 − u³ and Mindlin's ξ = fκζ(1 − u²).
  const ex p_force = as_hertz(Fz(zt));
  const ex xi_mindlin = f * kappa * zt * (1 - pow(u, 2));
  CHECK(identical(as_hertz(fx).subs(xi == xi_mindlin), f * p_force * (1 - pow(u, 3))));
  // Mindlin's prefactor: fκζ = 3fPX/(16a) with X = 1/G*, κ = E*/(4G*), a = √(Rζ).
  const ex a = sqrt(R * zt);
  CHECK(identical((f * kappa * zt).subs(kappa == E / (4 * gstar)), 3 * f * p_force / (16 * gstar * a)));
  // Stick radius c/a = √(ζ*/ζ) = u = (1 − Q/(fP))^{1/3}.
  CHECK(identical(sqrt(normal((zt - xi_mindlin / (f * kappa)) / zt)), u));
  // Power law F = Cζ^m: v = (1 − Q/(fP))^{1/m}, ξ = fκζ(1 − v).
  const ex xi_power = f * kappa * zt * (1 - v);
  CHECK(identical(as_power(fx).subs(xi == xi_power), f * as_power(Fz(zt)) * (1 - pow(v, power_m))));

  // The engine reaches Q = q fP at Mindlin's ξ(q), power law n = 1.5.
  const elfric::tangential_law engine(power_lw, f_val, kappa_val);
  for (double q : {0.05, 0.5, 0.95}) {
    elfric::dynamic_state st;
    engine.step_normal(st, zeta_val);
    const double v_val = std::pow(1 - q, 1 / 1.6666666666666667);
    engine.step_tangential(st, evaluate(power_lw, xi_power, {{v, v_val}}));
    CHECK_THAT(st.tangential_force / (f_val * power_lw.force(zeta_val)), Catch::Matchers::WithinRel(q, 1e-13));
  }
}

TEST_CASE("symbolic: cyclic energy from band sums", "[symbolic][superposition][energy]") {
  // symbolic: the cyclic energy from the band sums equals the general formula and Mindlin's
  const possymbol front("zeta_r");
  // Steady loop between ±ξ*, ξ* = fκ(ζ − ζ*). Reloading from −ξ*: w = −f on [ζ*, ζ_r], +f above.
  const ex amplitude = f * kappa * (zt - level1);
  const std::vector<sym_band> reload{{0, 0}, {level1, -f}, {front, f}};
  const std::vector<sym_band> unload{{0, 0}, {level1, f}, {front, -f}};
  const ex zr_re = front_for(reload, zt, xi, front), zr_un = front_for(unload, zt, xi, front);
  const ex fx_re = band_force(reload, zt).subs(front == zr_re);
  const ex fx_un = band_force(unload, zt).subs(front == zr_un);
  // The branches close the loop: ζ_r runs from ζ to ζ* and the force from ∓Q* to ±Q*.
  const ex q_star = f * (Fz(zt) - Fz(level1));
  CHECK(identical(zr_re.subs(xi == -amplitude), zt));
  CHECK(identical(fx_re.subs(xi == amplitude), q_star));
  CHECK(identical(fx_un.subs(xi == -amplitude), -q_star));
  // W = ∮ F_x dξ = ∫_{−ξ*}^{ξ*} (F_re − F_un) dξ with a primitive verified by differentiation.
  auto primitive = [&](const ex& fx, const ex& zr) {
    // fx = A + B·F(ζ_r(ξ)), ζ_r linear in ξ: primitive A ξ + B G(ζ_r)/ζ_r'.
    const ex slope = zr.diff(xi);
    const ex fx_c = elfric::symbolic::canonical_arguments(fx).expand();
    const ex f_zr = elfric::symbolic::canonical_arguments(Fz(zr));
    const ex b_coef = fx_c.coeff(f_zr, 1);
    const ex a_coef = fx_c - b_coef * f_zr;
    REQUIRE(!a_coef.has(xi));
    return a_coef * xi + b_coef * Gz(zr) / slope;
  };
  const ex prim = primitive(fx_re, zr_re) - primitive(fx_un, zr_un);
  CHECK(identical(prim.diff(xi), fx_re - fx_un));
  const ex w_bands = prim.subs(xi == amplitude) - prim.subs(xi == -amplitude);
  // docs/closed_forms.md §7, general profile: W = 4f²κ[(ζ − ζ*)(F(ζ) + F(ζ*)) − 2∫_{ζ*}^{ζ} F].
  const ex w_general =
      4 * f * f * kappa * ((zt - level1) * (Fz(zt) + Fz(level1)) - 2 * (Gz(zt) - Gz(level1)));
  CHECK(identical(w_bands, w_general));

  // Hertz: ζ* = ζu², q = 1 − u³; Mindlin W = (9f²P²X/(10a))[1 − (1−q)^{5/3} − (5q/6)(1 + (1−q)^{2/3})].
  const ex p_force = as_hertz(Fz(zt)), a = sqrt(R * zt), q = 1 - pow(u, 3);
  const ex w_mindlin = 9 * f * f * p_force * p_force / (10 * gstar * a) *
                       (1 - pow(u, 5) - 5 * q / 6 * (1 + pow(u, 2)));
  const ex w_hertz = as_hertz(w_general).subs(lst{level1 == zt * pow(u, 2), kappa == E / (4 * gstar)});
  CHECK(identical(w_hertz, w_mindlin));
  // Power law: the same formula with F = Cζ^m, ζ* = ζv; n = 2 (m = 3/2) is Hertz's bracket.
  const ex w_power = as_power(w_general).subs(level1 == zt * v);
  const ex bracket = 4 * f * f * kappa * C * pow(zt, power_m + 1) *
                     ((1 - v) * (1 + pow(v, power_m)) - 2 * (1 - pow(v, power_m + 1)) / (power_m + 1));
  CHECK(identical(w_power, bracket));

  // The engine's exact dissipation over the second cycle (a numerical cross-check).
  auto run = [&](const auto& law, double q_val) {
    const elfric::tangential_law engine(law, f_val, kappa_val);
    elfric::dynamic_state st;
    engine.step_normal(st, zeta_val);
    const double fp = f_val * law.force(zeta_val);
    const double z_star = elfric::approach(law, law.force(zeta_val) - q_val * fp / f_val);
    const double amp = f_val * kappa_val * (zeta_val - z_star);
    engine.step_tangential(st, amp);
    engine.step_tangential(st, -amp);
    const double before = st.dissipation;
    engine.step_tangential(st, amp);
    engine.step_tangential(st, -amp);
    const double expect = evaluate(law, w_general, {{level1, z_star}});
    CHECK_THAT(st.dissipation - before, Catch::Matchers::WithinRel(expect, 1e-9));
  };
  for (double q_val : {0.1, 0.5, 0.9}) {
    run(hertz, q_val);
    run(power_lw, q_val);
  }
}
