// SPDX-License-Identifier: MIT
// elfric chung-ooi: the eight Chung & Ooi (2011) DEM benchmark tests, one CSV block per test, and their plots.
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>

#include <fmt/format.h>

#include <elfric/models/chung_ooi.hpp>
#include <elfric/models/parse.hpp>

#include "common.hpp"
#include "plot.hpp"

namespace elfric::cli {

namespace {
struct chung_ooi_cli {
  int test = 0, steps = 2000, points = 0;
  std::string material, tension = "allow", plot, reference;
};

/// Digitised published points to overlay: CSV `series,x,y` ('#' comments, the series name
/// optionally "quoted"), one plotted series per name in order of appearance.
std::vector<plot_series> read_reference(const std::string& file) {
  std::ifstream in(file);
  if (!in) throw input_error(fmt::format("--reference = '{}' cannot be read", file));
  std::vector<plot_series> out;
  std::map<std::string, std::size_t> index;
  bool header = false;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (!header) {
      if (line != "series,x,y") throw input_error(fmt::format("{}:{}: the header must be series,x,y", file, number));
      header = true;
      continue;
    }
    std::size_t name_end = line[0] == '"' ? line.find('"', 1) : line.find(',');
    if (name_end == std::string::npos) throw input_error(fmt::format("{}:{}: expected series,x,y", file, number));
    const std::string name = line[0] == '"' ? line.substr(1, name_end - 1) : line.substr(0, name_end);
    const std::size_t x_start = line.find(',', name_end) + 1, y_start = line.find(',', x_start);
    if (x_start == 0 || y_start == std::string::npos) throw input_error(fmt::format("{}:{}: expected series,x,y", file, number));
    const std::string where = fmt::format("{}:{}", file, number);
    const double x = parse_number(line.substr(x_start, y_start - x_start), where + " x");
    const double y = parse_number(line.substr(y_start + 1), where + " y");
    if (!index.contains(name)) {
      index[name] = out.size();
      out.push_back({name + " (published)", {}, {}, fmt::format("points pt {} ps 1.2", 4 + 2 * static_cast<int>(out.size()))});
    }
    out[index[name]].x.push_back(x), out[index[name]].y.push_back(y);
  }
  if (out.empty()) throw input_error(fmt::format("--reference = '{}' holds no points", file));
  return out;
}

/// The rows of one material: the whole sweep, or `points` of it evenly picked (a quick run).
std::vector<double> sweep_of(const chung_ooi_test& t, int points) {
  if (points <= 0 || static_cast<std::size_t>(points) >= t.sweep.size()) return t.sweep;
  std::vector<double> out;
  for (int k = 0; k < points; ++k)
    out.push_back(t.sweep[points == 1 ? 0 : k * (t.sweep.size() - 1) / (points - 1)]);
  return out;
}

struct block {
  const chung_ooi_test* test;
  std::vector<std::size_t> materials;
  std::vector<std::vector<std::vector<double>>> rows;  // [material][row] = parameter, columns...
};

/// The plotted pair of columns per test (indices into parameter + columns), the analytic
/// companion (reference < 0: none) and the axis labels.
struct plot_choice {
  int x, y, reference;
  const char *xlabel, *ylabel;
};
plot_choice choice_for(int test) {
  switch (test) {
    case 1:
    case 2: return {0, 3, 7, "v (m/s)", "peak force (N)"};  // against Hertz's closed form
    case 3: return {0, 2, 0, "e_{in}", "e_{out}"};          // the diagonal
    case 4: return {0, 1, 5, "incidence (deg)", "tangential restitution"};
    case 5: return {0, 2, 4, "v_t/(f v_n)", "R omega'/(f v_n)"};
    case 6: return {1, 2, 4, "3.5 f (1 + e) v_n/v_{st}", "beta = -(slip after)/(slip before)"};
    case 7: return {0, 2, -1, "omega_{in} (rad/s)", "omega_{out} (rad/s)"};
    default: return {0, 3, -1, "tan incidence = v_{st}/v_{cn}", "tan recoil = v'_{st}/v'_{cn}"};  // test 8
  }
}

void plot_blocks(const std::string& file, const std::vector<block>& blocks, const std::vector<plot_series>& reference_points) {
  const std::filesystem::path path(file);
  for (const block& b : blocks) {
    const auto [x, y, reference, xlabel, ylabel] = choice_for(b.test->number);
    plot_spec spec{fmt::format("Chung and Ooi (2011), test {}", b.test->number), xlabel, ylabel, {}, ""};
    for (std::size_t m = 0; m < b.materials.size(); ++m) {
      plot_series s{fmt::format("{} (elfric)", b.test->materials[b.materials[m]].name), {}, {}, "linespoints lw 2 pt 7 ps 0.6"};
      plot_series r{fmt::format("{} (Hertz / rigid body)", b.test->materials[b.materials[m]].name), {}, {}, "lines lw 1 dt 2"};
      for (const auto& row : b.rows[m]) {
        s.x.push_back(row[x]), s.y.push_back(row[y]);
        if (reference >= 0) r.x.push_back(row[x]), r.y.push_back(row[reference]);
      }
      spec.series.push_back(s);
      if (reference >= 0) spec.series.push_back(r);
    }
    for (const auto& p : reference_points) spec.series.push_back(p);
    // one file per test when several are plotted: NAME-testN.ext
    const std::string target = blocks.size() == 1 ? file
                                                  : (path.parent_path() / fmt::format("{}-test{}{}", path.stem().string(),
                                                                                      b.test->number, path.extension().string()))
                                                        .string();
    render_plot(target, spec);
  }
}

std::string run_chung_ooi(const chung_ooi_cli& o) {
  if (o.tension != "allow" && o.tension != "clip")
    throw input_error(fmt::format("--tension = '{}' must be allow or clip", o.tension));
  if (o.points < 0) throw input_error(fmt::format("--points = {} must be >= 0", o.points));
  const chung_ooi_options options{o.steps, o.tension == "clip"};
  std::vector<const chung_ooi_test*> tests;
  if (o.test == 0)
    for (const auto& t : chung_ooi_tests()) tests.push_back(&t);
  else
    tests.push_back(&chung_ooi_test_number(o.test));
  std::vector<block> blocks;
  for (const chung_ooi_test* t : tests) {
    block b{t, {}, {}};
    for (std::size_t m = 0; m < t->materials.size(); ++m)
      if (o.material.empty() || t->materials[m].name == o.material) b.materials.push_back(m);
    if (b.materials.empty()) {
      std::string names;
      for (const auto& m : t->materials) names += (names.empty() ? "" : ", ") + m.name;
      throw input_error(fmt::format("--material = '{}' is not a material of test {} ({})", o.material, t->number, names));
    }
    for (std::size_t m : b.materials) {
      b.rows.emplace_back();
      for (double x : sweep_of(*t, o.points)) {
        std::vector<double> row{x};
        for (double v : chung_ooi_row(*t, m, x, options)) row.push_back(v);
        b.rows.back().push_back(std::move(row));
      }
    }
    blocks.push_back(std::move(b));
  }
  if (!o.reference.empty() && (o.plot.empty() || blocks.size() != 1))
    throw input_error("--reference needs --plot and a single --test");
  if (!o.plot.empty()) plot_blocks(o.plot, blocks, o.reference.empty() ? std::vector<plot_series>{} : read_reference(o.reference));  // before any output: a failed plot leaves stdout empty
  std::string out;
  for (const block& b : blocks) {
    if (!out.empty()) out += "\n";
    out += fmt::format("# chung-ooi test {}: {}\ntest,material,{}", b.test->number, b.test->title, b.test->parameter);
    for (const auto& c : b.test->columns) out += "," + c;
    out += "\n";
    for (std::size_t m = 0; m < b.materials.size(); ++m)
      for (const auto& row : b.rows[m]) {
        out += fmt::format("{},{}", b.test->number, b.test->materials[b.materials[m]].name);
        for (double v : row) out += fmt::format(",{:.10g}", v);
        out += "\n";
      }
  }
  return out;
}
}  // namespace

void add_chung_ooi_command(CLI::App& root, command& selected) {
  auto o = std::make_shared<chung_ooi_cli>();
  CLI::App* sub = root.add_subcommand(
      "chung-ooi",
      "The eight DEM benchmark tests of Chung & Ooi (2011, Granular Matter 13:643), each over its\n"
      "published parameter range: Hertz law, Tsuji damping for the prescribed restitution (alpha\n"
      "solved exactly for e), the history engine for friction (Coulomb limit f times the elastic\n"
      "normal force), spin and two-body impulses. One CSV block per test ('#' title line, header,\n"
      "rows). SI units, as the benchmark states its inputs (docs/chung_ooi.md).");
  sub->add_option("--test", o->test, "1..8 (default: all eight)")->transform(whole_number())->check(CLI::Range(1, 8));
  sub->add_option("--material", o->material, "only this material of the test (names as in the CSV)");
  sub->add_option("--steps", o->steps, "time steps per undamped contact duration")->transform(whole_number())->capture_default_str();
  sub->add_option("--points", o->points, "only this many parameter values per material, evenly picked (0: all)")->transform(whole_number())
      ->capture_default_str();
  sub->add_option("--tension", o->tension,
                  "allow: the damped normal force may pull near separation (Tsuji's model); clip: max(0, F)")
      ->capture_default_str();
  sub->add_option("--reference", o->reference,
                  "CSV series,x,y of digitised published points to overlay on the plot of one --test (docs/chung_ooi/)");
  sub->add_option("--plot", o->plot,
                  "render each test's main curve to FILE.svg or FILE.png (several tests: FILE-testN.svg)");
  sub->callback([o, &selected] { selected = [o] { return run_guarded([&] { return run_chung_ooi(*o); }); }; });
}

}  // namespace elfric::cli
