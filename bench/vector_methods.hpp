// SPDX-License-Identifier: MIT
// The vector section's methods behind methods.hpp's shape: make_state(), step(state, vector_sample) -> {F_z, F}, bytes(state).
#pragma once
#include <cstddef>
#include <type_traits>

#include <elfric/history/vec2.hpp>
#include <elfric/history/vector_bands.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

#include "dem_shortcut_3d.hpp"
#include "methods.hpp"
#include "vector_paths.hpp"

namespace elfric::bench {

/// Normal force and tangential force vector after a step.
struct vector_force {
  double fz;
  vec2 f;
};
/// What contact_array sums so that the work cannot be elided (found by ADL).
inline double checksum(vector_force r) noexcept { return r.fz + r.f.x + r.f.y; }

/// The baseline: the scalar engine (methods.hpp's engine_method) fed ζ and ξ_x only, as a
/// host that ignores the second component would.
template <class Storage>
class scalar_x_method {
 public:
  using state = typename engine_method<Storage>::state;
  scalar_x_method(const hertz_law& law, double f, double kappa, history_options options)
      : scalar_(law, f, kappa, options) {}
  [[nodiscard]] state make_state() const { return scalar_.make_state(); }
  vector_force step(state& s, vector_sample p) const noexcept {
    const force_pair r = scalar_.step(s, {p.zeta, p.xi.x});
    return {r.fz, {r.fx, 0.0}};
  }
  [[nodiscard]] static std::size_t bytes(const state& s) noexcept { return engine_method<Storage>::bytes(s); }

 private:
  engine_method<Storage> scalar_;
};

/// The two-component engine with fixed or dynamic vector storage; F_z from the law.
template <class Storage>
class vector_engine_method {
 public:
  using state = vector_contact_state<Storage>;
  vector_engine_method(const hertz_law& law, double f, double kappa, bool track_dissipation)
      : engine_(law, f, kappa, track_dissipation) {}
  [[nodiscard]] state make_state() const { return {}; }
  vector_force step(state& s, vector_sample p) const {
    engine_.step(s, p.zeta, p.xi);
    return {engine_.normal_force(s), s.tangential_force};
  }
  /// Fixed storage: the whole struct. Dynamic: the struct plus the bands in use now.
  [[nodiscard]] static std::size_t bytes(const state& s) noexcept {
    return sizeof(state) + (is_dynamic ? s.bands.size() * sizeof(vector_band) : 0);
  }

 private:
  static constexpr bool is_dynamic = std::is_same_v<Storage, dynamic_vector_bands>;
  vector_tangential_law<hertz_law> engine_;
};

/// The 3D DEM shortcut of dem_shortcut_3d.hpp. It is a per-contact object (it keeps its law
/// and coefficients, and its implied work, in each contact), so the state is the object
/// itself; F_z is evaluated here as the other methods do, the shortcut not exposing its own.
class shortcut_3d_method {
 public:
  using state = dem_shortcut_3d<hertz_law>;
  shortcut_3d_method(const hertz_law& law, double f, double kappa) : law_(law), f_(f), kappa_(kappa) {}
  [[nodiscard]] state make_state() const { return {law_, f_, kappa_}; }
  vector_force step(state& s, vector_sample p) const noexcept {
    s.step(p.zeta, p.xi);
    return {law_.force(p.zeta), s.tangential_force()};
  }
  [[nodiscard]] static std::size_t bytes(const state&) noexcept { return sizeof(state); }

 private:
  hertz_law law_;
  double f_, kappa_;
};

}  // namespace elfric::bench
