// SPDX-License-Identifier: MIT
// elfric-bench's vector section (issue 17): the two-component engine against the scalar engine on ξ_x and the 3D shortcut, in one process.
#pragma once
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include <benchmark/benchmark.h>

#include "fixture.hpp"
#include "vector_methods.hpp"
#include "vector_paths.hpp"
#include "vector_report.hpp"

namespace elfric::bench {

/// Peak bytes per contact of `method` on every lap from a fresh contact (untimed).
template <class Method>
double peak_bytes(const Method& method, const vector_path_set& paths) {
  std::size_t peak = 0;
  for (const auto& lap : paths.variants) {
    auto s = method.make_state();
    for (const vector_sample& p : lap) {
      method.step(s, p);
      peak = std::max(peak, Method::bytes(s));
    }
  }
  return static_cast<double>(peak);
}

/// The error a fixed stack's merging adds, on every lap from a fresh contact (untimed):
/// max |F − F_ref| / (f F_z) over the points in contact, and max |F − F_ref| / (f·max F_z of
/// the lap), the scalar section's "error vs peak" (a small F_z near the end of an impact
/// magnifies the first). A non-finite F counts as infinite.
struct merge_difference {
  double max_error = 0;
  double max_error_vs_peak = 0;
};
template <class Method, class Reference>
merge_difference max_difference(const Method& method, const Reference& reference, const vector_path_set& paths,
                                double f) {
  merge_difference d;
  for (const auto& lap : paths.variants) {
    auto s = method.make_state();
    auto r = reference.make_state();
    double worst = 0, peak_fz = 0;
    for (const vector_sample& p : lap) {
      const vector_force a = method.step(s, p), b = reference.step(r, p);
      if (!std::isfinite(a.f.x) || !std::isfinite(a.f.y)) return {INFINITY, INFINITY};
      if (b.fz > 0) d.max_error = std::max(d.max_error, norm(a.f - b.f) / (f * b.fz));
      worst = std::max(worst, norm(a.f - b.f));
      peak_fz = std::max(peak_fz, b.fz);
    }
    d.max_error_vs_peak = std::max(d.max_error_vs_peak, worst / (f * peak_fz));
  }
  return d;
}

/// Registers `vector/<method>/<path>` benchmarks on the DEM host loop of fixture.hpp (the
/// same contact count, offsets and state budget as the scalar section) and collects their
/// times; the merge error and bytes are computed at construction, outside any timed loop.
class vector_section {
 public:
  /// `contacts` at most, fewer when `state_budget` bytes would not hold them (as suite::add_on).
  vector_section(std::size_t length, std::size_t variants, std::size_t contacts, std::size_t state_budget,
                 double min_time, const hertz_law& law, double f, double kappa, path_scale scale)
      : contacts_(contacts), state_budget_(state_budget), min_time_(min_time) {
    for (vector_path_kind k : {vector_path_kind::walk_2d, vector_path_kind::orbit, vector_path_kind::impact_2d})
      paths_.push_back(make_vector_paths(k, length, variants, scale));
    results_.length = length;
    results_.variants = variants;
    results_.contacts = contacts;
    for (const auto& ps : paths_) results_.kinds.emplace_back(name(ps.kind));

    // The DEM configuration: dissipation off; 16 bands, the capacity DEM hosts are pointed to.
    const history_options dem_options{0, false};
    add("scalar-x-capacity-16", scalar_x_method<fixed_bands<16>>(law, f, kappa, dem_options));
    const vector_engine_method<fixed_vector_bands<16>> fixed(law, f, kappa, false);
    const vector_engine_method<dynamic_vector_bands> dynamic(law, f, kappa, false);
    add("vector-capacity-16", fixed);
    add("vector-dynamic", dynamic);
    add("dem-shortcut-3d", shortcut_3d_method(law, f, kappa));
    results_.ratios = {{"vector-capacity-16", "scalar-x-capacity-16"},
                       {"vector-dynamic", "scalar-x-capacity-16"},
                       {"vector-capacity-16", "dem-shortcut-3d"},
                       {"vector-dynamic", "dem-shortcut-3d"}};
    results_.merge_method = "vector-capacity-16";
    results_.merge_reference = "vector-dynamic";
    for (const auto& ps : paths_) {
      const merge_difference d = max_difference(fixed, dynamic, ps, f);
      results_.merge_error[std::string(name(ps.kind))] = d.max_error;
      results_.merge_error_vs_peak[std::string(name(ps.kind))] = d.max_error_vs_peak;
    }
  }

  void file_times(const std::map<std::string, double>& seconds_per_iteration) {
    for (const auto& [bench_name, seconds] : seconds_per_iteration)
      if (const auto t = target_.find(bench_name); t != target_.end())
        results_.table[t->second.method][t->second.kind].ns = 1e9 * seconds / t->second.contacts;
  }
  [[nodiscard]] const vector_results& results() const noexcept { return results_; }
  /// Runs `vector/<method>/<path>` for callgrind (fixture.hpp's profile_job); false if no such benchmark.
  bool profile(const std::string& bench_name, std::size_t steps) const {
    const auto it = profiles_.find(bench_name);
    if (it == profiles_.end()) return false;
    it->second(steps);
    return true;
  }

 private:
  struct target {
    std::string method, kind;
    double contacts;
  };

  template <class Method>
  void add(const std::string& method_name, const Method& prototype) {
    results_.methods.push_back(method_name);
    auto method = std::make_shared<const Method>(prototype);
    const std::size_t sample_bytes = std::max<std::size_t>(Method::bytes(method->make_state()), 1);
    const std::size_t contacts = std::clamp<std::size_t>(state_budget_ / sample_bytes, 16, contacts_);
    for (const auto& ps : paths_) {
      const std::string kind(name(ps.kind));
      results_.table[method_name][kind].bytes = peak_bytes(*method, ps);
      auto array = std::make_shared<contact_array<Method, vector_sample>>(method, ps, contacts);
      const std::string bench_name = "vector/" + method_name + "/" + kind;
      target_[bench_name] = {method_name, kind, static_cast<double>(contacts)};
      profiles_[bench_name] = profile_job(array);
      benchmark::RegisterBenchmark(bench_name.c_str(), [array](benchmark::State& st) { array->run(st); })
          ->MinTime(min_time_)
          ->Unit(benchmark::kNanosecond);
    }
  }

  std::size_t contacts_, state_budget_;
  double min_time_;
  std::vector<vector_path_set> paths_;
  std::map<std::string, target> target_;
  std::map<std::string, std::function<void(std::size_t)>> profiles_;
  vector_results results_;
};

}  // namespace elfric::bench
