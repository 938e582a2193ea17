// SPDX-License-Identifier: MIT
// The elfric side of the LAMMPS pair style: Hertz + the history engine on states kept in LAMMPS's per-contact storage.
#include "contact_model.hpp"

#include <new>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>
#include <elfric/models/restitution.hpp>

namespace elfric::lammps {
namespace {

/// Calls run(State{}) for the capacity: fixed_state<N>, trivially copyable, so LAMMPS may move
/// the bytes between its arrays, ranks and restart files as it moves its own history doubles.
template <class Run>
auto with_capacity(int capacity, Run&& run) {
  switch (capacity) {
    case 4: return run(fixed_state<4>{});
    case 8: return run(fixed_state<8>{});
    case 16: return run(fixed_state<16>{});
    case 32: return run(fixed_state<32>{});
    case 64: return run(fixed_state<64>{});
    default: throw std::invalid_argument(fmt::format("capacity = {} must be one of 4, 8, 16, 32, 64", capacity));
  }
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
  return with_capacity(capacity, []<class State>(State) { return (sizeof(State) + sizeof(double) - 1) / sizeof(double); });
}

void reset_state(const contact_material& m, double* slot) {
  with_capacity(m.capacity, [&]<class State>(State) { new (slot) State{}; });
}

contact_force step_contact(const contact_material& m, double relative_radius, double* slot, double zeta,
                           double xi_increment) noexcept {
  return with_capacity(m.capacity, [&]<class State>(State) {
    State& st = state_in<State>(slot);
    const auto law = engine(m, relative_radius);
    const double before = st.dissipation;
    law.step(st, zeta, st.xi + xi_increment);
    return contact_force{law.normal_force(st), st.tangential_force, st.dissipation - before};
  });
}

contact_report report_contact(const contact_material& m, double relative_radius, const double* slot) noexcept {
  return with_capacity(m.capacity, [&]<class State>(State) {
    const State& st = state_in<State>(slot);
    const auto zone = engine(m, relative_radius).slip(st);
    return contact_report{st.tangential_force, zone.stick_level, static_cast<double>(st.bands.size()),
                          st.dissipation, st.error_bound};
  });
}

}  // namespace elfric::lammps
