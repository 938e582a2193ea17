// SPDX-License-Identifier: MIT
// elfric history on two-component paths: one CSV row per vertex, from the vector spring bed, the radial reference or the fast band engine.
#include "history_vector.hpp"

#include <algorithm>

#include <fmt/format.h>

#include <elfric/history/radial_reference.hpp>
#include <elfric/history/vector_spring_bed.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/models/path_file.hpp>

#include "plot.hpp"

namespace elfric::cli {

bool is_vector_path(const std::string& text) {
  return path_has_column(text, "xi_x") || path_has_column(text, "Fy");
}

namespace {

struct vector_vertex {
  double zeta;
  vec2 xi;
  int line;
};

template <class Model, class Law>
std::string drive(Model& model, const Law& law, const std::vector<vector_vertex>& path, const std::string& plot,
                  double zeta_max, double f, double kappa) {
  std::string out = "zeta,xi_x,xi_y,Fz,Fx,Fy,dissipation\n";
  plot_series orbit{"xi / (f kappa zeta_max)", {}, {}, "lines lw 2"}, force{"F / (f Fz_max)", {}, {}, "lines lw 2"};
  for (const auto& v : path) {
    model.step(v.zeta, v.xi);
    const vec2 fo = model.tangential_force();
    out += fmt::format("{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g},{:.17g}\n", v.zeta, v.xi.x, v.xi.y,
                       law.force(std::max(v.zeta, 0.0)), fo.x, fo.y, model.dissipation());
    const double ds = f * kappa * zeta_max, fs = f * law.force(zeta_max);
    orbit.x.push_back(v.xi.x / ds), orbit.y.push_back(v.xi.y / ds);
    force.x.push_back(fo.x / fs), force.y.push_back(fo.y / fs);
  }
  if (!plot.empty())
    render_plot(plot, {"Displacement orbit and force orbit (normalised)", "x component", "y component",
                       {std::move(orbit), std::move(force)}, "set size ratio -1"});
  return out;
}

std::vector<vector_vertex> read_vertices(const std::string& text, const std::string& source) {
  std::vector<vector_vertex> path;
  for (const auto& row : parse_path_columns(text, source, {"zeta", "xi_x", "xi_y"}))
    path.push_back({row.values[0], {row.values[1], row.values[2]}, row.line});
  return path;
}

}  // namespace

std::string run_vector_history(const path_options& o, const path_setup& setup, const vector_history_options& v,
                               const std::string& text) {
  if (setup.control == path_control::force)
    throw input_error("--control force: two-component paths take displacement control only (columns zeta,xi_x,xi_y)");
  if (v.rings < 2) throw input_error(fmt::format("--rings = {} must be >= 2", v.rings));
  if (!(v.max_increment > 0 && v.max_increment <= 1))
    throw input_error(fmt::format("--max-increment = {} must be in (0, 1]", v.max_increment));
  if (v.springs < 1) throw input_error(fmt::format("--springs = {} must be >= 1", v.springs));
  if (v.bands && v.reference) throw input_error("--bands and --reference choose different models: give one");
  if (v.capacity != 0 && !v.bands)
    throw input_error(fmt::format("--capacity = {}: on two-component paths only the band engine (--bands) has one", v.capacity));
  if (v.capacity != 0 && v.capacity != 16 && v.capacity != 64)
    throw input_error(fmt::format("--capacity = {} with --bands must be 16 or 64 (or 0: exact)", v.capacity));
  const std::string source = o.path == "-" ? "<stdin>" : o.path;
  const auto path = read_vertices(text, source);
  double zeta_max = 0;
  for (const auto& p : path) zeta_max = std::max(zeta_max, p.zeta);
  if (!(zeta_max > 0)) throw input_error(fmt::format("{}: the path never brings the bodies into contact", source));
  return std::visit(
      [&](const auto& law) -> std::string {
        using L = std::decay_t<decltype(law)>;
        if constexpr (!two_component_law<L>) {
          throw input_error(fmt::format("law {}: two-component paths need an axisymmetric (3D) law", law.name()));
        } else {
          const double kappa = compliance_ratio_for(law, setup.pair, o.kappa);
          if (v.reference) {
            if constexpr (requires { law.compliance_ratio(); }) {
              throw input_error(fmt::format("--reference: law {} is local (no elastic coupling between points)",
                                            law.name()));
            } else {
              radial_reference model(law, o.friction, kappa, zeta_max,
                                     {static_cast<std::size_t>(v.rings), v.max_increment});
              return drive(model, law, path, o.plot, zeta_max, o.friction, kappa);
            }
          }
          if (v.bands) {
            const auto run_bands = [&]<class Storage>(Storage) {
              vector_contact<L, Storage> model(law, o.friction, kappa);
              return drive(model, law, path, o.plot, zeta_max, o.friction, kappa);
            };
            if (v.capacity == 16) return run_bands(fixed_vector_bands<16>{});
            if (v.capacity == 64) return run_bands(fixed_vector_bands<64>{});
            return run_bands(dynamic_vector_bands{});
          }
          vector_spring_bed model(law, o.friction, kappa, zeta_max, static_cast<std::size_t>(v.springs));
          return drive(model, law, path, o.plot, zeta_max, o.friction, kappa);
        }
      },
      setup.law);
}

}  // namespace elfric::cli
