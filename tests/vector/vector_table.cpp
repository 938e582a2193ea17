// SPDX-License-Identifier: MIT
// elfric_vector_table: the named paths of docs/vector.md, each model against the radial reference, as a Markdown table.
//
//   elfric_vector_table [rings] [max_increment] [springs]     (defaults 80 0.01 400)
//   elfric_vector_table timing                                 (the timing line alone)
//
// After the table, the cost of one step of the node beds against the band engine (16 fixed bands), on one orbit.
#include <algorithm>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include <elfric/history/radial_reference.hpp>
#include <elfric/history/vector_node_bed.hpp>
#include <elfric/history/vector_spring_bed.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

#include "dem_shortcut_3d.hpp"  // bench/
#include "named_paths.hpp"
#include "step_timing.hpp"

using namespace elfric;

namespace {
const hertz_law law(1.0, 1.0);
constexpr double f = 0.3, kappa = 1.7 / 1.4, zeta0 = 0.01;  // κ of equal bodies with ν = 0.3
const double delta = f * kappa * zeta0;
const double force_unit = f * law.force(zeta0);

struct run {
  double force_error = 0;  ///< max over vertices of |F − F_ref| / (f F_z(ζ0))
  double dissipation = 0;  ///< over the last cycle, or the whole path
  double max_force = 0;    ///< max |F| / (f F_z(ζ0)) over the last cycle or path
};

template <class Model, class Dissipation>
run drive(Model& model, const test::named_path& p, const std::vector<vec2>& ref_forces, Dissipation dissipation,
          std::vector<vec2>* forces_out = nullptr) {
  run r;
  double start = 0;
  for (std::size_t k = 0; k < p.vertices.size(); ++k) {
    if (k == p.cycle_start) start = dissipation(model);
    model.step(p.vertices[k].zeta * zeta0, delta * p.vertices[k].xi);
    const vec2 fk = model.tangential_force();
    if (forces_out) forces_out->push_back(fk);
    if (!ref_forces.empty()) r.force_error = std::max(r.force_error, norm(fk - ref_forces[k]) / force_unit);
    if (k >= p.cycle_start) r.max_force = std::max(r.max_force, norm(fk) / force_unit);
  }
  r.dissipation = dissipation(model) - start;
  return r;
}

/// A model's dissipation against the reference's: relative, or in f F_z δ when the reference has none.
std::string against(double value, double ref) {
  const double unit = force_unit * delta;
  if (std::abs(ref) < 1e-4 * unit) return fmt::format("{:.1e} fFzδ", value / unit);
  return fmt::format("{:+.1f} %", 100 * (value / ref - 1));
}
}  // namespace

/// ns per step of the node beds, the band engine with 16 fixed bands and the bed (dissipation tracked by all), one process.
void print_timing() {
  const auto path = test::timing_orbit(zeta0, delta, 200);
  const auto [engine, n16, n32, bed] = test::least_ns_per_step(
      path, 9, [] { return vector_contact<hertz_law, fixed_vector_bands<16>>(law, f, kappa); },
      [] { return vector_node_bed<hertz_law, 16>(law, f, kappa); }, [] { return vector_node_bed<hertz_law, 32>(law, f, kappa); },
      [] { return vector_spring_bed(law, f, kappa, 1.05 * zeta0, 400); });
  fmt::print("\nOne step on an orbit (ellipses 0.6 × 0.3 δ of 64 steps, ζ ± 5 %, {} steps, CPU time, least of 9 rounds): band engine"
             " (16 fixed bands) {:.0f} ns, node bed M = 16 {:.0f} ns ({:.1f}×), M = 32 {:.0f} ns ({:.1f}×),"
             " bed (400 springs) {:.0f} ns ({:.1f}×)\n",
             path.size(), engine, n16, n16 / engine, n32, n32 / engine, bed, bed / engine);
}

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "timing") {
    print_timing();
    return 0;
  }
  const std::size_t rings = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 80;
  const double increment = argc > 2 ? std::strtod(argv[2], nullptr) : 0.01;
  const std::size_t springs = argc > 3 ? std::strtoul(argv[3], nullptr, 10) : 400;
  fmt::print("Hertz, f = {}, κ = {:.4f}; ξ in δ = fκζ0, forces in fF_z(ζ0); reference: {} rings, increments <= {} δ;"
             " bed: {} springs\n\n",
             f, kappa, rings, increment, springs);
  fmt::print("| path | reference D / (fF_zδ) | reference max abs F | bed: max abs ΔF | bed: D | shortcut: max abs ΔF |"
             " shortcut: D |"
             " engine: max abs ΔF | engine: D | nodes 16: max abs ΔF | nodes 16: D | nodes 32: max abs ΔF | nodes 32: D |\n"
             "| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |\n");
  for (const auto& p : test::named_paths()) {
    radial_reference ref(law, f, kappa, zeta0, {rings, increment});
    std::vector<vec2> ref_forces;
    const run r = drive(ref, p, {}, [](const auto& m) { return m.dissipation(); }, &ref_forces);
    vector_spring_bed bed(law, f, kappa, zeta0, springs);
    const run b = drive(bed, p, ref_forces, [](const auto& m) { return m.dissipation(); });
    bench::dem_shortcut_3d<hertz_law> dem(law, f, kappa);
    const run d = drive(dem, p, ref_forces, [](const auto& m) { return m.dissipation(); });
    vector_contact fast(law, f, kappa);
    const run e = drive(fast, p, ref_forces, [](const auto& m) { return m.dissipation(); });
    vector_node_bed<hertz_law, 16> nodes16(law, f, kappa);
    const run n16 = drive(nodes16, p, ref_forces, [](const auto& m) { return m.dissipation(); });
    vector_node_bed<hertz_law, 32> nodes32(law, f, kappa);
    const run n32 = drive(nodes32, p, ref_forces, [](const auto& m) { return m.dissipation(); });
    fmt::print("| {} | {:.4g} | {:.4f} | {:.2e} | {} | {:.2e} | {} | {:.2e} | {} | {:.2e} | {} | {:.2e} | {} |\n", p.name,
               r.dissipation / (force_unit * delta), r.max_force, b.force_error, against(b.dissipation, r.dissipation),
               d.force_error, against(d.dissipation, r.dissipation), e.force_error, against(e.dissipation, r.dissipation),
               n16.force_error, against(n16.dissipation, r.dissipation), n32.force_error,
               against(n32.dissipation, r.dissipation));
  }
  print_timing();
}
