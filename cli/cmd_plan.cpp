// SPDX-License-Identifier: MIT
// elfric plan: the cheapest tangential model that keeps F_x within ε of f·F_z on a scene (models/tangential_plan.hpp).
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include <elfric/models/oblique_impact.hpp>
#include <elfric/models/parse.hpp>
#include <elfric/models/path_file.hpp>
#include <elfric/models/tangential_plan.hpp>

#include "common.hpp"
#include "engine_setup.hpp"

namespace elfric::cli {

namespace {
struct plan_options_cli {
  law_options law;
  double friction = -1, tolerance = -1, mass = -1, gyration = 0.4, normal_velocity = -1;
  std::optional<double> kappa;
  std::string path, impacts, bodies = "base", outputs = "fx";
  int steps = 2000;
};

bool dissipation_asked(const std::string& outputs) {
  if (outputs == "fx") return false;
  if (outputs == "fx,dissipation" || outputs == "dissipation,fx") return true;
  throw input_error(fmt::format("--outputs = '{}' must be fx or fx,dissipation", outputs));
}

/// The scene as laps from a virgin contact: the path file, or the exact trajectory of each impact.
template <class Law>
std::vector<plan_lap> scene_laps(const plan_options_cli& o, const Law& law, double kappa) {
  std::vector<plan_lap> laps;
  if (!o.path.empty()) {
    const load_path path = read_load_path(o.path, path_control::displacement);
    auto& lap = laps.emplace_back();
    for (const path_vertex& v : path.vertices) lap.push_back({v.first, v.second});
    return laps;
  }
  if (!(o.mass > 0)) throw input_error(fmt::format("--mass = {} must be > 0 with --impacts", o.mass));
  if (!(o.normal_velocity > 0)) throw input_error(fmt::format("--vn = {} must be > 0 with --impacts", o.normal_velocity));
  if (o.bodies != "base" && o.bodies != "equal")
    throw input_error(fmt::format("--bodies = '{}' must be base or equal", o.bodies));
  const impact_masses masses = o.bodies == "base" ? impact_masses::body_on_base(o.mass, o.gyration)
                                                  : impact_masses::equal_bodies(o.mass, o.gyration);
  for (double psi : parse_number_list(o.impacts, "--impacts")) {
    const auto r = oblique_impact<Law, dynamic_state>(law, o.friction, kappa, masses,
                                                      {o.normal_velocity, psi * o.friction * kappa * o.normal_velocity},
                                                      {o.steps, true});
    auto& lap = laps.emplace_back();
    for (const auto& row : r.trace) lap.push_back({row.zeta, row.xi});
  }
  return laps;
}

std::string run_plan(const plan_options_cli& o) {
  if (o.path.empty() == o.impacts.empty()) throw input_error("give exactly one of --path and --impacts");
  if (!(o.tolerance > 0 && o.tolerance < 1))
    throw input_error(fmt::format("--tolerance = {} must be in (0, 1): a fraction of f*Fz", o.tolerance));
  const bool dissipation = dissipation_asked(o.outputs);
  const auto [pair, law] = validate_law(o.law, o.friction, o.kappa);
  return std::visit(
      [&](const auto& l) -> std::string {
        using L = std::decay_t<decltype(l)>;
        if constexpr (!L::has_finite_approach) {
          throw input_error(fmt::format("law {} has no finite approach: the planner needs F_z(zeta)", l.name()));
        } else {
          if (!(o.friction > 0)) throw input_error(fmt::format("--friction = {} must be > 0", o.friction));
          const double kappa = compliance_ratio_for(l, pair, o.kappa);
          const tangential_plan plan =
              plan_tangential_model(l, o.friction, kappa, scene_laps(o, l, kappa), {o.tolerance, dissipation});
          std::string out = fmt::format("# tolerance {} of f*Fz over {} steps in contact; dissipation tracking {}\n",
                                        o.tolerance, plan.steps, plan.dissipation_needed ? "needed" : "not needed");
          out += "model,max_error,ns_per_step,bytes_per_contact,tracks_dissipation,chosen,merge_rule\n";
          for (std::size_t i = 0; i < plan.candidates.size(); ++i) {
            const plan_candidate& c = plan.candidates[i];
            const char* rule = !c.rule ? "" : *c.rule == merge_rule::force_relative ? "force_relative" : "least_bound";
            out += fmt::format("{},{:.3e},{:.1f},{},{},{},{}\n", c.model, c.max_error, c.ns_per_step, c.bytes,
                               c.tracks_dissipation ? "yes" : "no", plan.chosen == i ? "yes" : "", rule);
          }
          return out;
        }
      },
      law);
}
}  // namespace

void add_plan_command(CLI::App& root, command& selected) {
  auto o = std::make_shared<plan_options_cli>();
  CLI::App* sub = root.add_subcommand(
      "plan",
      std::string("Model only what a scene requires: runs the scene once with the exact history engine, then\n"
                  "every cheaper tangential model on it, and reports each one's max |Fx - Fx,exact|/(f Fz),\n"
                  "ns per step (measured here), bytes per contact and whether it can report dissipation;\n"
                  "'chosen' marks the first (cheapest) within --tolerance: none, cattaneo-mindlin (monotone),\n"
                  "masing-1 (one turning point), lookup-table, capacity-N (smallest N; merge rule least_bound,\n"
                  "and capacity-N-force-relative: force_relative, for impacts; column merge_rule), merge-1e-k\n"
                  "(largest delta), exact. The scene: --path (zeta,xi) or --impacts.\n") +
          units_note);
  add_law_options(*sub, o->law);
  sub->add_option("--friction", o->friction, "Coulomb coefficient f > 0")->transform(decimal_number())->required();
  sub->add_option("--kappa", o->kappa, "compliance ratio kappa (default: E*/(4G*) of the bodies)")->transform(decimal_number());
  sub->add_option("--tolerance", o->tolerance, "epsilon: the allowed error as a fraction of f*Fz")->transform(decimal_number())->required();
  sub->add_option("--outputs", o->outputs, "fx, or fx,dissipation (only models that track dissipation qualify)")
      ->capture_default_str();
  sub->add_option("--path", o->path, "CSV with a header and columns zeta,xi; '#' comments; '-' = stdin");
  sub->add_option("--impacts", o->impacts, "incidences psi1,psi2,...: oblique impacts at v_t = psi f kappa v_n");
  sub->add_option("--mass", o->mass, "with --impacts: mass m of the (each) body")->transform(decimal_number());
  sub->add_option("--gyration", o->gyration, "with --impacts: I/(m rho^2)")->transform(decimal_number())->capture_default_str();
  sub->add_option("--bodies", o->bodies, "with --impacts: base or equal")->capture_default_str();
  sub->add_option("--vn", o->normal_velocity, "with --impacts: normal approach speed v_n > 0")->transform(decimal_number());
  sub->add_option("--steps", o->steps, "with --impacts: time steps per frictionless contact duration")->transform(whole_number())
      ->capture_default_str();
  sub->footer(law_list_help());
  sub->callback([o, &selected] { selected = [o] { return run_guarded([&] { return run_plan(*o); }); }; });
}

}  // namespace elfric::cli
