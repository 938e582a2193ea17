// SPDX-License-Identifier: MIT
// elfric-bench's host-arrays section (issue 15, item 2): a host that gathers its kinematics into arrays, with and without step_batch's prefetch.
#pragma once
#include <limits>
#include <map>
#include <string>

#include <fmt/format.h>

#include <elfric/history/step_batch.hpp>

#include "json_number.hpp"

namespace elfric::bench {

/// ns per contact-step of one method on one path, as a host with arrays (fixture.hpp's host_loop).
struct host_loop_times {
  double gathered = std::numeric_limits<double>::quiet_NaN();  ///< `arrays/`: a loop over the arrays
  double batch = std::numeric_limits<double>::quiet_NaN();     ///< `batch/`: one step_batch call
};

/// The section: both loops beside the real loop (per contact from the paths), as ratios in one run.
struct host_arrays_results {
  batch_prefetch prefetch;
  std::map<std::string, std::map<std::string, host_loop_times>> times;  ///< method -> path kind
  std::map<std::string, std::map<std::string, double>> real;            ///< the main table's ns, same keys

  [[nodiscard]] std::string json() const {
    std::string o = fmt::format("  \"host_arrays\": {{\"prefetch\": {{\"state_distance\": {}, \"band_distance\": {}}}, "
                                "\"methods\": [\n",
                                prefetch.state_distance, prefetch.band_distance);
    o += json_methods_by_path(times, [this](const std::string& m, const std::string& kind, const host_loop_times& t) {
      return fmt::format("\"arrays_ns_per_step\": {}, \"batch_ns_per_step\": {}, \"real_ns_per_step\": {}, "
                         "\"batch_over_arrays\": {}, \"arrays_over_shortcut\": {}, \"batch_over_shortcut\": {}",
                         num(t.gathered), num(t.batch), num(real_ns(m, kind)), num(t.batch / t.gathered),
                         num(t.gathered / shortcut(kind)), num(t.batch / shortcut(kind)));
    });
    return o + "  ]},\n";
  }
  [[nodiscard]] std::string markdown() const {
    std::string o = fmt::format(
        "A host with kinematics arrays (gathered ζ, ξ; F_z, F_x read back), step_batch prefetch {},{} "
        "(ratios to the shortcut's loop over the same arrays):\n\n"
        "| method | path | real loop ns | arrays loop ns | step_batch ns | batch / arrays | arrays / shortcut | batch / shortcut |\n"
        "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: |\n",
        prefetch.state_distance, prefetch.band_distance);
    for (const auto& [m, per] : times)
      for (const auto& [kind, t] : per)
        o += fmt::format("| {} | {} | {:.1f} | {:.1f} | {:.1f} | {:.3f} | {:.2f} | {:.2f} |\n", m, kind, real_ns(m, kind),
                         t.gathered, t.batch, t.batch / t.gathered, t.gathered / shortcut(kind), t.batch / shortcut(kind));
    return o;
  }
  [[nodiscard]] std::string summary() const {
    std::string o;
    for (const auto& [m, per] : times) {
      double arrays = 0, batch = 0;
      for (const auto& [kind, t] : per) arrays += t.gathered, batch += t.batch;
      o += fmt::format("host arrays {:<14} loop {:.1f} ns/step, step_batch {:.1f} (prefetch {},{}: x{:.3f})\n", m,
                       arrays / static_cast<double>(per.size()), batch / static_cast<double>(per.size()),
                       prefetch.state_distance, prefetch.band_distance, batch / arrays);
    }
    return o;
  }

 private:
  [[nodiscard]] double shortcut(const std::string& kind) const { return get(times, "dem-shortcut", kind).gathered; }
  [[nodiscard]] double real_ns(const std::string& m, const std::string& kind) const {
    return get(real, m, kind, std::numeric_limits<double>::quiet_NaN());
  }
  template <class T>
  static T get(const std::map<std::string, std::map<std::string, T>>& map, const std::string& m, const std::string& kind,
               T missing = {}) {
    const auto it = map.find(m);
    if (it == map.end()) return missing;
    const auto jt = it->second.find(kind);
    return jt == it->second.end() ? missing : jt->second;
  }
};

}  // namespace elfric::bench
