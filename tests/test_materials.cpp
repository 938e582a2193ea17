// SPDX-License-Identifier: MIT
// Contact-pair constants E*, G*, κ and Dundurs α, β (Johnson 1985 §7.2; Dundurs 1969; docs/closed_forms.md §6).
#include <cmath>

#include <catch2/catch.hpp>

#include <elfric/models/material.hpp>

using namespace elfric;
using Catch::Matchers::WithinAbs;
using Catch::Matchers::WithinRel;

// κ = E*/(4G*) with 1/E* = 2(1−ν²)/E, 1/G* = 2(2−ν)/G: (2−ν)/(2(1−ν)) exactly (Mindlin 1949).
TEST_CASE("equal bodies: kappa", "[materials]") {
  // equal bodies: kappa = (2 - nu)/(2(1 - nu))
  for (double nu : {-0.9, 0.0, 0.25, 0.3, 0.33, 0.45, 0.5}) {
    INFO("nu = " << nu);
    const auto pair = contact_pair::equal(material(2.1e11, nu));
    CHECK_THAT(pair.compliance_ratio(), WithinRel((2 - nu) / (2 * (1 - nu)), 1e-12));
    CHECK_THAT(pair.effective_modulus(), WithinRel(2.1e11 / (2 * (1 - nu * nu)), 1e-12));
    CHECK(pair.dundurs_alpha() == 0.0);  // similar bodies: no coupling
    CHECK(pair.dundurs_beta() == 0.0);
  }
  CHECK_THAT(contact_pair::equal(material(1.0, 0.5)).compliance_ratio(), WithinRel(1.5, 1e-12));
  CHECK_THAT(contact_pair::equal(material(1.0, 0.0)).compliance_ratio(), WithinRel(1.0, 1e-12));
  // the tabulated 4-digit values of docs/closed_forms.md §6
  CHECK_THAT(contact_pair::equal(material(1.0, 0.3)).compliance_ratio(), WithinAbs(1.2143, 5e-5));
  CHECK_THAT(contact_pair::equal(material(1.0, 0.33)).compliance_ratio(), WithinAbs(1.2463, 5e-5));
}

// The formulas written out independently of models/material.cpp, for a dissimilar pair.
TEST_CASE("dissimilar pair: definitions", "[materials]") {
  // dissimilar pair: E*, G*, kappa, alpha, beta from their definitions
  const double e1 = 2.1e11, nu1 = 0.29, e2 = 7.0e10, nu2 = 0.34;
  const double g1 = e1 / (2 * (1 + nu1)), g2 = e2 / (2 * (1 + nu2));
  const auto pair = contact_pair::dissimilar(material(e1, nu1), material(e2, nu2));
  const double e_star = 1 / ((1 - nu1 * nu1) / e1 + (1 - nu2 * nu2) / e2);
  const double g_star = 1 / ((2 - nu1) / g1 + (2 - nu2) / g2);
  const double den = (1 - nu1) / g1 + (1 - nu2) / g2;
  CHECK_THAT(pair.effective_modulus(), WithinRel(e_star, 1e-12));
  CHECK_THAT(pair.effective_shear_modulus(), WithinRel(g_star, 1e-12));
  CHECK_THAT(pair.compliance_ratio(), WithinRel(e_star / (4 * g_star), 1e-12));
  CHECK_THAT(pair.dundurs_alpha(), WithinRel(((1 - nu1) / g1 - (1 - nu2) / g2) / den, 1e-12));
  CHECK_THAT(pair.dundurs_beta(), WithinRel(0.5 * ((1 - 2 * nu1) / g1 - (1 - 2 * nu2) / g2) / den, 1e-12));
  // body order flips the signs of α and β, not E*, G*, κ
  const auto swapped = contact_pair::dissimilar(material(e2, nu2), material(e1, nu1));
  CHECK_THAT(swapped.dundurs_alpha(), WithinRel(-pair.dundurs_alpha(), 1e-12));
  CHECK_THAT(swapped.dundurs_beta(), WithinRel(-pair.dundurs_beta(), 1e-12));
  CHECK_THAT(swapped.compliance_ratio(), WithinRel(pair.compliance_ratio(), 1e-12));
  // an override replaces κ only
  const auto measured = pair.with_compliance_ratio(1.26);
  CHECK(measured.compliance_ratio() == 1.26);
  CHECK(measured.compliance_ratio_closed_form() == pair.compliance_ratio());
}

// The reference paper's steel/aluminium pair (docs/closed_forms.md §6): steel ν = 0.30,
// G = 83 077 N/mm²; aluminium ν = 0.33, G = 22 556 N/mm². Absolute tolerances are half a
// unit of the last quoted digit.
TEST_CASE("steel/aluminium: paper's figures", "[materials][paper]") {
  // steel/aluminium: the reference paper's figures
  const auto steel = material::from_shear_modulus(83077, 0.30);
  const auto aluminium = material::from_shear_modulus(22556, 0.33);
  CHECK_THAT(steel.youngs_modulus(), WithinAbs(216000.2, 0.05));  // 2G(1+ν)
  CHECK_THAT(aluminium.youngs_modulus(), WithinAbs(59998.96, 0.005));
  const auto pair = contact_pair::dissimilar(steel, aluminium);
  CHECK_THAT(pair.effective_modulus(), WithinAbs(52452.5, 0.05));
  CHECK_THAT(pair.effective_shear_modulus(), WithinAbs(10581.9, 0.05));

  // reproduced: the equal ν = 0.5 pair with the same E* has G = E*/2 = 26 226.2; the
  // paper's 26 227 is the same figure from E rounded to 216 000 / 60 000 (26 226.6).
  const double g_eq = pair.equivalent_similar_shear_modulus();
  CHECK_THAT(g_eq, WithinAbs(26226.2, 0.05));
  CHECK(std::abs(g_eq - 26227) < 1.0);
  const auto rounded = contact_pair::dissimilar(material(216000, 0.30), material(60000, 0.33));
  CHECK(std::round(rounded.equivalent_similar_shear_modulus()) == 26227);

  // not reproduced: closed-form κ = 1.2392 against the paper's FE-measured 1.26 (−1.7 %)
  CHECK_THAT(pair.compliance_ratio(), WithinAbs(1.2392, 5e-5));
  CHECK_THAT(pair.compliance_ratio() / 1.26 - 1, WithinAbs(-0.0165, 5e-4));

  // not reproduced: β = −0.1345 (the paper's γ is algebraically β) against its 0.29
  CHECK_THAT(pair.dundurs_beta(), WithinAbs(-0.1345, 5e-5));
  CHECK_THAT(pair.dundurs_alpha(), WithinAbs(-0.558, 5e-4));
  // without the factor ½ one gets 0.269 — still not 0.29
  CHECK_THAT(-2 * pair.dundurs_beta(), WithinAbs(0.269, 5e-4));
  // 0.29 ≈ 0.2857 is steel against a rigid body: β = (1−2ν)/(2(1−ν))
  const auto steel_rigid = contact_pair::rigid(steel);
  CHECK_THAT(steel_rigid.dundurs_beta(), WithinRel((1 - 2 * 0.30) / (2 * (1 - 0.30)), 1e-12));
  CHECK_THAT(steel_rigid.dundurs_beta(), WithinAbs(0.2857, 5e-5));
}

TEST_CASE("rigid counterpart", "[materials]") {
  // rigid counterpart: E* = E/(1 - nu^2), alpha = 1, beta = (1 - 2nu)/(2(1 - nu))
  for (double nu : {0.0, 0.3, 0.5}) {
    INFO("nu = " << nu);
    const auto pair = contact_pair::rigid(material(2e11, nu));
    CHECK_THAT(pair.effective_modulus(), WithinRel(2e11 / (1 - nu * nu), 1e-12));
    CHECK(pair.dundurs_alpha() == 1.0);
    CHECK_THAT(pair.dundurs_beta(), WithinAbs((1 - 2 * nu) / (2 * (1 - nu)), 1e-15));
    // κ of one elastic body on a rigid one is the same as for two equal bodies
    CHECK_THAT(pair.compliance_ratio(), WithinRel((2 - nu) / (2 * (1 - nu)), 1e-12));
  }
}
