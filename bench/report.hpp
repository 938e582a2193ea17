// SPDX-License-Identifier: MIT
// elfric-bench's outputs: the JSON of issue 7, a TSV for gnuplot, a markdown table; fitted exponents and target ratios.
#pragma once
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "batch.hpp"
#include "fixture.hpp"
#include "host_arrays_report.hpp"
#include "impact_accuracy.hpp"
#include "json_number.hpp"
#include "vector_report.hpp"

namespace elfric::bench {

/// One method on one path.
struct cell {
  double ns = nan;
  double bytes = nan;
  double max_error = nan;
  double max_error_vs_peak = nan;
};
/// One point of a scaling series (x = path length or capacity).
struct point {
  double x;
  double ns;
  double bytes;
};

/// Least-squares slope of log y against log x over the points with y > 0: y ∝ x^slope.
inline double loglog_slope(const std::vector<double>& x, const std::vector<double>& y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    if (!(y[i] > 0) || !(x[i] > 0) || !std::isfinite(y[i])) continue;
    const double lx = std::log(x[i]), ly = std::log(y[i]);
    n += 1, sx += lx, sy += ly, sxx += lx * lx, sxy += lx * ly;
  }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : nan;
}

inline double load_average() {
  double one = nan;
  if (std::FILE* f = std::fopen("/proc/loadavg", "r")) {
    if (std::fscanf(f, "%lf", &one) != 1) one = nan;
    std::fclose(f);
  }
  return one;
}

/// Writes to FILE.tmp and renames: never a half-written output.
inline void write_atomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) throw std::runtime_error(fmt::format("output file = {}: cannot be opened for writing", path));
    out << text;
    if (!out.flush()) throw std::runtime_error(fmt::format("output file = {}: write failed", path));
  }
  std::filesystem::rename(tmp, path);
}

struct report {
  std::string mode;
  std::size_t length, variants, contacts;
  double load_before, load_after;
  std::vector<std::string> methods;
  std::map<std::string, std::map<std::string, cell>> table;
  std::map<std::string, std::vector<point>> length_series;
  std::vector<batch_result> batch;
  impact_accuracy impact;
  vector_results vector;
  std::map<std::string, std::map<std::string, double>> floor;  ///< method -> path kind -> ns per step (fixture.hpp)
  host_arrays_results host_arrays;

  /// Over the paths: mean ns per step (each path has as many steps), the largest bytes and error.
  [[nodiscard]] cell overall(const std::string& m) const {
    const auto& per = table.at(m);
    cell c{0, 0, 0, 0};
    for (const auto& [kind, v] : per) {
      c.ns += v.ns / static_cast<double>(per.size());
      c.bytes = std::max(c.bytes, v.bytes);
      c.max_error = std::isnan(v.max_error) ? v.max_error : std::max(c.max_error, v.max_error);
      c.max_error_vs_peak = std::max(c.max_error_vs_peak, v.max_error_vs_peak);
    }
    return c;
  }
  /// On the Pareto front of (ns, error): no other method is at least as fast and as accurate, and better in one.
  [[nodiscard]] bool pareto(const std::string& m) const {
    const cell a = overall(m);
    for (const auto& other : methods) {
      const cell b = overall(other);
      if (other != m && b.ns <= a.ns && b.max_error <= a.max_error && (b.ns < a.ns || b.max_error < a.max_error))
        return false;
    }
    return true;
  }
  [[nodiscard]] double ns(const std::string& m, const std::string& kind = "") const {
    return kind.empty() ? overall(m).ns : table.at(m).at(kind).ns;
  }

  struct target {
    std::string name, kind;
    double ratio, limit;
    bool at_most;
    bool extra_ok;  // spring-bed-1000 must also be less accurate
  };
  [[nodiscard]] std::vector<target> targets() const {
    std::vector<target> out;
    std::vector<std::string> kinds{""};
    for (const auto& [kind, v] : table.at("exact")) kinds.push_back(kind);
    for (const auto& k : kinds) {
      const auto err = [&](const std::string& m) { return k.empty() ? overall(m).max_error : table.at(m).at(k).max_error; };
      out.push_back({"exact <= 3x dem-shortcut", k, ns("exact", k) / ns("dem-shortcut", k), 3, true, true});
      out.push_back({"exact+energy <= 3x dem-shortcut (informative)", k, ns("exact+energy", k) / ns("dem-shortcut", k), 3, true, true});
      out.push_back({"capacity-16 <= 2x dem-shortcut", k, ns("capacity-16", k) / ns("dem-shortcut", k), 2, true, true});
      out.push_back({"exact <= 5x dem-shortcut (issue 15)", k, ns("exact", k) / ns("dem-shortcut", k), 5, true, true});
      out.push_back({"capacity-16 <= 4x dem-shortcut (issue 15)", k, ns("capacity-16", k) / ns("dem-shortcut", k), 4, true, true});
      out.push_back({"spring-bed-1000 >= 100x capacity-16, less accurate", k,
                     ns("spring-bed-1000", k) / ns("capacity-16", k), 100, false,
                     err("spring-bed-1000") > err("capacity-16")});
    }
    return out;
  }
  static bool met(const target& t) { return (t.at_most ? t.ratio <= t.limit : t.ratio >= t.limit) && t.extra_ok; }

  [[nodiscard]] std::string json() const {
    std::string o = "{\n";
    o += fmt::format("  \"mode\": \"{}\",\n  \"config\": {{\"path_length\": {}, \"paths_per_kind\": {}, \"contacts\": {}, "
                     "\"timing\": \"CPU time per contact-step, single thread\"}},\n",
                     mode, length, variants, contacts);
    o += fmt::format("  \"load_average\": {{\"before\": {}, \"after\": {}}},\n", num(load_before), num(load_after));
    o += "  \"results\": [\n";
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const auto& m = methods[i];
      const cell c = overall(m);
      o += fmt::format("    {{\"method\": \"{}\", \"ns_per_step\": {}, \"bytes_per_contact\": {}, \"max_error\": {}, "
                       "\"max_error_vs_peak\": {}, \"pareto\": {}, \"paths\": {{",
                       m, num(c.ns), num(c.bytes), num(c.max_error), num(c.max_error_vs_peak), pareto(m) ? "true" : "false");
      bool first = true;
      for (const auto& [kind, v] : table.at(m)) {
        o += fmt::format("{}\"{}\": {{\"ns_per_step\": {}, \"bytes_per_contact\": {}, \"max_error\": {}, "
                         "\"max_error_vs_peak\": {}}}",
                         first ? "" : ", ", kind, num(v.ns), num(v.bytes), num(v.max_error), num(v.max_error_vs_peak));
        first = false;
      }
      o += fmt::format("}}}}{}\n", i + 1 < methods.size() ? "," : "");
    }
    o += "  ],\n  \"targets\": [\n";
    const auto ts = targets();
    for (std::size_t i = 0; i < ts.size(); ++i)
      o += fmt::format("    {{\"target\": \"{}\", \"path\": \"{}\", \"ratio\": {}, \"limit\": {}, \"met\": {}}}{}\n",
                       ts[i].name, ts[i].kind.empty() ? "all" : ts[i].kind, num(ts[i].ratio), num(ts[i].limit),
                       met(ts[i]) ? "true" : "false", i + 1 < ts.size() ? "," : "");
    o += "  ],\n  \"scaling\": {\n    \"path_length\": [\n";
    std::size_t n = 0;
    for (const auto& [series, pts] : length_series) {
      std::vector<double> x, ns, bytes;
      for (const auto& p : pts) x.push_back(p.x), ns.push_back(p.ns), bytes.push_back(p.bytes);
      o += fmt::format("      {{\"series\": \"{}\", \"lengths\": [{}], \"ns_per_step\": [{}], \"peak_bytes_per_contact\": [{}], "
                       "\"ns_per_step_exponent\": {}, \"total_cost_exponent\": {}, \"bytes_exponent\": {}}}{}\n",
                       series, join(x), join(ns), join(bytes), num(loglog_slope(x, ns)), num(loglog_slope(x, ns) + 1),
                       num(loglog_slope(x, bytes)), ++n < length_series.size() ? "," : "");
    }
    o += "    ],\n    \"capacity\": [\n";
    n = 0;
    const auto kinds = table.at("exact");
    for (const auto& [kind, unused] : kinds) {
      std::vector<double> x, ns, err, bytes;
      for (int cap : {4, 8, 16, 32, 64, 128}) {
        const auto it = table.find(fmt::format("capacity-{}", cap));
        if (it == table.end() || !it->second.count(kind)) continue;
        const cell& c = it->second.at(kind);
        x.push_back(cap), ns.push_back(c.ns), err.push_back(c.max_error), bytes.push_back(c.bytes);
      }
      o += fmt::format("      {{\"path\": \"{}\", \"capacities\": [{}], \"ns_per_step\": [{}], \"max_error\": [{}], "
                       "\"ns_per_step_exponent\": {}, \"max_error_exponent\": {}, \"bytes_exponent\": {}}}{}\n",
                       kind, join(x), join(ns), join(err), num(loglog_slope(x, ns)), num(loglog_slope(x, err)),
                       num(loglog_slope(x, bytes)), ++n < kinds.size() ? "," : "");
    }
    o += "    ]\n  },\n  \"batch\": [\n";
    for (std::size_t i = 0; i < batch.size(); ++i) {
      const auto& r = batch[i];
      o += fmt::format("    {{\"method\": \"{}\", \"contacts\": {}, \"steps\": {}, \"ns_per_step_1_thread\": {}, "
                       "\"ns_per_step_2_threads\": {}, \"speedup\": {}, \"contact_steps_per_second_2_threads\": {}, "
                       "\"bytes_per_contact\": {}}}{}\n",
                       r.method, r.contacts, r.steps, num(r.ns_per_step_1), num(r.ns_per_step_2),
                       num(r.ns_per_step_1 / r.ns_per_step_2), num(1e9 / r.ns_per_step_2), num(r.bytes_per_contact),
                       i + 1 < batch.size() ? "," : "");
    }
    o += fmt::format("  ],\n  \"oblique_impact\": {{\"chi\": {}, \"psi_in\": [{}], \"methods\": [\n", num(impact.chi()),
                     join(impact.psi_in()));
    for (std::size_t i = 0; i < impact.rows().size(); ++i) {
      const auto& r = impact.rows()[i];
      o += fmt::format("    {{\"method\": \"{}\", \"max_abs_error\": {}, \"psi_out\": [{}]}}{}\n", r.method,
                       num(r.max_error), join(r.psi_out), i + 1 < impact.rows().size() ? "," : "");
    }
    o += "  ]},\n" + floor_json() + host_arrays.json() + vector.json() + "\n}\n";
    return o;
  }

  /// method, ns_per_step, max_error, bytes, pareto (0/1): for bench/plot.sh.
  [[nodiscard]] std::string tsv() const {
    std::string o = "# method\tns_per_step\tmax_error\tbytes_per_contact\tpareto\n";
    for (const auto& m : methods) {
      const cell c = overall(m);
      o += fmt::format("{}\t{}\t{}\t{}\t{}\n", m, num(c.ns), num(c.max_error), num(c.bytes), pareto(m) ? 1 : 0);
    }
    return o;
  }

  [[nodiscard]] std::string markdown() const {
    std::string o = "| method | ns/step | bytes/contact | max error | error vs peak | walk ns | impact ns | fretting ns | walk err | impact err | fretting err | Pareto |\n";
    o += "| --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | :---: |\n";
    for (const auto& m : methods) {
      const cell c = overall(m);
      const auto& p = table.at(m);
      o += fmt::format("| {} | {:.1f} | {:.0f} | {:.2e} | {:.2e} | {:.1f} | {:.1f} | {:.1f} | {:.2e} | {:.2e} | {:.2e} | {} |\n", m,
                       c.ns, c.bytes, c.max_error, c.max_error_vs_peak, p.at("walk").ns, p.at("impact").ns, p.at("fretting").ns,
                       p.at("walk").max_error, p.at("impact").max_error, p.at("fretting").max_error,
                       pareto(m) ? "yes" : "");
    }
    return o + "\n" + floor_markdown() + "\n" + host_arrays.markdown() + "\nTwo tangential components (the vector section):\n\n" + vector.markdown();
  }

  [[nodiscard]] std::string summary() const {
    std::string o = fmt::format("\n{:<22} {:>10} {:>10} {:>11}\n", "method", "ns/step", "bytes", "max_error");
    for (const auto& m : methods) {
      const cell c = overall(m);
      o += fmt::format("{:<22} {:>10.1f} {:>10.0f} {:>11.3g}\n", m, c.ns, c.bytes, c.max_error);
    }
    for (const auto& t : targets())
      if (t.kind.empty()) o += fmt::format("target {}: ratio {:.3g} -> {}\n", t.name, t.ratio, met(t) ? "met" : "NOT met");
    o += fmt::format("oblique impact (chi = {:.4f}, psi_in {} ... {}): max |psi_out - exact|\n", impact.chi(),
                     impact.psi_in().front(), impact.psi_in().back());
    for (const auto& r : impact.rows()) o += fmt::format("  {:<22} {:.3g}\n", r.method, r.max_error);
    for (const auto& [m, per] : floor)
      o += fmt::format("floor {:<14} {:.1f} ns/step over the paths (real loop {:.1f})\n", m, mean(per), ns(m));
    return o + host_arrays.summary() + vector.summary();
  }

 private:
  static double mean(const std::map<std::string, double>& per) {
    double sum = 0;
    for (const auto& [kind, v] : per) sum += v / static_cast<double>(per.size());
    return sum;
  }
  /// The floor beside the real loop, and both as ratios to the shortcut measured the same way.
  [[nodiscard]] std::string floor_json() const {
    std::string o = fmt::format("  \"floor\": {{\"contacts\": {}, \"lockstep\": true, \"methods\": [\n", floor_contacts);
    o += json_methods_by_path(floor, [this](const std::string& m, const std::string& kind, double v) {
      return fmt::format("\"ns_per_step\": {}, \"real_ns_per_step\": {}, \"real_over_floor\": {}, \"over_shortcut_floor\": {}",
                         num(v), num(ns(m, kind)), num(ns(m, kind) / v), num(v / floor_of("dem-shortcut", kind)));
    });
    return o + "  ]},\n";
  }
  [[nodiscard]] std::string floor_markdown() const {
    std::string o = fmt::format("The floor ({} contacts in lockstep on one lap: states in L1, predictable branches):\n\n"
                                "| method | path | real loop ns | floor ns | real / floor | real / shortcut | floor / shortcut floor |\n"
                                "| --- | --- | ---: | ---: | ---: | ---: | ---: |\n", floor_contacts);
    for (const auto& [m, per] : floor)
      for (const auto& [kind, v] : per)
        o += fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.2f} | {:.2f} | {:.2f} |\n", m, kind, ns(m, kind), v, ns(m, kind) / v,
                         ns(m, kind) / ns("dem-shortcut", kind), v / floor_of("dem-shortcut", kind));
    return o;
  }
  [[nodiscard]] double floor_of(const std::string& m, const std::string& kind) const {
    const auto it = floor.find(m);
    return it == floor.end() || !it->second.count(kind) ? nan : it->second.at(kind);
  }
  static std::string join(const std::vector<double>& v) {
    std::string s;
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v[i]);
    return s;
  }
};

}  // namespace elfric::bench
