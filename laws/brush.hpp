// Wire-brush strip: a 2D bed of independent springs per unit length (Jäger 1999a as cited by the reference paper; closed_forms.md §4).
#pragma once
#include <cmath>
#include <string_view>

#include <elfric/laws/errors.hpp>
#include <elfric/laws/local_profile.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Symmetric gap h(|x|) pressed into a strip of independent springs (k_z normal, k_x
/// tangential, per unit area per unit displacement), forces per unit length. Being
/// local, the law has a finite approach (λ = ζ, displacement control works):
///   p(x) = k_z(ζ − h(x))_+,  h(a) = ζ,  F' = k_z∫(ζ − h)dx = ∫_0^ζ 2k_z a(s) ds,  dF'/dζ = 2k_z a.
///   cylinder x²/(2R): a = √(2Rζ), F' = (4/3)k_z ζ a;
///   rounded punch (b, R): a = b + √(2Rζ), F' = 2k_z[bζ + (2/3)ζ√(2Rζ)] (a jumps 0 → b at first touch);
///   table (x, g): exact for the piecewise-linear gap.
/// κ = k_z/k_x = compliance_ratio(); the reduction is exact spring by spring.
class brush_law {
 public:
  static constexpr law_dimension dimension = law_dimension::plane_2d;
  static constexpr bool has_finite_approach = true;

  brush_law(local_profile profile, double normal_stiffness, double tangential_stiffness)
      : profile_(std::move(profile)),
        kz_(detail::require_positive("brush", "kz", normal_stiffness)),
        kx_(detail::require_positive("brush", "kx", tangential_stiffness)) {
    const auto k = profile_.profile_kind();
    if (k != local_profile::kind::paraboloid && k != local_profile::kind::rounded_punch &&
        k != local_profile::kind::table)
      throw invalid_parameter("brush", "profile", 0, "cylinder, rounded-punch or table");
  }

  [[nodiscard]] static constexpr std::string_view name() noexcept { return "brush"; }
  [[nodiscard]] const local_profile& profile() const noexcept { return profile_; }
  [[nodiscard]] double normal_stiffness() const noexcept { return kz_; }
  [[nodiscard]] double tangential_stiffness() const noexcept { return kx_; }
  [[nodiscard]] double compliance_ratio() const noexcept { return kz_ / kx_; }

  template <class T>
  [[nodiscard]] T contact_radius(T zeta) const noexcept { return profile_.radius(zeta); }
  template <class T>
  [[nodiscard]] T force(T zeta) const noexcept { return T(2 * kz_) * profile_.moment(1, zeta, T(0)); }
  template <class T>
  [[nodiscard]] T stiffness(T zeta) const noexcept { return T(2 * kz_) * contact_radius(zeta); }
  [[nodiscard]] double pressure(double x, double zeta) const noexcept {
    if (!(zeta > 0)) return 0.0;
    return kz_ * std::max(0.0, zeta - profile_.height(x));
  }
  [[nodiscard]] double pressure_difference(double x, double z1, double z2) const noexcept {
    if (z1 > z2 && z2 > 0 && profile_.height(x) < z2) return kz_ * (z1 - z2);
    return pressure(x, z1) - pressure(x, z2);
  }
  /// ∫_0^ζ F' = 2k_z∫_0^ζ (ζ − s) a(s) ds.
  [[nodiscard]] double force_integral(double zeta) const noexcept {
    return 2 * kz_ * profile_.weighted_moment(1, zeta);
  }
  [[nodiscard]] double force_difference(double z1, double z2) const noexcept {
    if (z1 >= z2) return 2 * kz_ * profile_.moment(1, z1, z2);
    return -2 * kz_ * profile_.moment(1, z2, z1);
  }

 private:
  local_profile profile_;
  double kz_, kx_;
};

}  // namespace elfric
