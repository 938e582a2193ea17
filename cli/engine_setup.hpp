// SPDX-License-Identifier: MIT
// What the path-driven subcommands share: f, κ and the control mode validated once; one path vertex as one engine step.
#pragma once
#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/models/material.hpp>
#include <elfric/models/parse.hpp>
#include <elfric/models/path_file.hpp>

#include "common.hpp"

namespace elfric::cli {

// f and κ are 0 or normal doubles: a denormal κ or f makes ξ/(fκ) overflow (Fx = NaN).
/// f and κ by the engine's own rules (laws/errors.hpp, as tangential_law's constructor applies
/// them), checked before any file is read; the message names the option.
inline void check_friction(double f) { detail::require_zero_or_normal("tangential law", "--friction", f); }

inline void check_kappa(const std::optional<double>& kappa) {
  if (kappa) detail::require_normal_positive("tangential law", "--kappa", *kappa);
}

inline path_control parse_control(const std::string& control) {
  if (control != "displacement" && control != "force")
    throw input_error(fmt::format("--control = '{}' must be displacement or force", control));
  return control == "force" ? path_control::force : path_control::displacement;
}

/// The regime's name in CSV output.
inline const char* regime_name(step_regime r) {
  switch (r) {
    case step_regime::stuck: return "stuck";
    case step_regime::partial_slip: return "partial-slip";
    case step_regime::gross_slip: return "gross-slip";
    case step_regime::separated: return "separated";
  }
  return "";
}

/// What every path-driven subcommand reads: the law, f, κ, the path file and its control mode, --plot.
struct path_options {
  law_options law;
  double friction = -1;
  std::optional<double> kappa;
  std::string path, control = "displacement", plot;
};

/// Registers path_options on `sub`; --plot's text says what the subcommand draws.
inline void add_path_options(CLI::App& sub, path_options& o, const std::string& plot_help) {
  add_law_options(sub, o.law);
  sub.add_option("--friction", o.friction, "Coulomb coefficient f >= 0")->transform(decimal_number())->required();
  sub.add_option("--kappa", o.kappa, "compliance ratio kappa (default: E*/(4G*) of the bodies)")->transform(decimal_number());
  sub.add_option("--path", o.path,
                 "CSV with a header: columns zeta,xi (displacement) or Fz,Fx (force); '#' comments; '-' = stdin")
      ->required();
  sub.add_option("--control", o.control, "displacement (zeta,xi) or force (Fz,Fx)")->capture_default_str();
  sub.add_option("--plot", o.plot, plot_help);
}

/// The law and its bodies, with f and κ validated: what every engine-driven subcommand needs.
struct law_setup {
  std::optional<contact_pair> pair;
  any_law law;
};
inline law_setup validate_law(const law_options& law, double friction, const std::optional<double>& kappa) {
  auto pair = make_friction_pair(law.bodies);
  any_law made = make_law(law, pair);
  check_friction(friction);
  check_kappa(kappa);
  return {std::move(pair), std::move(made)};
}

/// The same plus the control mode, validated before any file is read.
struct path_setup {
  std::optional<contact_pair> pair;
  any_law law;
  path_control control;
};
inline path_setup validate(const path_options& o) {
  auto [pair, law] = validate_law(o.law, o.friction, o.kappa);
  return {std::move(pair), std::move(law), parse_control(o.control)};
}

/// Calls run(State{}) with the engine memory --capacity names: dynamic_state for 0 (exact),
/// fixed_state<N> for N = 4, 8, 16, 32, 64.
template <class Run>
auto with_capacity(int capacity, Run&& run) {
  switch (capacity) {
    case 0: return run(dynamic_state{});
    case 4: return run(fixed_state<4>{});
    case 8: return run(fixed_state<8>{});
    case 16: return run(fixed_state<16>{});
    case 32: return run(fixed_state<32>{});
    case 64: return run(fixed_state<64>{});
    default: throw input_error(fmt::format("--capacity = {} must be one of 4, 8, 16, 32, 64 (or 0: exact)", capacity));
  }
}

/// --merge-rule: which pair a full fixed memory merges (history/tangential_parameters.hpp). Empty
/// (not given) is the default; a rule is only meaningful with a fixed --capacity (not 0, exact).
inline merge_rule parse_merge_rule(const std::string& rule, int capacity) {
  if (rule.empty()) return merge_rule::least_bound;
  if (rule != "least_bound" && rule != "force_relative")
    throw input_error(fmt::format("--merge-rule = '{}' must be least_bound or force_relative", rule));
  if (capacity == 0)
    throw input_error(fmt::format("--merge-rule {} needs --capacity 4, 8, 16, 32 or 64: the exact memory (capacity 0) "
                                  "never merges",
                                  rule));
  return rule == "force_relative" ? merge_rule::force_relative : merge_rule::least_bound;
}

/// The help text of --merge-rule, shared by history and impact.
inline constexpr const char* merge_rule_help =
    "with --capacity: which pair a full memory merges: least_bound (default: the least bound on the\n"
    "change of Fx) or force_relative (for impacts: keeps the error small against the current f*Fz\n"
    "while the contact unloads, where least_bound's merges show; docs/history.md, 'merging')";

/// κ: the option, else the law's own (local laws: k_z/k_x), else the bodies' E*/(4G*).
template <class Law>
double compliance_ratio_for(const Law& law, const std::optional<contact_pair>& pair,
                            const std::optional<double>& kappa) {
  if (kappa) return *kappa;
  if constexpr (requires { law.compliance_ratio(); }) return law.compliance_ratio();
  if (pair) return pair->compliance_ratio();
  throw input_error(fmt::format("--kappa is required for law {} (no --body to derive it from)", law.name()));
}

template <class Law>
void require_control(const Law& law, path_control control) {
  if (control == path_control::displacement && !Law::has_finite_approach)
    throw input_error(fmt::format(
        "--control displacement: law {} has no finite approach; use --control force (or a reference depth)",
        law.name()));
}

/// One vertex of the path as one step; errors name the file and line.
template <class Law, class State>
step_result step_to_vertex(const tangential_law<Law>& engine, State& st, const load_path& path, const path_vertex& v) {
  try {
    if (path.control == path_control::force) return engine.step_force(st, v.first, v.second);
    if constexpr (Law::has_finite_approach) return engine.step(st, v.first, v.second);
  } catch (const std::exception& e) {
    throw model_error(fmt::format("{}:{}: {}", path.source, v.line, e.what()));
  }
  return {step_regime::stuck, 0};  // unreachable: require_control refused displacement control
}

}  // namespace elfric::cli
