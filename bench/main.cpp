// SPDX-License-Identifier: MIT
// elfric-bench: the speed–accuracy trade of the history engine against what DEM codes use instead (issue 7).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>

#include "batch.hpp"
#include "fixture.hpp"
#include "host_arrays_report.hpp"
#include "methods.hpp"
#include "paths.hpp"
#include "report.hpp"
#include "vector_section.hpp"

namespace elfric::bench {
namespace {

struct run_config {
  std::string mode;
  std::size_t length, variants, contacts;
  std::size_t state_budget;  ///< bytes of per-contact state per benchmark: fewer contacts for big states
  double min_time;
  std::vector<std::size_t> scaling_lengths;
  std::size_t scaling_contacts;
  std::size_t batch_contacts, batch_warmup, batch_steps;
};

run_config config_for(const std::string& mode) {
  if (mode == "smoke") return {mode, 128, 2, 64, 1 << 20, 1e-3, {64, 256}, 8, 10000, 2, 2};
  if (mode == "quick") return {mode, 2048, 8, 4096, 32 << 20, 0.1, {256, 1024, 4096, 16384}, 128, 1000000, 16, 10};
  return {mode, 4096, 16, 4096, 64 << 20, 0.5, {256, 1024, 4096, 16384, 65536}, 256, 1000000, 64, 32};
}

/// The physical setting: steel on steel, R = 10 mm, f = 0.3, ζ0 = 1 µm (SI units).
struct setting {
  contact_pair pair = contact_pair::equal(material(210e9, 0.3));
  hertz_law law{pair.effective_modulus(), 0.01};
  double f = 0.3;
  double kappa = pair.compliance_ratio();
  double zeta0 = 1e-6;
  [[nodiscard]] path_scale scale() const { return {zeta0, f * kappa * zeta0}; }
};

/// Every benchmark: Google Benchmark times the runs; `on_time` files the per-step time.
class suite {
 public:
  suite(const run_config& cfg, const setting& s) : cfg_(cfg), s_(s) {
    for (path_kind k : {path_kind::walk, path_kind::impact, path_kind::fretting})
      paths_.push_back(make_paths(k, cfg.length, cfg.variants, s.scale()));
    const engine_method<dynamic_bands> exact(s.law, s.f, s.kappa, {0, false});
    for (const auto& ps : paths_) reference_.push_back(record(exact, ps));
  }

  /// Registers `name` on every path: the factory makes the method for a path set.
  template <class Factory>
  void add(const std::string& name, Factory factory, bool main_table = true) {
    for (std::size_t k = 0; k < paths_.size(); ++k) add_on(name, factory, k, main_table);
  }
  template <class Factory>
  void add_on(const std::string& name, Factory factory, std::size_t k, bool main_table) {
    const path_set& ps = paths_[k];
    auto method = std::make_shared<const std::decay_t<decltype(*factory(ps))>>(*factory(ps));
    using M = std::decay_t<decltype(*method)>;
    const std::string kind(bench::name(ps.kind));
    if (main_table && std::find(methods_.begin(), methods_.end(), name) == methods_.end()) methods_.push_back(name);
    const std::size_t sample_bytes = std::max<std::size_t>(M::bytes(method->make_state()), 1);
    const std::size_t contacts = std::clamp<std::size_t>(cfg_.state_budget / sample_bytes, 16, cfg_.contacts);
    auto array = std::make_shared<contact_array<M>>(method, ps, contacts);
    const std::string bench_name = name + "/" + kind;
    steps_per_iteration_[bench_name] = static_cast<double>(contacts);
    target_[bench_name] = {name, kind};
    accuracy_jobs_.push_back([this, method, k, name, kind] {
      const accuracy a = measure_accuracy(*method, paths_[k], reference_[k], s_.f);
      auto& cell = table_[name][kind];
      cell.max_error = a.max_error;
      cell.max_error_vs_peak = a.max_error_vs_peak;
      cell.bytes = static_cast<double>(a.peak_bytes);
    });
    register_array(bench_name, array);
  }

  /// The floor beside the real loop (issue 15): the same method with `floor_contacts` contacts
  /// (states in L1) in lockstep on one lap (every contact takes the branches of the one before).
  template <class Factory>
  void add_floor(const std::string& name, Factory factory) {
    for (const path_set& ps : paths_) {
      auto method = std::make_shared<const std::decay_t<decltype(*factory(ps))>>(*factory(ps));
      using M = std::decay_t<decltype(*method)>;
      auto array = std::make_shared<contact_array<M>>(method, ps, floor_contacts, true);
      const std::string kind(bench::name(ps.kind)), bench_name = fmt::format("floor/{}/{}", name, kind);
      steps_per_iteration_[bench_name] = static_cast<double>(floor_contacts);
      floor_target_[bench_name] = {name, kind};
      register_array(bench_name, array);
    }
  }
  /// The host with kinematics arrays beside the real loop (issue 15, item 2): `arrays/<name>/<path>`
  /// gathers and loops; with `batch`, also `batch/<name>/<path>`: one step_batch call with `ahead`.
  template <class Factory>
  void add_host_arrays(const std::string& name, Factory factory, bool batch, batch_prefetch ahead) {
    for (const path_set& ps : paths_) {
      auto method = std::make_shared<const std::decay_t<decltype(*factory(ps))>>(*factory(ps));
      using M = std::decay_t<decltype(*method)>;
      const std::string kind(bench::name(ps.kind));
      for (const host_loop loop : {host_loop::gathered, host_loop::batch}) {
        if (loop == host_loop::batch && !batch) continue;
        auto array = std::make_shared<contact_array<M>>(method, ps, cfg_.contacts, false, loop, ahead);
        const std::string bench_name = fmt::format("{}/{}/{}", loop == host_loop::batch ? "batch" : "arrays", name, kind);
        steps_per_iteration_[bench_name] = static_cast<double>(cfg_.contacts);
        host_target_[bench_name] = {name, kind, loop == host_loop::batch};
        register_array(bench_name, array);
      }
    }
  }
  /// A contact array as a Google Benchmark and as a --profile target.
  template <class Array>
  void register_array(const std::string& bench_name, std::shared_ptr<Array> array) {
    profiles_[bench_name] = profile_job(array);
    benchmark::RegisterBenchmark(bench_name.c_str(), [array](benchmark::State& st) { array->run(st); })
        ->MinTime(cfg_.min_time)
        ->Unit(benchmark::kNanosecond);
  }

  /// Cost against path length: every contact through one whole lap of `length` steps.
  template <class Method>
  void add_length_scaling(const std::string& name, std::shared_ptr<const Method> method, path_kind kind) {
    for (std::size_t length : cfg_.scaling_lengths) {
      auto& ps = scaling_paths_.emplace_back(
          std::make_unique<path_set>(make_paths(kind, length, cfg_.variants, s_.scale())));
      auto runner = std::make_shared<lap_runner<Method>>(method, *ps, cfg_.scaling_contacts);
      const std::string bench_name = fmt::format("length/{}/{}/{}", name, bench::name(kind), length);
      steps_per_iteration_[bench_name] = static_cast<double>(runner->steps_per_iteration());
      const std::string series = fmt::format("{}/{}", name, bench::name(kind));
      length_series_[series].push_back({static_cast<double>(length), 0, static_cast<double>(runner->peak_bytes())});
      length_target_[bench_name] = {series, length_series_[series].size() - 1};
      benchmark::RegisterBenchmark(bench_name.c_str(), [runner](benchmark::State& st) { runner->run(st); })
          ->MinTime(cfg_.min_time)
          ->Unit(benchmark::kNanosecond);
    }
  }

  void run_accuracy() {
    for (auto& job : accuracy_jobs_) job();
  }
  bool profile(const std::string& bench_name, std::size_t steps) {
    const auto it = profiles_.find(bench_name);
    if (it == profiles_.end()) return false;
    it->second(steps);
    return true;
  }
  void file_times(const std::map<std::string, double>& seconds_per_iteration) {
    for (const auto& [bench_name, seconds] : seconds_per_iteration) {
      const auto steps = steps_per_iteration_.find(bench_name);
      if (steps == steps_per_iteration_.end()) continue;  // another section's benchmark
      const double ns = 1e9 * seconds / steps->second;
      if (const auto t = target_.find(bench_name); t != target_.end()) table_[t->second.first][t->second.second].ns = ns;
      if (const auto t = length_target_.find(bench_name); t != length_target_.end())
        length_series_[t->second.first][t->second.second].ns = ns;
      if (const auto t = floor_target_.find(bench_name); t != floor_target_.end()) floor_[t->second.first][t->second.second] = ns;
      if (const auto t = host_target_.find(bench_name); t != host_target_.end()) {
        host_loop_times& h = host_arrays_[t->second.method][t->second.kind];
        (t->second.batch ? h.batch : h.gathered) = ns;
      }
    }
  }

  [[nodiscard]] const std::vector<std::string>& methods() const { return methods_; }
  [[nodiscard]] const std::vector<path_set>& paths() const { return paths_; }
  [[nodiscard]] const std::map<std::string, std::map<std::string, cell>>& table() const { return table_; }
  [[nodiscard]] const std::map<std::string, std::vector<point>>& length_series() const { return length_series_; }
  [[nodiscard]] const std::map<std::string, std::map<std::string, double>>& floor() const { return floor_; }
  [[nodiscard]] const std::map<std::string, std::map<std::string, host_loop_times>>& host_arrays() const {
    return host_arrays_;
  }

 private:
  const run_config& cfg_;
  const setting& s_;
  std::vector<path_set> paths_;
  std::vector<reference_forces> reference_;
  std::vector<std::unique_ptr<path_set>> scaling_paths_;
  std::vector<std::string> methods_;
  std::vector<std::function<void()>> accuracy_jobs_;
  std::map<std::string, std::function<void(std::size_t)>> profiles_;
  std::map<std::string, double> steps_per_iteration_;
  std::map<std::string, std::pair<std::string, std::string>> target_;
  std::map<std::string, std::pair<std::string, std::size_t>> length_target_;
  std::map<std::string, std::pair<std::string, std::string>> floor_target_;
  std::map<std::string, std::map<std::string, double>> floor_;  // method -> path kind -> ns per step
  struct host_target {
    std::string method, kind;
    bool batch;
  };
  std::map<std::string, host_target> host_target_;
  std::map<std::string, std::map<std::string, host_loop_times>> host_arrays_;  // method -> path kind
  std::map<std::string, std::map<std::string, cell>> table_;
  std::map<std::string, std::vector<point>> length_series_;
};

/// Collects CPU seconds per iteration (single-threaded runs: CPU time is the least disturbed
/// by other processes on a shared machine), and prints the usual console table.
class collecting_reporter : public benchmark::ConsoleReporter {
 public:
  collecting_reporter() : ConsoleReporter(OO_Tabular) {}
  std::map<std::string, double> seconds_per_iteration;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs)
      if (!r.error_occurred && r.run_type == Run::RT_Iteration && r.iterations > 0)
        seconds_per_iteration[r.run_name.function_name] = r.cpu_accumulated_time / static_cast<double>(r.iterations);
    ConsoleReporter::ReportRuns(runs);
  }
};

template <std::size_t N>
auto capacity(const setting& s, bool energy = false, merge_rule rule = merge_rule::least_bound) {
  return [&s, energy, rule](const path_set&) {
    return std::make_shared<engine_method<fixed_bands<N>>>(s.law, s.f, s.kappa, history_options{0, energy, rule});
  };
}

void register_methods(suite& b, const setting& s, batch_prefetch ahead) {
  const auto dynamic = [&s](double delta, bool energy) {
    return [&s, delta, energy](const path_set&) {
      return std::make_shared<engine_method<dynamic_bands>>(s.law, s.f, s.kappa, history_options{delta, energy});
    };
  };
  b.add("exact", dynamic(0, false));
  b.add("exact+energy", dynamic(0, true));
  b.add("capacity-4", capacity<4>(s));
  b.add("capacity-8", capacity<8>(s));
  b.add("capacity-16", capacity<16>(s));
  b.add("capacity-32", capacity<32>(s));
  b.add("capacity-16+energy", capacity<16>(s, true));
  // merge_rule::force_relative (issue 15, item 3; docs/history.md, "merging")
  b.add("capacity-4-relative", capacity<4>(s, false, merge_rule::force_relative));
  b.add("capacity-8-relative", capacity<8>(s, false, merge_rule::force_relative));
  b.add("capacity-16-relative", capacity<16>(s, false, merge_rule::force_relative));
  for (int e = 2; e <= 8; ++e) b.add(fmt::format("merge-1e-{}", e), dynamic(std::pow(10.0, -e), false));
  for (std::size_t n : {100, 1000, 10000})
    b.add(fmt::format("spring-bed-{}", n), [&s, n](const path_set& ps) {
      return std::make_shared<spring_bed_method>(s.law, s.f, s.kappa, ps.max_zeta, n);
    });
  const tangential_law<hertz_law> engine(s.law, s.f, s.kappa, {0, false});
  const monotone_table table(engine, s.zeta0, 64);
  b.add("lookup-table", [table](const path_set&) { return std::make_shared<competitor_method<monotone_table>>(table); });
  const dem_shortcut dem(s.law, s.f, s.pair.effective_shear_modulus());
  b.add("dem-shortcut", [dem](const path_set&) { return std::make_shared<competitor_method<dem_shortcut>>(dem); });
  b.add("hertz-force", [&s](const path_set&) { return std::make_shared<hertz_force_method>(s.law); });
  // The floor of issue 15 beside the real loop: the shortcut, capacity 16 and exact.
  b.add_floor("dem-shortcut", [dem](const path_set&) { return std::make_shared<competitor_method<dem_shortcut>>(dem); });
  b.add_floor("capacity-16", capacity<16>(s));
  b.add_floor("exact", dynamic(0, false));
  // The host with kinematics arrays: a loop over them, and step_batch with its prefetch (issue 15, item 2).
  b.add_host_arrays("dem-shortcut", [dem](const path_set&) { return std::make_shared<competitor_method<dem_shortcut>>(dem); },
                    false, ahead);
  b.add_host_arrays("capacity-16", capacity<16>(s), true, ahead);
  b.add_host_arrays("exact", dynamic(0, false), true, ahead);
  // Capacity scaling beyond the main table (the impact path fills the stack).
  b.add_on("capacity-64", capacity<64>(s), 1, false);
  b.add_on("capacity-128", capacity<128>(s), 1, false);
}

/// The main table's ns per step, for the host-arrays section's comparison with the real loop.
std::map<std::string, std::map<std::string, double>> real_loop_ns(const std::map<std::string, std::map<std::string, cell>>& table) {
  std::map<std::string, std::map<std::string, double>> out;
  for (const auto& [m, per] : table)
    for (const auto& [kind, c] : per) out[m][kind] = c.ns;
  return out;
}

void register_length_scaling(suite& b, const setting& s) {
  auto exact = std::make_shared<const engine_method<dynamic_bands>>(s.law, s.f, s.kappa, history_options{0, false});
  auto cap16 = std::make_shared<const engine_method<fixed_bands<16>>>(s.law, s.f, s.kappa, history_options{0, false});
  for (path_kind k : {path_kind::walk, path_kind::decaying_fretting}) {
    b.add_length_scaling("exact", exact, k);
    b.add_length_scaling("capacity-16", cap16, k);
  }
}

/// Every tangential model of the table in the same oblique impact (impact_accuracy.hpp); the
/// exact engine first (the reference). Smoke mode: two incidences, no 1000-spring bed.
impact_accuracy oblique_impacts(const setting& s, bool smoke) {
  std::vector<double> psi;
  for (int i = 1; i <= (smoke ? 2 : 32); ++i) psi.push_back(0.25 * i * (smoke ? 8 : 1));
  impact_accuracy acc(s.law, s.f, s.kappa, psi);
  const auto engine = [&](auto storage, double delta) {
    return engine_method<decltype(storage)>(s.law, s.f, s.kappa, history_options{delta, false});
  };
  acc.add("exact", engine(dynamic_bands{}, 0));
  acc.add("capacity-4", engine(fixed_bands<4>{}, 0));
  acc.add("capacity-8", engine(fixed_bands<8>{}, 0));
  acc.add("capacity-16", engine(fixed_bands<16>{}, 0));
  acc.add("capacity-32", engine(fixed_bands<32>{}, 0));
  acc.add("capacity-16-relative", engine_method<fixed_bands<16>>(s.law, s.f, s.kappa,
                                                                  history_options{0, false, merge_rule::force_relative}));
  acc.add("merge-1e-2", engine(dynamic_bands{}, 1e-2));
  acc.add("merge-1e-4", engine(dynamic_bands{}, 1e-4));
  for (std::size_t n : {std::size_t{100}, std::size_t{1000}})
    if (!smoke || n == 100)
      acc.add(fmt::format("spring-bed-{}", n), spring_bed_method(s.law, s.f, s.kappa, 1.001 * acc.max_approach(), n));
  const tangential_law<hertz_law> reference(s.law, s.f, s.kappa, {0, false});
  acc.add("lookup-table", competitor_method<monotone_table>(monotone_table(reference, s.zeta0, 64)));
  acc.add("dem-shortcut", competitor_method<dem_shortcut>(dem_shortcut(s.law, s.f, s.pair.effective_shear_modulus())));
  return acc;
}

struct options {
  std::string mode = "full";
  std::string json, tsv, markdown, profile;
  std::size_t profile_steps = 2000;
  elfric::batch_prefetch prefetch{};  ///< for the batch/ benchmarks
  std::vector<char*> passthrough;
};

[[noreturn]] void usage_error(const std::string& message) {
  std::fprintf(stderr, "elfric-bench: %s\n", message.c_str());
  std::exit(2);
}

/// "STATE,BAND": two distances in contacts, each digits only (0 turns that stage off).
elfric::batch_prefetch parse_prefetch(const std::string& v) {
  const std::size_t comma = v.find(',');
  const auto digits = [](const std::string& t) { return !t.empty() && t.size() <= 9 && t.find_first_not_of("0123456789") == std::string::npos; };
  if (comma == std::string::npos || !digits(v.substr(0, comma)) || !digits(v.substr(comma + 1)))
    usage_error(fmt::format("--prefetch = {}, but must be STATE,BAND: two integers >= 0 (0 turns a stage off)", v));
  return {std::stoul(v.substr(0, comma)), std::stoul(v.substr(comma + 1))};
}

options parse(int argc, char** argv) {
  options o;
  o.passthrough.push_back(argv[0]);
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    const auto value = [&](const char* what) -> std::string {
      if (i + 1 >= argc) usage_error(fmt::format("{} needs a value ({})", a, what));
      return argv[++i];
    };
    if (a == "--quick") o.mode = "quick";
    else if (a == "--smoke") o.mode = "smoke";
    else if (a == "--json") o.json = value("output file");
    else if (a == "--tsv") o.tsv = value("output file");
    else if (a == "--markdown") o.markdown = value("output file");
    else if (a == "--profile") o.profile = value("benchmark name, e.g. exact/impact or vector/vector-dynamic/orbit");
    else if (a == "--profile-steps") {
      const std::string v = value("time steps");
      try {
        o.profile_steps = std::stoul(v);
      } catch (const std::exception&) {
        usage_error(fmt::format("--profile-steps = {}, but must be a positive integer", v));
      }
    } else if (a == "--prefetch") o.prefetch = parse_prefetch(value("STATE,BAND: distances in contacts, 0 = off"));
    else if (a.rfind("--benchmark_", 0) == 0) o.passthrough.push_back(argv[i]);
    else if (a == "--help" || a == "-h") {
      std::puts("elfric-bench [--quick | --smoke] [--json FILE] [--tsv FILE] [--markdown FILE]\n"
                "             [--profile NAME [--profile-steps N]] [--prefetch STATE,BAND] [--benchmark_* flags]\n"
                "--prefetch: step_batch's distances for the batch/ benchmarks (default 16,8; 0 turns a stage off)");
      std::exit(0);
    } else usage_error(fmt::format("unknown option {} (see --help)", a));
  }
  return o;
}

}  // namespace
}  // namespace elfric::bench

int main(int argc, char** argv) {
  using namespace elfric::bench;
  options opt = parse(argc, argv);
  for (const std::string* out : {&opt.json, &opt.tsv, &opt.markdown}) {  // before a minute of measuring
    if (out->empty()) continue;
    const auto dir = std::filesystem::absolute(*out).parent_path();
    if (!std::filesystem::is_directory(dir))
      usage_error(fmt::format("output file = {}: directory {} does not exist", *out, dir.string()));
  }
  try {
    const run_config cfg = config_for(opt.mode);
    const setting s;
    suite b(cfg, s);
    register_methods(b, s, opt.prefetch);
    register_length_scaling(b, s);
    vector_section vec(cfg.length, cfg.variants, cfg.contacts, cfg.state_budget, cfg.min_time, s.law, s.f, s.kappa,
                       s.scale());
    if (!opt.profile.empty()) {  // one benchmark (scalar or vector/...) under valgrind: nothing else runs
      if (!b.profile(opt.profile, opt.profile_steps) && !vec.profile(opt.profile, opt.profile_steps))
        usage_error(fmt::format("--profile = {}: no such benchmark", opt.profile));
      return 0;
    }
    const double load_before = load_average();
    b.run_accuracy();
    int bargc = static_cast<int>(opt.passthrough.size());
    benchmark::Initialize(&bargc, opt.passthrough.data());
    collecting_reporter reporter;
    benchmark::RunSpecifiedBenchmarks(&reporter);
    benchmark::Shutdown();
    b.file_times(reporter.seconds_per_iteration);
    vec.file_times(reporter.seconds_per_iteration);

    std::vector<const path_set*> kinds;
    for (const auto& ps : b.paths()) kinds.push_back(&ps);
    const elfric::tangential_law<elfric::hertz_law> engine(s.law, s.f, s.kappa, {0, false});
    const dem_shortcut dem(s.law, s.f, s.pair.effective_shear_modulus());
    const auto batch = batch_throughput(kinds, cfg.batch_contacts, cfg.batch_warmup, cfg.batch_steps, engine, dem, opt.prefetch);

    report rep{cfg.mode, cfg.length, cfg.variants, cfg.contacts, load_before, load_average(),
               b.methods(), b.table(), b.length_series(), batch, oblique_impacts(s, cfg.mode == "smoke"),
               vec.results(), b.floor(), host_arrays_results{opt.prefetch, b.host_arrays(), real_loop_ns(b.table())}};
    if (!opt.json.empty()) write_atomically(opt.json, rep.json());
    if (!opt.tsv.empty()) write_atomically(opt.tsv, rep.tsv());
    if (!opt.markdown.empty()) write_atomically(opt.markdown, rep.markdown());
    std::fputs(rep.summary().c_str(), stdout);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "elfric-bench: %s\n", e.what());
    return 2;
  }
  return 0;
}
