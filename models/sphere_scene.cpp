#include <elfric/models/sphere_scene.hpp>

#include <elfric/laws/errors.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/models/material.hpp>

namespace elfric {

sphere_scene_report sphere_scene::run() const {
  const auto pair = contact_pair::equal(material(youngs_modulus, poisson_ratio));
  detail::require_positive("sphere scene", "radius", radius);
  detail::require_nonnegative("sphere scene", "friction f", friction);
  detail::require_positive("sphere scene", "approach zeta", approach);
  const hertz_law law(pair.effective_modulus(), radius / 2);
  const double kappa = pair.compliance_ratio();

  sphere_scene_report r{};
  r.effective_modulus = pair.effective_modulus();
  r.effective_shear_modulus = pair.effective_shear_modulus();
  r.kappa = kappa;
  r.effective_radius = radius / 2;
  for (int i = 1; i <= normal_rows; ++i) {
    const double z = 2 * approach * i / normal_rows;
    r.normal.push_back({z, law.force(z), law.contact_radius(z), law.stiffness(z)});
  }
  r.loading_zeta = approach;
  r.loading_normal_force = law.force(approach);
  const double full_slip = friction * kappa * approach;
  for (int i = 0; i < loading_rows; ++i) {
    const double xi = full_slip * i / (loading_rows - 1);
    const double zeta_star = approach - xi / (friction * kappa);
    const double fx = friction * force_difference(law, approach, zeta_star);
    r.loading.push_back({xi, fx, fx / (friction * r.loading_normal_force),
                         law.contact_radius(zeta_star) / law.contact_radius(approach)});
  }
  return r;
}

}  // namespace elfric
