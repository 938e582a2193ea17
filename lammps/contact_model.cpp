// SPDX-License-Identifier: MIT
// The elfric side of the LAMMPS pair style: Hertz + the history engines (2D scalar; 3D two-component, with its contact frame) on states kept in LAMMPS's per-contact storage.
#include "contact_model.hpp"

#include <cmath>
#include <new>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/history/vector_frame.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>
#include <elfric/models/restitution.hpp>

namespace elfric::lammps {
namespace {

/// Calls run(std::type_identity<Slot<N>>{}) for the capacity N. Every slot type is trivially
/// copyable, so LAMMPS may move the bytes between its arrays, ranks and restart files as it
/// moves its own history doubles.
template <template <std::size_t> class Slot, class Run>
auto with_capacity(int capacity, Run&& run) {
  switch (capacity) {
    case 4: return run(std::type_identity<Slot<4>>{});
    case 8: return run(std::type_identity<Slot<8>>{});
    case 16: return run(std::type_identity<Slot<16>>{});
    case 32: return run(std::type_identity<Slot<32>>{});
    case 64: return run(std::type_identity<Slot<64>>{});
    default: throw std::invalid_argument(fmt::format("capacity = {} must be one of 4, 8, 16, 32, 64", capacity));
  }
}

/// 2D: the scalar state. 3D: the two-component state and the frame its vectors are written in.
template <std::size_t N>
using scalar_slot = fixed_state<N>;
template <std::size_t N>
struct vector_slot {
  fixed_vector_state<N> memory;
  vec3 t1, n;  // t2 = n × t1
};

template <class State>
std::size_t doubles_of(std::type_identity<State>) noexcept {
  return (sizeof(State) + sizeof(double) - 1) / sizeof(double);
}

/// The state living in the host's double storage. reset_state constructs it there; LAMMPS
/// only copies those bytes whole, which keeps a trivially copyable object intact.
template <class State>
State& state_in(double* slot) noexcept {
  static_assert(std::is_trivially_copyable_v<State> && alignof(State) <= alignof(double));
  return *std::launder(reinterpret_cast<State*>(slot));
}
template <class State>
const State& state_in(const double* slot) noexcept {
  return state_in<State>(const_cast<double*>(slot));
}

tangential_law<hertz_law> engine(const contact_material& m, double relative_radius) {
  return tangential_law<hertz_law>(hertz_law(m.effective_modulus, relative_radius), m.friction, m.kappa,
                                   history_options{.merge_tolerance = 0, .track_dissipation = m.track_dissipation});
}

vector_tangential_law<hertz_law> vector_engine(const contact_material& m, double relative_radius) {
  static_assert(two_component_law<hertz_law>);
  return vector_tangential_law<hertz_law>(hertz_law(m.effective_modulus, relative_radius), m.friction, m.kappa,
                                          m.track_dissipation);
}

using detail::cross3, detail::dot3;

vec3 unit(const vec3& v) noexcept {
  const double k = 1 / std::sqrt(dot3(v, v));
  return {k * v[0], k * v[1], k * v[2]};
}

/// The frame of the unit normal n whose t1 is `along` projected on the tangent plane
/// (Gram–Schmidt), t2 = n × t1.
contact_frame frame_along(const vec3& along, const vec3& n) noexcept {
  const double k = dot3(along, n);
  const vec3 t1 = unit({along[0] - k * n[0], along[1] - k * n[1], along[2] - k * n[2]});
  return {t1, cross3(n, t1), n};
}

/// x turned by the rotation vector phi (Rodrigues: x + sin θ k×x + 2 sin²(θ/2) k×(k×x), θ = |phi|).
vec3 turned(const vec3& x, const vec3& phi) noexcept {
  const double angle = std::sqrt(dot3(phi, phi));
  if (angle == 0) return x;
  const vec3 k{phi[0] / angle, phi[1] / angle, phi[2] / angle};
  const double s = std::sin(angle), h = 2 * std::sin(0.5 * angle) * std::sin(0.5 * angle);
  const vec3 kx = cross3(k, x), kkx = cross3(k, kx);
  return {x[0] + s * kx[0] + h * kkx[0], x[1] + s * kx[1] + h * kkx[1], x[2] + s * kx[2] + h * kkx[2]};
}

vec3 vec3_of(const double* p) noexcept { return {p[0], p[1], p[2]}; }

}  // namespace

contact_material make_material(double young_modulus, double poisson_ratio, double friction, double kappa,
                               int capacity, bool track_dissipation, bool against_plane) {
  try {
    const material body(young_modulus, poisson_ratio);
    const auto pair = against_plane ? contact_pair::rigid(body) : contact_pair::equal(body);
    if (!(friction >= 0) || !std::isfinite(friction))
      throw std::invalid_argument(fmt::format("friction = {} must be finite and >= 0", friction));
    if (kappa != 0 && !(kappa > 0 && std::isfinite(kappa)))
      throw std::invalid_argument(fmt::format("kappa = {} must be finite and > 0", kappa));
    state_doubles(capacity);  // validates the capacity
    return {pair.effective_modulus(), friction, kappa > 0 ? kappa : pair.compliance_ratio(), capacity,
            track_dissipation};
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {  // elfric's invalid_parameter: one type for the pair style
    throw std::invalid_argument(e.what());
  }
}

void set_restitution(contact_material& m, double restitution, bool clip_tension) {
  try {
    const tsuji_damping d = tsuji_damping_for(restitution, clip_tension);
    m.restitution = restitution, m.damping_alpha = d.alpha, m.clip_tension = clip_tension;
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {  // model_error: no α found
    throw std::invalid_argument(fmt::format("restitution = {}: {}", restitution, e.what()));
  }
}

double normal_force(const contact_material& m, double relative_radius, double zeta, double elastic,
                    double normal_mass, double approach_rate) noexcept {
  if (m.damping_alpha == 0 && !m.clip_tension) return elastic;
  const tsuji_damping d{m.damping_alpha, m.clip_tension};
  const double stiffness = hertz_law(m.effective_modulus, relative_radius).force(1.0);  // K of K ζ^{3/2}
  return tsuji_normal_force(d, elastic, tsuji_viscosity(d, normal_mass, stiffness, zeta) * approach_rate);
}

std::size_t state_doubles(int capacity) {
  return with_capacity<scalar_slot>(capacity, [](auto slot) { return doubles_of(slot); });
}

void reset_state(const contact_material& m, double* slot) {
  with_capacity<scalar_slot>(m.capacity, [&]<class State>(std::type_identity<State>) { new (slot) State{}; });
}

contact_force step_contact(const contact_material& m, double relative_radius, double* slot, double zeta,
                           double xi_increment) noexcept {
  return with_capacity<scalar_slot>(m.capacity, [&]<class State>(std::type_identity<State>) {
    State& st = state_in<State>(slot);
    const auto law = engine(m, relative_radius);
    // untracked, the dissipation (the state's last, cold cache line) stays unread: it is 0
    const double before = m.track_dissipation ? st.dissipation : 0.0;
    law.step(st, zeta, st.xi + xi_increment);
    return contact_force{law.normal_force(st), st.tangential_force, m.track_dissipation ? st.dissipation - before : 0.0};
  });
}

contact_report report_contact(const contact_material& m, double relative_radius, const double* slot) noexcept {
  return with_capacity<scalar_slot>(m.capacity, [&]<class State>(std::type_identity<State>) {
    const State& st = state_in<State>(slot);
    const auto zone = engine(m, relative_radius).slip(st);
    return contact_report{st.tangential_force, zone.stick_level, static_cast<double>(st.bands.size()),
                          st.dissipation, st.error_bound};
  });
}

// ---- 3D --------------------------------------------------------------------------------------

std::size_t state_doubles_3d(int capacity) {
  return with_capacity<vector_slot>(capacity, [](auto slot) { return doubles_of(slot); });
}

void reset_state_3d(const contact_material& m, double* slot, const double* normal) {
  with_capacity<vector_slot>(m.capacity, [&]<class Slot>(std::type_identity<Slot>) {
    Slot& c = *new (slot) Slot{};
    const vec3 n = vec3_of(normal);
    const contact_frame fr = frame_along(std::abs(n[2]) < 0.9 ? vec3{0, 0, 1} : vec3{1, 0, 0}, n);
    // t2 along the chosen axis: t1 = t2 × n (for n ⟂ ẑ, ẑ × n)
    c.t1 = cross3(fr.t1, n), c.n = n;
  });
}

contact_force_3d step_contact_3d(const contact_material& m, double relative_radius, double* slot, double zeta,
                                 const contact_motion& motion) {
  return with_capacity<vector_slot>(m.capacity, [&]<class Slot>(std::type_identity<Slot>) {
    Slot& c = state_in<Slot>(slot);
    const vec3 spin = vec3_of(motion.spin), n = vec3_of(motion.normal), slip = vec3_of(motion.slip);
    // The last step's frame turned with the pair's mean spin, then carried onto n' by the
    // minimal rotation: tilt_memory re-expresses the memory in the new basis.
    const vec3 t1 = turned(c.t1, spin), n0 = turned(c.n, spin);
    const contact_frame from{t1, cross3(n0, t1), n0};
    // A contact without memory takes t1 along its first slip: an objective choice, and the
    // engine then sees a path along t1 as the 2D contact does (collinear but for rounding).
    const double normal_slip = dot3(slip, n);
    const vec3 slip_t{slip[0] - normal_slip * n[0], slip[1] - normal_slip * n[1], slip[2] - normal_slip * n[2]};
    const bool virgin = c.memory.bands.empty() && dot3(slip_t, slip_t) > 0;
    const contact_frame to = frame_along(virgin ? slip_t : t1, n);
    if (virgin) c.memory.xi = {};  // nothing is stored: the frame is free
    else tilt_memory(c.memory, from, to);
    c.t1 = to.t1, c.n = to.n;
    const auto law = vector_engine(m, relative_radius);
    const double before = m.track_dissipation ? c.memory.dissipation : 0.0;  // as in step_contact
    law.step(c.memory, zeta, c.memory.xi + vec2{dot3(slip, to.t1), dot3(slip, to.t2)});
    const vec2 f = c.memory.tangential_force;
    return contact_force_3d{law.normal_force(c.memory),
                            {-(f.x * to.t1[0] + f.y * to.t2[0]), -(f.x * to.t1[1] + f.y * to.t2[1]),
                             -(f.x * to.t1[2] + f.y * to.t2[2])},
                            m.track_dissipation ? c.memory.dissipation - before : 0.0};
  });
}

contact_report report_contact_3d(const contact_material& m, const double* slot) noexcept {
  return with_capacity<vector_slot>(m.capacity, [&]<class Slot>(std::type_identity<Slot>) {
    const auto& st = state_in<Slot>(slot).memory;
    return contact_report{norm(st.tangential_force), -1, static_cast<double>(st.bands.size()), st.dissipation, -1};
  });
}

}  // namespace elfric::lammps
