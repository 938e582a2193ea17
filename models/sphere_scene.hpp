// The default scene: two equal elastic spheres — their Hertz law and the Cattaneo–Mindlin loading curve.
#pragma once
#include <vector>

namespace elfric {

struct sphere_scene_report {
  double effective_modulus, effective_shear_modulus, kappa, effective_radius;
  struct normal_row {
    double zeta, force, contact_radius, stiffness;
  };
  std::vector<normal_row> normal;
  double loading_zeta, loading_normal_force;
  struct loading_row {
    double xi, tangential_force, force_ratio, stick_ratio;
  };
  std::vector<loading_row> loading;
  /// Fretting at constant normal force: load to +Q*, unload to −Q*, reload to +Q*, by the
  /// history engine under force control; its dissipated energy against Mindlin's formula.
  double fretting_amplitude;  ///< Q*
  struct fretting_row {
    double xi, tangential_force, dissipation;
  };
  std::vector<fretting_row> fretting;
  double cycle_energy, mindlin_energy;
};

/// Two equal spheres of radius R each (relative radius R/2), E, ν, friction f; the
/// tangential loading runs at constant approach ζ from ξ = 0 to gross slip, ξ = fκζ.
struct sphere_scene {
  double radius = 0.010;            // m (10 mm)
  double youngs_modulus = 210e9;    // Pa (steel)
  double poisson_ratio = 0.3;
  double friction = 0.3;
  double approach = 5e-6;           // m
  int normal_rows = 10;
  int loading_rows = 11;
  double fretting_ratio = 0.6;      // Q*/(f F_z)
  int fretting_rows = 8;            // per branch

  [[nodiscard]] sphere_scene_report run() const;
};

}  // namespace elfric
