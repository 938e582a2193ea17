// SPDX-License-Identifier: MIT
// The planner: run a scene once exactly, then report the cheapest tangential model that stays within ε of f·F_z on it.
//
// Candidates, cheapest first (the order of the choice): none (F_x = 0); the Cattaneo–Mindlin
// monotone closed form F_x = f[F(ζ) − F(ζ − |ξ|/(fκ))] (Ciavarella 1998, Int. J. Solids Struct.
// 35, eq. 9; Jäger 1998 for general F); Masing with one turning point, F_x = F_r ± 2·CM(|ξ − ξ_r|/2)
// (Mindlin & Deresiewicz 1953, J. Appl. Mech. 20, eq. 5.9 for Hertz); a lookup table of the
// monotone loading surface (tables/loading_table.hpp, bilinear); the engine with fixed_state<N>
// for the smallest N, each N with both merge rules (least_bound, then force_relative: impacts);
// the engine with δ-merging for the largest δ; the exact engine. The memoryless models measure ξ
// from where the contact began. Units are the caller's.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/tables/loading_table.hpp>

namespace elfric {

/// One vertex of a displacement-controlled path; a lap is a path from a virgin contact.
struct plan_vertex {
  double zeta, xi;
};
using plan_lap = std::vector<plan_vertex>;

struct plan_request {
  double tolerance;          ///< ε: max |F_x − F_x,exact| / (f F_z) over the steps in contact
  bool dissipation = false;  ///< the outputs include the frictional dissipation
};

struct plan_candidate {
  std::string model;
  double max_error;         ///< max |F_x − F_x,exact| / (f F_z) over every step in contact
  double ns_per_step;       ///< measured here, one thread (a report, not a guarantee)
  std::size_t bytes;        ///< per contact, at the peak over the laps
  bool tracks_dissipation;  ///< the model can report the dissipation
  std::optional<merge_rule> rule{};  ///< the merge rule of a fixed-capacity engine (none for the others)
};

struct tangential_plan {
  std::vector<plan_candidate> candidates;  ///< in the order of the choice
  std::optional<std::size_t> chosen;       ///< the first candidate within ε (and tracking when needed)
  bool dissipation_needed;
  std::size_t steps;  ///< vertices in contact over all laps
};

namespace detail {

/// Cattaneo–Mindlin monotone loading at the current ζ, by ξ from the contact's start.
template <NormalLaw Law>
double monotone_force(const Law& law, double f, double kappa, double zeta, double x) {
  if (!(zeta > 0) || x == 0 || f == 0) return 0;
  const double depth = std::min(zeta, std::abs(x) / (f * kappa));
  return std::copysign(f * force_drop(law, zeta, depth), x);
}

/// The memoryless models keep where the contact began; Masing keeps its last turning point.
struct closed_form_state {
  double origin = 0, previous_x = 0, previous_fx = 0, turn_x = 0, turn_fx = 0;
  int direction = 0;
  bool in_contact = false, turned = false;
};

template <NormalLaw Law>
class closed_form_model {
 public:
  enum class kind { none, monotone, masing };
  closed_form_model(const Law& law, double f, double kappa, kind k) : law_(law), f_(f), kappa_(kappa), kind_(k) {}
  using state = closed_form_state;
  double step(state& s, double zeta, double xi) const {
    if (!(zeta > 0)) return s = {}, 0.0;
    if (!s.in_contact) s = {xi, 0, 0, 0, 0, 0, true, false};
    const double x = xi - s.origin;
    double fx = 0;
    if (kind_ == kind::monotone) fx = monotone_force(law_, f_, kappa_, zeta, x);
    if (kind_ == kind::masing) {
      const double dx = x - s.previous_x;
      if (dx != 0) {
        const int dir = dx > 0 ? 1 : -1;
        if (s.direction != 0 && dir != s.direction) s.turned = true, s.turn_x = s.previous_x, s.turn_fx = s.previous_fx;
        s.direction = dir;
      }
      fx = s.turned ? s.turn_fx + 2 * monotone_force(law_, f_, kappa_, zeta, 0.5 * (x - s.turn_x))
                    : monotone_force(law_, f_, kappa_, zeta, x);
      const double limit = f_ * law_.force(zeta);
      fx = std::clamp(fx, -limit, limit);
    }
    s.previous_x = x, s.previous_fx = fx;
    return fx;
  }
  /// What each model needs to remember: nothing, where the contact began, and the turning point too.
  [[nodiscard]] std::size_t bytes(const state&) const {
    return kind_ == kind::none ? 0 : kind_ == kind::monotone ? sizeof(double) + sizeof(bool) : sizeof(state);
  }
  static constexpr bool tracks_dissipation = false;

 private:
  Law law_;
  double f_, kappa_;
  kind kind_;
};

/// F_x from the monotone loading surface, tabulated by the exact engine on 33 × 65 nodes
/// over the scene's range of ζ and ±fκζ_max of ξ, by ξ from the contact's start (clipped).
template <NormalLaw Law>
class table_model {
 public:
  using state = closed_form_state;
  table_model(const tangential_law<Law>& engine, double max_zeta)
      : law_(engine.law()), f_(engine.friction_coefficient()), max_zeta_(max_zeta),
        max_x_(engine.friction_coefficient() * engine.compliance_ratio() * max_zeta),
        table_(tabulate_loading(engine, uniform_axis("zeta", 0, max_zeta, 33), uniform_axis("xi", -max_x_, max_x_, 65))) {}
  double step(state& s, double zeta, double xi) const {
    if (!(zeta > 0)) return s = {}, 0.0;
    if (!s.in_contact) s.in_contact = true, s.origin = xi;
    const double fx = table_.tangential_force(std::min(zeta, max_zeta_), std::clamp(xi - s.origin, -max_x_, max_x_));
    const double limit = f_ * law_.force(zeta);  // bilinear in ζ overshoots the Coulomb limit: a host clips
    return std::clamp(fx, -limit, limit);
  }
  [[nodiscard]] std::size_t bytes(const state&) const { return sizeof(double) + sizeof(bool); }  // the origin; the table is shared
  static constexpr bool tracks_dissipation = false;

 private:
  static axis uniform_axis(const char* name, double lo, double hi, std::size_t n) {
    std::vector<double> nodes(n);
    for (std::size_t i = 0; i < n; ++i) nodes[i] = lo + (hi - lo) * static_cast<double>(i) / static_cast<double>(n - 1);
    return axis(name, std::move(nodes));
  }
  Law law_;
  double f_, max_zeta_, max_x_;
  surface_table table_;
};

/// The engine with its storage; bytes: the state plus the bands of dynamic storage.
template <NormalLaw Law, class State>
class engine_model {
 public:
  using state = State;
  explicit engine_model(tangential_law<Law> engine) : engine_(std::move(engine)) {}
  double step(state& s, double zeta, double xi) const {
    engine_.step(s, zeta, xi);
    return s.tangential_force;
  }
  [[nodiscard]] std::size_t bytes(const state& s) const {
    return sizeof(state) + (std::is_same_v<State, dynamic_state> ? s.bands.size() * sizeof(band) : 0);
  }
  static constexpr bool tracks_dissipation = true;

 private:
  tangential_law<Law> engine_;
};

/// Error against the exact F_x of every step, and the time of a repeated run (≥ 5 ms).
template <class Model>
plan_candidate evaluate(const std::string& name, const Model& model, const std::vector<plan_lap>& laps,
                        const std::vector<std::vector<double>>& exact_fx, const std::vector<std::vector<double>>& limit) {
  plan_candidate c{name, 0, 0, 0, Model::tracks_dissipation};
  std::size_t steps = 0;
  for (std::size_t l = 0; l < laps.size(); ++l) {
    typename Model::state s{};
    for (std::size_t i = 0; i < laps[l].size(); ++i) {
      const double fx = model.step(s, laps[l][i].zeta, laps[l][i].xi);
      if (limit[l][i] > 0) c.max_error = std::max(c.max_error, std::abs(fx - exact_fx[l][i]) / limit[l][i]);
      if (!std::isfinite(fx)) c.max_error = INFINITY;
      c.bytes = std::max(c.bytes, model.bytes(s));
    }
    steps += laps[l].size();
  }
  const auto start = std::chrono::steady_clock::now();
  double seconds = 0, sink = 0;
  std::size_t repeats = 0;
  do {
    for (const auto& lap : laps) {
      typename Model::state s{};
      for (const plan_vertex& v : lap) sink += model.step(s, v.zeta, v.xi);
    }
    ++repeats;
    seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  } while (seconds < 5e-3);
  c.ns_per_step = 1e9 * seconds / static_cast<double>(repeats * std::max<std::size_t>(steps, 1));
  volatile double keep = sink;  // the timed loop's result is used
  (void)keep;
  return c;
}

}  // namespace detail

/// Runs every lap once with the exact engine, then every candidate on the same laps.
/// Throws invalid_parameter for ε not in (0, 1) or a non-finite vertex, model_error for no laps.
template <NormalLaw Law>
  requires(Law::has_finite_approach)
tangential_plan plan_tangential_model(const Law& law, double f, double kappa, const std::vector<plan_lap>& laps,
                                      const plan_request& request) {
  if (!(request.tolerance > 0 && request.tolerance < 1))
    throw invalid_parameter("plan", "tolerance", request.tolerance, "in (0, 1): a fraction of f*Fz");
  detail::require_positive("plan", "friction f", f);
  detail::require_positive("plan", "kappa", kappa);
  double max_zeta = 0;
  for (const auto& lap : laps)
    for (const plan_vertex& v : lap) {
      if (!std::isfinite(v.zeta) || !std::isfinite(v.xi))
        throw invalid_parameter("plan", "path vertex", std::isfinite(v.zeta) ? v.xi : v.zeta, "finite");
      max_zeta = std::max(max_zeta, v.zeta);
    }
  if (!(max_zeta > 0)) throw model_error("plan: the scene never brings the bodies into contact");

  const bool track = request.dissipation;
  const auto engine = [&](double delta, merge_rule rule = merge_rule::least_bound) {
    return tangential_law<Law>(law, f, kappa, {delta, track, rule});
  };
  std::vector<std::vector<double>> exact_fx, limit;
  tangential_plan plan{{}, std::nullopt, track, 0};
  for (const auto& lap : laps) {
    dynamic_state st;
    const auto exact = engine(0);
    auto& fx = exact_fx.emplace_back();
    auto& lim = limit.emplace_back();
    for (const plan_vertex& v : lap) {
      exact.step(st, v.zeta, v.xi);
      fx.push_back(st.tangential_force);
      lim.push_back(f * exact.normal_force(st));
      plan.steps += lim.back() > 0 ? 1 : 0;
    }
  }
  using closed = detail::closed_form_model<Law>;
  auto& out = plan.candidates;
  const auto add = [&](const std::string& name, const auto& model) {
    out.push_back(detail::evaluate(name, model, laps, exact_fx, limit));
    return out.back().max_error <= request.tolerance;
  };
  add("none", closed(law, f, kappa, closed::kind::none));
  add("cattaneo-mindlin", closed(law, f, kappa, closed::kind::monotone));
  add("masing-1", closed(law, f, kappa, closed::kind::masing));
  add("lookup-table", detail::table_model<Law>(engine(0), max_zeta));

  // fixed capacity: the smallest N within ε with either merge rule; both rules are reported at
  // that N (least_bound first: it is the cheaper step), and at the largest N when none is within ε
  bool found = false;
  const auto try_capacity = [&]<class State>(State, std::size_t n, bool largest) {
    if (found) return;
    for (const auto& [rule, suffix] : {std::pair{merge_rule::least_bound, ""},
                                       std::pair{merge_rule::force_relative, "-force-relative"}}) {
      found = add(fmt::format("capacity-{}{}", n, suffix), detail::engine_model<Law, State>(engine(0, rule))) || found;
      out.back().rule = rule;
    }
    if (!found && !largest) out.resize(out.size() - 2);
  };
  try_capacity(fixed_state<4>{}, 4, false);
  try_capacity(fixed_state<8>{}, 8, false);
  try_capacity(fixed_state<16>{}, 16, false);
  try_capacity(fixed_state<32>{}, 32, false);
  try_capacity(fixed_state<64>{}, 64, true);

  // δ-merging: the largest δ = 10^-k within ε
  for (int k = 1; k <= 8; ++k) {
    if (add(fmt::format("merge-1e-{}", k), detail::engine_model<Law, dynamic_state>(engine(std::pow(10.0, -k)))))
      break;
    if (k < 8) out.pop_back();
  }
  add("exact", detail::engine_model<Law, dynamic_state>(engine(0)));

  for (std::size_t i = 0; i < out.size() && !plan.chosen; ++i)
    if (out[i].max_error <= request.tolerance && (!track || out[i].tracks_dissipation)) plan.chosen = i;
  return plan;
}

}  // namespace elfric
