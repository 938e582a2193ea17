// SPDX-License-Identifier: MIT
// How elfric-bench writes a number into its JSON: non-finite as null, so that validation fails on it.
#pragma once
#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace elfric::bench {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// JSON has no NaN or infinity: a non-finite number is written as null (and fails validation).
inline std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "null"; }

/// The lines `{"method": m, "paths": {"<kind>": {<fields(m, kind, value)>}, ...}}` of a
/// method → path kind → value map, comma-separated: the JSON sections per method and path.
template <class Map, class Fields>
std::string json_methods_by_path(const Map& map, Fields fields) {
  std::string o;
  std::size_t n = 0;
  for (const auto& [m, per] : map) {
    o += fmt::format("    {{\"method\": \"{}\", \"paths\": {{", m);
    bool first = true;
    for (const auto& [kind, v] : per) {
      o += fmt::format("{}\"{}\": {{{}}}", first ? "" : ", ", kind, fields(m, kind, v));
      first = false;
    }
    o += fmt::format("}}}}{}\n", ++n < map.size() ? "," : "");
  }
  return o;
}

}  // namespace elfric::bench
