// SPDX-License-Identifier: MIT
// The contact frame of a DEM host: the whole two-component memory rotated by a twist about the normal, or re-expressed after a tilt of the normal.
//
// A host stores ξ, F and the bands' weights in a tangent basis (t1, t2) of its contact normal
// n. When the pair turns, the memory must turn with it as one rigid body (every band by the
// same proper rotation), or a spin of the pair would read as a tangential displacement and
// dissipate. The tilt uses the minimal rotation taking n to n′ (Rodrigues), which carries
// the old tangent plane onto the new one; the host's own spin about n′ is a twist on top.
#pragma once
#include <array>
#include <cmath>
#include <cstddef>
#include <string_view>

#include <fmt/format.h>

#include <elfric/history/vec2.hpp>
#include <elfric/history/vector_bands.hpp>
#include <elfric/laws/errors.hpp>

namespace elfric {

/// A proper rotation of the tangent plane, as its matrix [[xx, xy], [yx, yy]].
struct plane_rotation {
  double xx = 1, xy = 0, yx = 0, yy = 1;
  [[nodiscard]] vec2 operator()(vec2 v) const noexcept { return {xx * v.x + xy * v.y, yx * v.x + yy * v.y}; }
};

/// Rotates every stored vector of the state — ξ, F, each band's weight and cached force below
/// — by r. Levels, spans and the dissipation are unchanged.
template <class S>
void rotate_memory(vector_contact_state<S>& st, const plane_rotation& r) noexcept {
  st.xi = r(st.xi);
  st.tangential_force = r(st.tangential_force);
  for (std::size_t j = 0; j < st.bands.size(); ++j) {
    st.bands[j].weight = r(st.bands[j].weight);
    st.bands[j].force_below = r(st.bands[j].force_below);
  }
}

/// The twist: the pair has spun by `angle` (radians, counter-clockwise from t1 to t2) about the
/// normal relative to the host's tangent basis.
template <class S>
void twist_memory(vector_contact_state<S>& st, double angle) {
  if (!std::isfinite(angle)) throw invalid_parameter("twist_memory", "angle", angle, "finite");
  const double c = std::cos(angle), s = std::sin(angle);
  rotate_memory(st, {c, -s, s, c});
}

using vec3 = std::array<double, 3>;

/// An orthonormal right-handed tangent basis (t1, t2) of the unit normal n = t1 × t2.
struct contact_frame {
  vec3 t1, t2, n;
};

namespace detail {
inline double dot3(const vec3& a, const vec3& b) noexcept { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
inline vec3 cross3(const vec3& a, const vec3& b) noexcept {
  return vec3{a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
}  // namespace detail

/// Throws invalid_parameter unless the frame is orthonormal and right-handed (n = t1 × t2) to
/// 1e-12: the rotation below is proper only then, and a host's rounded frame passes.
inline void require_frame(const contact_frame& fr, std::string_view which) {
  using detail::cross3, detail::dot3;
  const vec3 c = cross3(fr.t1, fr.t2);
  double worst = 0;
  for (double d : {dot3(fr.t1, fr.t1) - 1, dot3(fr.t2, fr.t2) - 1, dot3(fr.n, fr.n) - 1, dot3(fr.t1, fr.t2),
                   c[0] - fr.n[0], c[1] - fr.n[1], c[2] - fr.n[2]})
    worst = std::isnan(d) || std::abs(d) > worst ? std::abs(d) : worst;
  if (!(worst <= 1e-12))
    throw invalid_parameter("tilt_rotation", which, worst,
                            "an orthonormal right-handed frame (t1, t2, n = t1 x t2): the deviation is the value, <= 1e-12");
}

/// The plane rotation that re-expresses vectors of the old tangent plane in the new basis after
/// the minimal rotation R taking n to n′: entry (i, j) = t′_i · R t_j. Throws invalid_parameter
/// for a frame that is not orthonormal and right-handed, model_error when the normal flips
/// (n·n′ <= −1 + 1e-12: no unique minimal rotation).
inline plane_rotation tilt_rotation(const contact_frame& from, const contact_frame& to) {
  using detail::cross3, detail::dot3;
  require_frame(from, "from frame");
  require_frame(to, "to frame");
  const double c = dot3(from.n, to.n);
  if (!(c > -1 + 1e-12))
    throw model_error(fmt::format("tilt_rotation: the normal turns by about 180 degrees (n.n' = {})", c));
  const vec3 v = cross3(from.n, to.n);
  // Rodrigues with the axis unnormalised: R x = c x + v × x + (v·x)/(1 + c) v
  const auto rotate = [&](const vec3& x) {
    const vec3 vx = cross3(v, x);
    const double k = dot3(v, x) / (1 + c);
    return vec3{c * x[0] + vx[0] + k * v[0], c * x[1] + vx[1] + k * v[1], c * x[2] + vx[2] + k * v[2]};
  };
  const vec3 r1 = rotate(from.t1), r2 = rotate(from.t2);
  return {dot3(to.t1, r1), dot3(to.t1, r2), dot3(to.t2, r1), dot3(to.t2, r2)};
}

/// The tilt: the host's normal moved from `from.n` to `to.n` and it now uses the basis of `to`.
template <class S>
void tilt_memory(vector_contact_state<S>& st, const contact_frame& from, const contact_frame& to) {
  rotate_memory(st, tilt_rotation(from, to));
}

}  // namespace elfric
