// SPDX-License-Identifier: MIT
// elfric impact: the oblique impact of elastic bodies with friction, one CSV row per incidence.
#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include <elfric/models/oblique_impact.hpp>
#include <elfric/models/parse.hpp>

#include "common.hpp"
#include "engine_setup.hpp"
#include "plot.hpp"

namespace elfric::cli {

namespace {
struct impact_options_cli {
  law_options law;
  double mass = -1, gyration = 0.4, friction = -1, normal_velocity = -1;
  std::optional<double> kappa;
  std::string bodies = "base", psi, tangential_velocity, plot, merge_rule;
  int steps = 2000, capacity = 0;
  bool trace = false;
};

impact_masses masses_of(const impact_options_cli& o) {
  if (o.bodies == "base") return impact_masses::body_on_base(o.mass, o.gyration);
  if (o.bodies == "equal") return impact_masses::equal_bodies(o.mass, o.gyration);
  throw input_error(fmt::format("--bodies = '{}' must be base or equal", o.bodies));
}

/// The tangential speeds asked for: --vt directly, or --psi as multiples of fκv_n.
std::vector<double> tangential_speeds(const impact_options_cli& o, double kappa) {
  if (o.psi.empty() == o.tangential_velocity.empty()) throw input_error("give exactly one of --psi and --vt");
  if (!o.tangential_velocity.empty()) return parse_number_list(o.tangential_velocity, "--vt");
  std::vector<double> speeds;
  for (double psi : parse_number_list(o.psi, "--psi")) speeds.push_back(psi * o.friction * kappa * o.normal_velocity);
  return speeds;
}

/// Two different elastic --body: the impact model has one material (masses, χ, no β-coupling).
void require_one_material(const law_options& law) {
  if (law.bodies.size() != 2 || law.bodies[1] == "rigid") return;
  const auto pair = make_pair(law.bodies);
  if (pair->dundurs_alpha() != 0 || pair->dundurs_beta() != 0)
    throw input_error(fmt::format("--body is given two different bodies ('{}', '{}'): impacts of dissimilar "
                                  "bodies are not modelled; give one --body (or '--body rigid' as the second)",
                                  law.bodies[0], law.bodies[1]));
}

/// Rigid Coulomb's ψ_out as a function over [lo, hi], sampled finely and at its kinks ψ_in = ±4χ.
plot_series rigid_coulomb_curve(double lo, double hi, double chi) {
  plot_series curve{"rigid Coulomb", {}, {}, "lines lw 1 dt 2"};
  std::vector<double> psi;
  constexpr int samples = 400;
  for (int k = 0; k <= samples; ++k) psi.push_back(lo + (hi - lo) * k / samples);
  for (double kink : {-4 * chi, 4 * chi})
    if (kink > lo && kink < hi) psi.push_back(kink);
  std::sort(psi.begin(), psi.end());
  for (double p : psi) curve.x.push_back(p), curve.y.push_back(rigid_coulomb_psi_out(p, chi));
  return curve;
}

std::string run_impact(const impact_options_cli& o) {
  require_one_material(o.law);
  const auto [pair, law] = validate_law(o.law, o.friction, o.kappa);
  const impact_masses masses = masses_of(o);
  const merge_rule rule = parse_merge_rule(o.merge_rule, o.capacity);
  return std::visit(
      [&](const auto& l) -> std::string {
        using L = std::decay_t<decltype(l)>;
        if constexpr (!L::has_finite_approach) {
          throw input_error(fmt::format("law {} has no finite approach: an impact needs F_z(zeta) (use a reference depth)", l.name()));
        } else {
          const double kappa = compliance_ratio_for(l, pair, o.kappa);
          const std::vector<double> speeds = tangential_speeds(o, kappa);
          if (o.trace && speeds.size() != 1) throw input_error("--trace takes a single --psi or --vt");
          std::vector<oblique_impact_result> results;
          for (double vt : speeds) {
            results.push_back(with_capacity(o.capacity, [&]<class State>(State) {
              return oblique_impact<L, State>(l, o.friction, kappa, masses, {o.normal_velocity, vt},
                                              {o.steps, o.trace, rule});
            }));
            const auto& r = results.back();
            const double row[] = {r.psi_in, r.psi_out, r.tangential_velocity_out, r.normal_velocity_out, r.duration,
                                  r.max_normal_force, r.dissipation, r.energy_residual, r.normal_impulse, r.tangential_impulse};
            require_finite(row, fmt::format("the impact at --vn = {}, --mass = {}, v_t = {}", o.normal_velocity, o.mass, vt));
          }
          if (!o.plot.empty()) {  // before any output: a failed plot leaves stdout empty
            plot_series engine{"elastic, history engine", {}, {}, "linespoints lw 2 pt 7 ps 0.6"};
            double lo = 0, hi = 0;
            for (const auto& r : results) {
              engine.x.push_back(r.psi_in), engine.y.push_back(r.psi_out);
              lo = std::min(lo, r.psi_in), hi = std::max(hi, r.psi_in);
            }
            const plot_series rigid = rigid_coulomb_curve(lo, hi, results.front().chi);
            render_plot(o.plot, {fmt::format("Oblique impact, chi = {:.4g}", results.front().chi), "psi_{in} = v_t/(f kappa v_n)",
                                 "psi_{out}", {engine, rigid}, ""});
          }
          std::string out;
          if (o.trace) {
            out = "t,zeta,xi,Fz,Fx,regime\n";
            for (const auto& row : results.front().trace)
              out += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{}\n", row.time, row.zeta, row.xi,
                                 row.normal_force, row.tangential_force, regime_name(row.regime));
            return out;
          }
          out = "psi_in,psi_out,vt_in,vt_out,vn_out,chi,duration,max_Fz,dissipation,energy_residual,Jn,Jt\n";
          for (const auto& r : results)
            out += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.3e},{:.17g},{:.17g}\n",
                               r.psi_in, r.psi_out, r.psi_in * o.friction * kappa * o.normal_velocity,
                               r.tangential_velocity_out, r.normal_velocity_out, r.chi, r.duration, r.max_normal_force,
                               r.dissipation, r.energy_residual, r.normal_impulse, r.tangential_impulse);
          return out;
        }
      },
      law);
}
}  // namespace

void add_impact_command(CLI::App& root, command& selected) {
  auto o = std::make_shared<impact_options_cli>();
  CLI::App* sub = root.add_subcommand(
      "impact",
      std::string("Oblique impact with friction (Maw, Barber & Fawcett): the normal law and the history engine\n"
                  "integrated in time (velocity Verlet over exact straight segments), one row per incidence:\n"
                  "psi = v_t/(f kappa v_n,in) before and after on one tangential axis (psi_out < 0 < psi_in: the contact\n"
                  "point's tangential velocity reversed), chi = M_n/(2 kappa M_t) (sliding throughout for\n"
                  "psi_in >= 4 chi - 1: psi_out = psi_in - 4 chi), energy_residual = kinetic energy lost minus\n"
                  "the friction work (the integrator's error), Jn, Jt = impulses on the body (its centre and\n"
                  "spin change by -Jt/m and -Jt rho/I). --trace: the time history of one impact.\n") +
          units_note);
  add_law_options(*sub, o->law);
  sub->add_option("--mass", o->mass, "mass m of the (each) body")->transform(decimal_number())->required();
  sub->add_option("--gyration", o->gyration, "I/(m rho^2), rho = centre-to-contact distance (0.4: solid sphere)")->transform(decimal_number())
      ->capture_default_str();
  sub->add_option("--bodies", o->bodies, "base: one body on a fixed half-space; equal: two equal bodies")
      ->capture_default_str();
  sub->add_option("--friction", o->friction, "Coulomb coefficient f > 0")->transform(decimal_number())->required();
  sub->add_option("--kappa", o->kappa, "compliance ratio kappa (default: E*/(4G*) of the bodies)")->transform(decimal_number());
  sub->add_option("--vn", o->normal_velocity, "normal approach speed v_n > 0")->transform(decimal_number())->required();
  sub->add_option("--psi", o->psi, "incidences psi1,psi2,...: v_t = psi f kappa v_n");
  sub->add_option("--vt", o->tangential_velocity, "tangential contact-point speeds v1,v2,... (sliding + spin)");
  sub->add_option("--steps", o->steps, "time steps per frictionless contact duration")->transform(whole_number())->capture_default_str();
  sub->add_option("--capacity", o->capacity, "fixed memory of 4, 8, 16, 32 or 64 bands (default 0: exact)")->transform(whole_number())
      ->capture_default_str();
  sub->add_option("--merge-rule", o->merge_rule, merge_rule_help);
  sub->add_flag("--trace", o->trace, "print t,zeta,xi,Fz,Fx,regime for each step of one impact");
  sub->add_option("--plot", o->plot, "also render psi_out(psi_in) against rigid Coulomb to FILE.svg or FILE.png");
  sub->footer(law_list_help());
  sub->callback([o, &selected] { selected = [o] { return run_guarded([&] { return run_impact(*o); }); }; });
}

}  // namespace elfric::cli
