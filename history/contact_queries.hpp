// SPDX-License-Identifier: MIT
// What a contact state implies, without side effects: the slip zone, the traction, the tangent stiffness, the stored energy.
#pragma once
#include <cmath>
#include <cstddef>

#include <elfric/history/contact_state.hpp>
#include <elfric/history/tangential_parameters.hpp>
#include <elfric/laws/law_access.hpp>

namespace elfric {

/// Where the contact slips now: the stick zone is the contact area at stick_level.
struct slip_zone {
  double stick_level;     ///< λ* (ζ* for 3D laws); equals λ when fully stuck, 0 in gross slip
  double stick_radius;    ///< c = a(λ*)
  double contact_radius;  ///< a = a(λ)
  int direction;          ///< sign of the slip traction in the slip zone (0 when fully stuck)
};

/// One-sided tangent stiffnesses for implicit codes.
struct tangent_stiffness {
  double dfx_dxi_forward;   ///< ∂F_x/∂ξ for increasing ξ
  double dfx_dxi_backward;  ///< ∂F_x/∂ξ for decreasing ξ
  double dfx_dzeta_loading;    ///< ∂F_x/∂ζ at fixed ξ for increasing ζ
  double dfx_dzeta_unloading;  ///< ∂F_x/∂ζ at fixed ξ for decreasing ζ
};

}  // namespace elfric

namespace elfric::detail {

/// F'(U) at the top U of the highest band that can still take slip in direction s.
template <NormalLaw Law, class S>
double front_stiffness(const tangential_parameters<Law>& p, const contact_state<S>& st, int s) noexcept {
  double upper = st.lambda;
  for (std::size_t j = st.bands.size(); j-- > 0;) {
    if (p.f - s * st.bands[j].weight > 0) return p.law.stiffness(upper);
    upper = st.bands[j].level;
  }
  return 0;
}

template <NormalLaw Law, class S>
[[nodiscard]] slip_zone slip_zone_of(const tangential_parameters<Law>& p, const contact_state<S>& st) noexcept {
  const double a = p.law.contact_radius(st.lambda);
  if (st.bands.empty()) return {st.lambda, a, a, 0};
  const band& top = st.bands.back();
  if (p.f == 0) return {0, 0, a, 0};  // nothing can stick: the whole contact slips (with zero traction)
  if (std::abs(top.weight) < p.f) return {st.lambda, a, a, 0};
  // the bottom band slipping is gross slip: no stick zone, even where a(0+) > 0 (flat punch)
  const double c = top.level > 0 ? p.law.contact_radius(top.level) : 0.0;
  return {top.level, c, a, top.weight > 0 ? 1 : -1};
}

/// q(x) = Σ w_j [p(x;λ_{j+1}) − p(x;λ_j)]; O(bands that x lies in).
template <NormalLaw Law, class S>
[[nodiscard]] double traction_at(const tangential_parameters<Law>& p, const contact_state<S>& st, double x) noexcept {
  double q = 0, upper = st.lambda;
  for (std::size_t j = st.bands.size(); j-- > 0;) {
    const band& b = st.bands[j];
    if (p.law.pressure(x, upper) == 0 && p.law.contact_radius(upper) <= std::abs(x)) break;
    q += b.weight * pressure_difference(p.law, x, upper, b.level);
    upper = b.level;
  }
  return q;
}

template <NormalLaw Law, class S>
[[nodiscard]] tangent_stiffness stiffness_of(const tangential_parameters<Law>& p, const contact_state<S>& st) noexcept {
  if (st.bands.empty() || !(st.lambda > 0)) return {0, 0, 0, 0};
  const double k_top = p.law.stiffness(st.lambda);
  const band& top = st.bands.back();
  double unloading = 0;
  if (p.f > 0 && std::abs(top.weight) >= p.f) {
    const int s = top.weight > 0 ? 1 : -1;
    unloading = s * p.f * (k_top - front_stiffness(p, st, s));
  }
  return {front_stiffness(p, st, +1) / p.kappa, front_stiffness(p, st, -1) / p.kappa, 0.0, unloading};
}

/// Stored tangential energy E_t = ∫ w(h) u(h) F'(h) dh with u(h) = κ ∫_h^λ w (docs/theory.md).
template <NormalLaw Law, class S>
[[nodiscard]] double stored_energy_of(const tangential_parameters<Law>& p, const contact_state<S>& st) noexcept
  requires(Law::has_finite_approach)
{
  double energy = 0, u_upper = 0, upper = st.lambda;
  for (std::size_t j = st.bands.size(); j-- > 0;) {
    const band& b = st.bands[j];
    const bool top = j + 1 == st.bands.size();
    const double span = top ? st.top_span : b.force_span;
    const double width = top ? st.top_width : upper - b.level;
    const double tail = force_integral(p.law, upper) - force_integral(p.law, b.level) - width * p.law.force(b.level);
    energy += b.weight * u_upper * span + p.kappa * b.weight * b.weight * tail;
    u_upper += p.kappa * b.weight * width;
    upper = b.level;
  }
  return energy;
}

}  // namespace elfric::detail
