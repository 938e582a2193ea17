// SPDX-License-Identifier: MIT
// The vector section's results (issue 17): ns per contact-step, bytes, the cost ratios and the fixed stack's merge error; as JSON, markdown and console text.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <map>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "json_number.hpp"

namespace elfric::bench {

struct vector_cell {
  double ns = nan;     ///< CPU ns per contact-step
  double bytes = nan;  ///< peak bytes per contact over the laps from a fresh contact
};

struct vector_results {
  std::size_t length = 0, variants = 0, contacts = 0;
  std::vector<std::string> methods;  ///< in registration order
  std::vector<std::string> kinds;    ///< path kinds, in registration order
  std::map<std::string, std::map<std::string, vector_cell>> table;
  /// max |F − F_reference| / (f F_z) over the laps from a fresh contact, per path kind, and
  /// max |F − F_reference| / (f·max F_z of the lap).
  std::string merge_method, merge_reference;
  std::map<std::string, double> merge_error, merge_error_vs_peak;

  /// The ratios reported: numerator over denominator, per path and over all paths.
  struct ratio_def {
    std::string numerator, denominator;
  };
  std::vector<ratio_def> ratios;

  /// Over the paths: the mean ns per step (every path has as many steps), else the path's.
  [[nodiscard]] double ns(const std::string& m, const std::string& kind = "") const {
    const auto& per = table.at(m);
    if (!kind.empty()) return per.at(kind).ns;
    double mean = 0;
    for (const auto& [k, c] : per) mean += c.ns / static_cast<double>(per.size());
    return mean;
  }
  [[nodiscard]] double bytes(const std::string& m) const {
    double most = 0;
    for (const auto& [k, c] : table.at(m)) most = std::isnan(c.bytes) ? c.bytes : std::max(most, c.bytes);
    return most;
  }
  [[nodiscard]] static double largest(const std::map<std::string, double>& per_kind) {
    double most = 0;
    for (const auto& [k, e] : per_kind) most = std::isnan(e) ? e : std::max(most, e);
    return most;
  }
  [[nodiscard]] double ratio(const ratio_def& r, const std::string& kind = "") const {
    return ns(r.numerator, kind) / ns(r.denominator, kind);
  }

  /// The "vector" member of elfric-bench's JSON (no trailing comma or newline).
  [[nodiscard]] std::string json() const {
    std::string o = fmt::format("  \"vector\": {{\n    \"config\": {{\"path_length\": {}, \"paths_per_kind\": {}, \"contacts\": {}, "
                                "\"timing\": \"CPU time per contact-step, single thread\", \"dissipation\": false}},\n",
                                length, variants, contacts);
    o += "    \"methods\": [\n";
    for (std::size_t i = 0; i < methods.size(); ++i) {
      const auto& m = methods[i];
      o += fmt::format("      {{\"method\": \"{}\", \"ns_per_step\": {}, \"bytes_per_contact\": {}, \"paths\": {{", m,
                       num(ns(m)), num(bytes(m)));
      bool first = true;
      for (const auto& k : kinds) {
        const vector_cell& c = table.at(m).at(k);
        o += fmt::format("{}\"{}\": {{\"ns_per_step\": {}, \"bytes_per_contact\": {}}}", first ? "" : ", ", k, num(c.ns),
                         num(c.bytes));
        first = false;
      }
      o += fmt::format("}}}}{}\n", i + 1 < methods.size() ? "," : "");
    }
    o += "    ],\n    \"ratios\": [\n";
    for (std::size_t i = 0; i < ratios.size(); ++i) {
      const auto& r = ratios[i];
      o += fmt::format("      {{\"numerator\": \"{}\", \"denominator\": \"{}\", \"ratio\": {}, \"paths\": {{", r.numerator,
                       r.denominator, num(ratio(r)));
      for (std::size_t j = 0; j < kinds.size(); ++j)
        o += fmt::format("{}\"{}\": {}", j ? ", " : "", kinds[j], num(ratio(r, kinds[j])));
      o += fmt::format("}}}}{}\n", i + 1 < ratios.size() ? "," : "");
    }
    o += fmt::format("    ],\n    \"merge_error\": {{\"method\": \"{}\", \"reference\": \"{}\", \"max_error\": {}, "
                     "\"max_error_vs_peak\": {}, \"paths\": {{",
                     merge_method, merge_reference, num(largest(merge_error)), num(largest(merge_error_vs_peak)));
    for (std::size_t j = 0; j < kinds.size(); ++j)
      o += fmt::format("{}\"{}\": {{\"max_error\": {}, \"max_error_vs_peak\": {}}}", j ? ", " : "", kinds[j],
                       num(merge_error.at(kinds[j])), num(merge_error_vs_peak.at(kinds[j])));
    o += "}}\n  }";
    return o;
  }

  [[nodiscard]] std::string markdown() const {
    std::string o = "| method | ns/step | bytes/contact |";
    for (const auto& k : kinds) o += fmt::format(" {} ns |", k);
    o += "\n| --- | ---: | ---: |";
    for (std::size_t j = 0; j < kinds.size(); ++j) o += " ---: |";
    o += "\n";
    for (const auto& m : methods) {
      o += fmt::format("| {} | {:.1f} | {:.0f} |", m, ns(m), bytes(m));
      for (const auto& k : kinds) o += fmt::format(" {:.1f} |", ns(m, k));
      o += "\n";
    }
    o += "\n| ratio | all |";
    for (const auto& k : kinds) o += fmt::format(" {} |", k);
    o += "\n| --- | ---: |";
    for (std::size_t j = 0; j < kinds.size(); ++j) o += " ---: |";
    o += "\n";
    for (const auto& r : ratios) {
      o += fmt::format("| {} / {} | {:.2f} |", r.numerator, r.denominator, ratio(r));
      for (const auto& k : kinds) o += fmt::format(" {:.2f} |", ratio(r, k));
      o += "\n";
    }
    o += fmt::format("\n{} against {}: max |F - F_ref| / (f F_z) = {:.2e}", merge_method, merge_reference,
                     largest(merge_error));
    for (const auto& k : kinds) o += fmt::format(" ({} {:.2e})", k, merge_error.at(k));
    o += fmt::format("; against f max F_z of the lap {:.2e}", largest(merge_error_vs_peak));
    for (const auto& k : kinds) o += fmt::format(" ({} {:.2e})", k, merge_error_vs_peak.at(k));
    return o + "\n";
  }

  [[nodiscard]] std::string summary() const {
    std::string o = fmt::format("\nvector section ({} contacts, dissipation off)\n{:<22} {:>10} {:>10}\n", contacts, "method",
                                "ns/step", "bytes");
    for (const auto& m : methods) o += fmt::format("{:<22} {:>10.1f} {:>10.0f}\n", m, ns(m), bytes(m));
    for (const auto& r : ratios) {
      o += fmt::format("ratio {} / {}: {:.3g}", r.numerator, r.denominator, ratio(r));
      for (const auto& k : kinds) o += fmt::format(" ({} {:.3g})", k, ratio(r, k));
      o += "\n";
    }
    o += fmt::format("merge error of {} against {}: {:.3g} of f F_z, {:.3g} of f max F_z\n", merge_method, merge_reference,
                     largest(merge_error), largest(merge_error_vs_peak));
    return o;
  }
};

}  // namespace elfric::bench
