// Accuracy on the DEM validation case: every method as the tangential law of the same oblique impact (models/oblique_impact.hpp).
#pragma once
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <elfric/models/oblique_impact.hpp>

#include "methods.hpp"

namespace elfric::bench {

/// A steel sphere (radius R of the law, ρ = 7850, I = 0.4 m R²) on a steel half-space at
/// v_n = 0.1, ψ_in = 0.25 … 8; every method runs in the same velocity-Verlet integrator
/// (2000 steps per contact duration) and is compared with the exact engine's ψ_out.
struct impact_accuracy {
  struct row {
    std::string method;
    std::vector<double> psi_out;
    double max_error;  ///< max |ψ_out − ψ_out,exact| over the incidences
  };
  double chi = 0;
  std::vector<double> psi_in;
  std::vector<row> rows;

  template <class Method>
  void add(const std::string& name, const Method& method, const hertz_law& law, double f, double kappa) {
    const impact_masses masses = impact_masses::body_on_base(mass(law), 0.4);
    const normal_impact normal = frictionless_impact(law, masses.normal, speed);
    chi = masses.normal / (2 * kappa * masses.tangential);
    row r{name, {}, 0};
    for (double psi : psi_in) {
      auto state = method.make_state();
      auto contact = [&](double zeta, double xi) {
        const force_pair p = method.step(state, {zeta, xi});
        return impact_contact_force{law.force(zeta), zeta > 0 ? p.fx : 0.0, step_regime::stuck};
      };
      impact_velocities out{};
      integrate_impact(masses, {speed, psi * f * kappa * speed}, normal.duration / steps, 2 * steps + 10, contact,
                       [](const impact_trace_row&) {}, out);
      r.psi_out.push_back(out.tangential / (f * kappa * speed));
    }
    if (!rows.empty())  // the first row is the exact engine
      for (std::size_t i = 0; i < psi_in.size(); ++i)
        r.max_error = std::max(r.max_error, std::abs(r.psi_out[i] - rows.front().psi_out[i]));
    rows.push_back(std::move(r));
  }

  static constexpr double speed = 0.1, density = 7850;
  static constexpr int steps = 2000;
  static double mass(const hertz_law& law) {
    return density * 4.0 / 3.0 * std::numbers::pi * std::pow(law.radius(), 3);
  }
  /// ζ_max of the impact, for the spring beds' extent.
  static double max_approach(const hertz_law& law) {
    return frictionless_impact(law, mass(law), speed).max_approach;
  }
};

}  // namespace elfric::bench
