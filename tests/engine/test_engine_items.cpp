// SPDX-License-Identifier: MIT
// Issue 18's engine items (10, 11, 12, 14, 17, 18), each a path that failed before its fix.
#include <cmath>
#include <limits>
#include <string>

#include <catch2/catch.hpp>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>
#include <elfric/models/material.hpp>

using namespace elfric;
using Catch::Matchers::WithinRel;

namespace {
const hertz_law law(1.0, 1.0);
const double f = 0.3, kappa = 1.5;
}  // namespace

TEST_CASE("subnormal zeta then separation", "[engine][items]") {
  // Item 10: a contact at ζ = 5e-324 (the smallest subnormal) separating made the dissipation
  // NaN for the rest of the path; it must stay finite and non-decreasing.
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step(st, 5e-324, 1e-300);
  engine.step(st, -1.0, 0.0);
  engine.step(st, 0.5, 0.01);
  engine.step(st, 0.5, -0.01);
  CHECK(std::isfinite(st.dissipation));
  CHECK(st.dissipation > 0);
}

TEST_CASE("re-contact independent of the cut", "[engine][items]") {
  // re-contact does not depend on where the path is cut
  // Item 11: the straight segment from (−0.2, 0.1) to (0.5, 0.3) against the same segment with
  // a vertex where it crosses ζ = 0 (ξ = 0.1 + 0.2·2/7): the band formed on re-contact comes
  // from the part of the segment in contact only.
  const tangential_law engine(law, f, kappa);
  for (double xi1 : {0.3, 0.11, -0.2}) {
    dynamic_state straight, cut;
    for (auto* st : {&straight, &cut}) {
      engine.step(*st, 0.5, 0.1);
      engine.step(*st, -0.2, 0.1);
    }
    engine.step(straight, 0.5, xi1);
    engine.step(cut, 0.0, 0.1 + (xi1 - 0.1) * (0.2 / 0.7));
    engine.step(cut, 0.5, xi1);
    INFO("xi1 = " << xi1);
    CHECK_THAT(straight.tangential_force, WithinRel(cut.tangential_force, 1e-14));
    CHECK_THAT(straight.dissipation, WithinRel(cut.dissipation, 1e-12));
  }
}

TEST_CASE("flat punch dissipation at large scale", "[engine][items]") {
  // Item 12: flat punch a = 1 mm, steel, ζ = 1e6, ξ = ±5e4 gave negative dissipation; a flat
  // punch has no slip zone before gross slip, so every step dissipates exactly nothing.
  const auto pair = contact_pair::equal(material(2.1e11, 0.3));
  const tangential_law engine(flat_punch_law(pair.effective_modulus(), 0.001), f, pair.compliance_ratio());
  dynamic_state st;
  double last = 0;
  for (double xi : {0.0, 5e4, -5e4, 5e4, -5e4, 2e4}) {
    engine.step(st, 1e6, xi);
    CHECK(st.dissipation >= last);
    last = st.dissipation;
  }
  CHECK(st.dissipation == 0);
}

TEST_CASE("force control below the sliding limit", "[engine][items]") {
  // force control just below the sliding limit
  // Item 14: the documented test is |F_x| < f F_z, so the largest double below f F_z is accepted
  // (and lands within 1e-12 f F_z of it); f F_z itself is refused.
  const tangential_law engine(law, f, kappa);
  for (double fz : {1.0, 1e-3, 7.5}) {
    dynamic_state st;
    engine.step_force(st, fz, 0.2 * f * fz);
    const double limit = f * fz;
    CHECK_NOTHROW(engine.step_force(st, fz, std::nextafter(limit, 0.0)));
    CHECK(std::abs(st.tangential_force - limit) <= 1e-12 * limit);
    CHECK_NOTHROW(engine.step_force(st, fz, -limit * (1 - 1e-15)));
    CHECK_THROWS_AS(engine.step_force(st, fz, limit), model_error);
  }
}

TEST_CASE("force control far from xi = 0", "[engine][items]") {
  // Item 17: after a gross slip to ξ = 1e6 f κ ζ, force control hit its targets only to 1.2e-7
  // f F_z because ξ1 − ξ0 was rounded to an ulp of ξ. Δξ is now kept relative to the segment.
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step(st, 0.5, 0.0);
  engine.step(st, 0.5, 1e6 * f * kappa * 0.5);
  const double fz = law.force(0.5);
  for (double share : {0.5, -0.3, 0.7, 0.1, -0.9, 0.5}) {
    engine.step_force(st, fz, share * f * fz);
    CHECK(std::abs(st.tangential_force - share * f * fz) <= 1e-12 * f * fz);
  }
}

TEST_CASE("merged weights at tiny scales and f = 0", "[engine][items]") {
  // Item 18. (a) merged weights stay within [−f, f] on fixed_state<4>; (b) error_bound does not
  // underflow at force scales near 1e-204 (s1·s2 was formed first) and bounds the error there;
  // (d) with f = 0 a sliding contact has no stick zone (stick = 0, not 1).
  const tangential_law engine(law, f, kappa);
  for (double scale : {1.0, 1e-136}) {  // ζ = 1e-136: F ~ 1e-204
    fixed_state<4> four;
    dynamic_state exact;
    const double z = scale, x = f * kappa * scale;
    const double path[][2] = {{1, 0}, {1, 0.9}, {0.9, -0.7}, {0.95, 0.5}, {0.8, -0.3}, {0.9, 0.2},
                              {0.85, -0.1}, {0.97, 0.05}, {0.7, -0.4}, {0.75, 0.3}, {0.6, -0.2}};
    for (const auto& [zs, xs] : path) {
      engine.step(four, zs * z, xs * x);
      engine.step(exact, zs * z, xs * x);
      for (std::size_t j = 0; j < four.bands.size(); ++j) REQUIRE(std::abs(four.bands[j].weight) <= f);
      INFO("scale " << scale << ": Fx = " << four.tangential_force << ", exact " << exact.tangential_force);
      REQUIRE(std::abs(four.tangential_force - exact.tangential_force) <=
              four.error_bound + 1e-13 * f * law.force(z));
    }
  }
  const tangential_law frictionless(law, 0.0, kappa);
  dynamic_state st;
  frictionless.step(st, 0.5, 0.0);
  const auto r = frictionless.step(st, 0.5, 0.1);
  CHECK(r.regime == step_regime::gross_slip);
  CHECK(frictionless.slip(st).stick_radius == 0);
}

TEST_CASE("refused displacement steps", "[engine][items]") {
  // Non-finite ζ or ξ is invalid_parameter, and the state is left alone (it used to be taken
  // as a separation, or to poison ξ with NaN).
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step(st, 0.5, 0.1);
  const double fx = st.tangential_force;
  CHECK_THROWS_AS(engine.step(st, std::nan(""), 0.1), invalid_parameter);
  CHECK_THROWS_AS(engine.step(st, 0.5, std::numeric_limits<double>::infinity()), invalid_parameter);
  CHECK_THROWS_AS(engine.step(st, 1e300, 0.1), invalid_parameter);  // F_z overflows
  CHECK(st.tangential_force == fx);
  CHECK(st.lambda == 0.5);
  // ζ, ξ and Δξ are tested together (detail::all_finite); the refusal still names the bad one,
  // and finite extremes (subnormal, -0) pass.
  const double inf = std::numeric_limits<double>::infinity();
  const auto refused = [&](dynamic_state& s, double zeta, double xi) -> std::string {
    try {
      engine.step(s, zeta, xi);
    } catch (const invalid_parameter& e) {
      return e.parameter();
    }
    return "accepted";
  };
  CHECK(refused(st, -inf, 0.1) == "zeta");
  CHECK(refused(st, std::nan(""), std::nan("")) == "zeta");
  CHECK(refused(st, 0.5, -inf) == "xi");
  CHECK(refused(st, 0.5, std::nan("")) == "xi");
  CHECK(st.tangential_force == fx);
  dynamic_state far;
  CHECK(refused(far, 0.5, 1e308) == "accepted");
  CHECK(refused(far, 0.5, -1e308) == "xi");  // Δξ overflows
  CHECK(far.xi == 1e308);
  dynamic_state tiny;
  CHECK(refused(tiny, 4.9e-324, -0.0) == "accepted");
  CHECK(refused(tiny, 0.5, 4.9e-324) == "accepted");
}

TEST_CASE("subnormal f or kappa refused", "[engine][items]") {
  // Issue 18, item 5, in the library (the CLI, C API and Python inherit it): κ or f below the
  // smallest normal double makes ξ/(fκ) overflow and F_x NaN, so the engine refuses them.
  CHECK_THROWS_AS(tangential_law(law, f, 1e-320), invalid_parameter);
  CHECK_THROWS_AS(tangential_law(law, 1e-320, kappa), invalid_parameter);
  CHECK_NOTHROW(tangential_law(law, 0.0, kappa));
  CHECK_NOTHROW(tangential_law(law, f, std::numeric_limits<double>::min()));
}

TEST_CASE("force control from far apart", "[engine][items]") {
  // From ζ0 = −1e300 to a tiny F_z only the last 1e-500 of the segment is in contact, so the
  // segment's ξ that gives F_x exceeds any double (a fuzz seed found ξ = inf): refused, state kept.
  const tangential_law engine(law, f, kappa);
  dynamic_state st;
  engine.step_normal(st, -1e300);
  CHECK_THROWS_AS(engine.step_force(st, 1e-300, 0.5 * f * 1e-300), model_error);
  CHECK(st.lambda == -1e300);
  CHECK(st.xi == 0);
  engine.step_force(st, 1e-300, 0.0);  // no tangential force: Δξ = 0, accepted
  CHECK(std::isfinite(st.xi));
}

TEST_CASE("separation independent of the cut", "[engine][items]") {
  // A segment from contact to apart (ζ1 < 0) moves the contact only until ζ = 0: its
  // dissipation must equal that of the same segment with a vertex where it crosses ζ = 0.
  // Before, the springs leaving saw the whole Δξ over the in-contact part (a spurious slip).
  const tangential_law engine(law, f, kappa, {.merge_tolerance = 0, .track_dissipation = true});
  for (double xi1 : {0.3, 0.05, -0.2, 0.1}) {
    dynamic_state straight, cut;
    for (auto* st : {&straight, &cut}) {
      engine.step(*st, 0.5, 0.1);
      engine.step(*st, 0.7, 0.02);
    }
    engine.step(straight, -0.2, xi1);
    engine.step(cut, 0.0, 0.02 + (xi1 - 0.02) * (0.7 / 0.9));
    engine.step(cut, -0.2, xi1);
    INFO("xi1 = " << xi1);
    CHECK_THAT(straight.dissipation, WithinRel(cut.dissipation, 1e-12));
    CHECK(straight.tangential_force == 0);
  }
}

TEST_CASE("no-slip retrace into separation", "[engine][items]") {
  // A rise from apart with |dξ| < fκ dζ sticks everywhere (Walton); retracing it back to the
  // same point apart, every spring leaves with zero elongation: no work is dissipated. (Found
  // by the node bed's tests: it was 1.35e-5 here, against 3e-19 for a 20000-spring bed.)
  const tangential_law engine(hertz_law(1.0, 1.0), 0.3, 1.2, {.merge_tolerance = 0, .track_dissipation = true});
  dynamic_state st;
  engine.step(st, -0.0651, -0.2809);
  engine.step(st, 0.7958, -0.3690);
  engine.step(st, -0.0651, -0.2809);
  CHECK(std::abs(st.dissipation) <= 1e-15);
}
