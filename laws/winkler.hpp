// Winkler elastic foundation (3D): independent springs p = k_z(ζ − f(r))_+ (Johnson 1985, elastic foundation; closed_forms.md §4).
#pragma once
#include <cmath>
#include <numbers>
#include <string_view>

#include <elfric/laws/errors.hpp>
#include <elfric/laws/local_profile.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// Axisymmetric gap f(r) on a bed of springs, k_z normal and k_x tangential stiffness per
/// unit area per unit displacement [force/length³]:
///   p(r) = k_z(ζ − f(r))_+,  f(a) = ζ,  F = 2πk_z∫_0^a (ζ − f) r dr = ∫_0^ζ πk_z a(s)² ds,
///   dF/dζ = πk_z a².  Paraboloid: a = √(2Rζ) (not Hertz's √(Rζ)), F = πk_zRζ²;
///   cone: a = ζ/tanθ, F = πk_zζ³/(3tan²θ); power c rⁿ: F = πk_z(n/(n+2))ζa²; table: exact
///   for the piecewise-linear gap. κ = k_z/k_x = compliance_ratio(): the reduction
///   q = f[p(ζ) − p(ζ*)], ζ* = ζ − ξ/(fκ) is exact spring by spring.
/// Valid as a model wherever the springs are independent (thin layers, brushes, MDR beds).
class winkler_law {
 public:
  static constexpr law_dimension dimension = law_dimension::three_d;
  static constexpr bool has_finite_approach = true;

  winkler_law(local_profile profile, double normal_stiffness, double tangential_stiffness)
      : profile_(std::move(profile)),
        kz_(detail::require_positive("winkler", "kz", normal_stiffness)),
        kx_(detail::require_positive("winkler", "kx", tangential_stiffness)) {
    if (profile_.profile_kind() == local_profile::kind::rounded_punch)
      throw invalid_parameter("winkler", "profile", 0, "paraboloid, cone, power or table");
  }

  [[nodiscard]] static constexpr std::string_view name() noexcept { return "winkler"; }
  [[nodiscard]] const local_profile& profile() const noexcept { return profile_; }
  [[nodiscard]] double normal_stiffness() const noexcept { return kz_; }
  [[nodiscard]] double tangential_stiffness() const noexcept { return kx_; }
  /// κ = k_z/k_x.
  [[nodiscard]] double compliance_ratio() const noexcept { return kz_ / kx_; }

  template <class T>
  [[nodiscard]] T contact_radius(T zeta) const noexcept { return profile_.radius(zeta); }
  template <class T>
  [[nodiscard]] T force(T zeta) const noexcept {
    return T(std::numbers::pi * kz_) * profile_.moment(2, zeta, T(0));
  }
  template <class T>
  [[nodiscard]] T stiffness(T zeta) const noexcept {
    const T a = contact_radius(zeta);
    return T(std::numbers::pi * kz_) * a * a;
  }
  [[nodiscard]] double pressure(double r, double zeta) const noexcept {
    if (!(zeta > 0)) return 0.0;
    return kz_ * std::max(0.0, zeta - profile_.height(r));
  }
  [[nodiscard]] double pressure_difference(double r, double z1, double z2) const noexcept {
    if (z1 > z2 && z2 > 0 && profile_.height(r) < z2) return kz_ * (z1 - z2);
    return pressure(r, z1) - pressure(r, z2);
  }
  /// ∫_0^ζ F = πk_z∫_0^ζ (ζ − s) a(s)² ds.
  [[nodiscard]] double force_integral(double zeta) const noexcept {
    return std::numbers::pi * kz_ * profile_.weighted_moment(2, zeta);
  }
  [[nodiscard]] double force_difference(double z1, double z2) const noexcept {
    if (z1 >= z2) return std::numbers::pi * kz_ * profile_.moment(2, z1, z2);
    return -std::numbers::pi * kz_ * profile_.moment(2, z2, z1);
  }

 private:
  local_profile profile_;
  double kz_, kx_;
};

}  // namespace elfric
