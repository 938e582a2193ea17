// SPDX-License-Identifier: MIT
// The elfric side of the LAMMPS pair style: the normal laws (Hertz, Winkler) + the history engines (2D scalar; 3D two-component, with its contact frame) on states kept in LAMMPS's per-contact storage.
#include "contact_model.hpp"

#include <cmath>
#include <new>
#include <stdexcept>
#include <string_view>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include <elfric/history/tangential_law.hpp>
#include <elfric/history/vector_frame.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/laws/winkler.hpp>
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
    default:
      throw std::invalid_argument(fmt::format("capacity = {} must be one of 4, 8, 16, 32, 64 or exact", capacity));
  }
}

/// 2D: the scalar state. 3D: the two-component state and the frame its vectors are written in.
template <std::size_t N>
using scalar_slot = fixed_state<N>;
template <class Memory>
struct framed {
  Memory memory;
  vec3 t1, n;  // t2 = n × t1
};
template <std::size_t N>
using vector_slot = framed<fixed_vector_state<N>>;
using exact_vector_slot = framed<dynamic_vector_state>;  // capacity exact in 3D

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

/// Calls run(law) with the pair's normal law on the gap r²/(2R): chosen once per contact step by
/// a switch, so every engine below is a template instantiation per law (no virtual call per band).
template <class Run>
decltype(auto) with_law(const contact_material& m, double relative_radius, Run&& run) {
  switch (m.law) {
    case normal_law::winkler:
      return run(winkler_law(local_profile::paraboloid("winkler", relative_radius), m.normal_stiffness,
                             m.tangential_stiffness));
    case normal_law::hertz: break;
  }
  return run(hertz_law(m.effective_modulus, relative_radius));
}

/// The scalar engine of the pair on the normal law `law`.
template <class Law>
tangential_law<Law> engine(const contact_material& m, Law law) {
  return tangential_law<Law>(std::move(law), m.friction, m.kappa,
                             history_options{.merge_tolerance = 0,
                                             .track_dissipation = m.track_dissipation,
                                             .full_stack_merge = m.force_relative_merge ? merge_rule::force_relative
                                                                                        : merge_rule::least_bound});
}

/// Calls run(engine) with the scalar engine of the pair's law.
template <class Run>
decltype(auto) with_engine(const contact_material& m, double relative_radius, Run&& run) {
  return with_law(m, relative_radius, [&](auto law) { return run(engine(m, std::move(law))); });
}

/// Calls run(engine) with the two-component engine of the pair's law.
template <class Run>
decltype(auto) with_vector_engine(const contact_material& m, double relative_radius, Run&& run) {
  return with_law(m, relative_radius, [&]<class Law>(Law law) {
    static_assert(two_component_law<Law>);
    return run(vector_tangential_law<Law>(std::move(law), m.friction, m.kappa, m.track_dissipation));
  });
}

/// One 2D step of any scalar state: F_z, F_x and the step's friction work.
template <class Engine, class State>
contact_force step_state(const Engine& law, State& st, double zeta, double xi_increment) noexcept {
  // untracked, the dissipation (the state's last, cold cache line) stays unread: it is 0
  const bool tracked = law.parameters().track;
  const double before = tracked ? st.dissipation : 0.0;
  law.step(st, zeta, st.xi + xi_increment);
  return contact_force{law.normal_force(st), st.tangential_force, tracked ? st.dissipation - before : 0.0};
}

template <class Engine, class State>
contact_report report_state(const Engine& law, const State& st) noexcept {
  return contact_report{st.tangential_force, law.slip(st).stick_level, static_cast<double>(st.bands.size()),
                        st.dissipation, st.error_bound, law.stored_energy(st)};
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

namespace {
void require_friction_and_capacity(double friction, int capacity) {
  if (!(friction >= 0) || !std::isfinite(friction))
    throw std::invalid_argument(fmt::format("friction = {} must be finite and >= 0", friction));
  state_doubles(capacity);  // validates the capacity
}
}  // namespace

contact_material make_material(double young_modulus, double poisson_ratio, double friction, double kappa,
                               int capacity, bool track_dissipation, bool against_plane) {
  try {
    const material body(young_modulus, poisson_ratio);
    const auto pair = against_plane ? contact_pair::rigid(body) : contact_pair::equal(body);
    require_friction_and_capacity(friction, capacity);
    if (kappa != 0 && !(kappa > 0 && std::isfinite(kappa)))
      throw std::invalid_argument(fmt::format("kappa = {} must be finite and > 0", kappa));
    return {pair.effective_modulus(), friction, kappa > 0 ? kappa : pair.compliance_ratio(), capacity,
            track_dissipation};
  } catch (const std::invalid_argument&) {
    throw;
  } catch (const std::exception& e) {  // elfric's invalid_parameter: one type for the pair style
    throw std::invalid_argument(e.what());
  }
}

namespace {
/// Why pair_style elfric takes none of the registry's other laws (docs/lammps.md, "Normal laws"):
/// the contact of two spheres is fixed by their radii, the gap r²/(2R).
struct refused_law {
  std::string_view name, why;
};
constexpr refused_law refused_laws[] = {
    {"power", "its profile c*r^n is a body of its own, not the gap r^2/(2R) of two spheres of the radii LAMMPS "
              "gives (n = 2, c = 1/(2R) is hertz); per-pair c, n would give every contact of the type pair the same "
              "tip whatever the particles' sizes"},
    {"cone", "a cone r*tan(theta) is not the gap of two spheres (their gap is the paraboloid r^2/(2R))"},
    {"flat-punch", "a flat punch of radius a is not the gap of two spheres (their gap is the paraboloid r^2/(2R))"},
    {"rounded-punch", "a punch with a flat of radius b is not the gap of two spheres (their gap is the paraboloid r^2/(2R))"},
    {"rounded-punch-2d", "it is a plane-strain line contact per unit length whose load parameter is the half-width "
                         "(no finite approach); LAMMPS's discs touch as spheres"},
    {"cylinder", "it is a plane-strain line contact per unit length whose load parameter is the half-width "
                 "(no finite approach); LAMMPS's discs touch as spheres (use hertz)"},
    {"half-plane", "it is a plane-strain line contact per unit length whose load parameter is the half-width "
                   "(no finite approach); LAMMPS's discs touch as spheres"},
    {"brush", "it is a strip of springs per unit length (2D); for spheres on a bed of springs use winkler"},
    {"tabulated", "its F_z(zeta) is sampled for one geometry and does not scale with the radii of the pair's particles"},
};
}  // namespace

normal_law parse_law(const std::string& word) {
  if (word == "hertz") return normal_law::hertz;
  if (word == "winkler") return normal_law::winkler;
  for (const auto& r : refused_laws)
    if (word == r.name)
      throw std::invalid_argument(fmt::format("law {} is refused: {}", word, r.why));
  throw std::invalid_argument(fmt::format("law = '{}' is not a normal law of pair_style elfric (hertz or winkler)", word));
}

contact_material make_winkler_material(double normal_stiffness, double tangential_stiffness, double friction,
                                       double kappa, int capacity, bool track_dissipation) {
  if (kappa != 0)
    throw std::invalid_argument(fmt::format("kappa = {}: law winkler takes kappa = kz/kx from its stiffnesses", kappa));
  if (!(normal_stiffness > 0) || !std::isfinite(normal_stiffness))
    throw std::invalid_argument(fmt::format("winkler: kz = {} must be finite and > 0", normal_stiffness));
  if (!(tangential_stiffness > 0) || !std::isfinite(tangential_stiffness))
    throw std::invalid_argument(fmt::format("winkler: kx = {} must be finite and > 0", tangential_stiffness));
  require_friction_and_capacity(friction, capacity);
  // κ as the registry's winkler law has it (k_z/k_x: the reduction is exact spring by spring).
  const double kappa_law =
      winkler_law(local_profile::paraboloid("winkler", 1), normal_stiffness, tangential_stiffness).compliance_ratio();
  contact_material m{0, friction, kappa_law, capacity, track_dissipation};
  m.law = normal_law::winkler;
  m.normal_stiffness = normal_stiffness, m.tangential_stiffness = tangential_stiffness;
  return m;
}

void set_restitution(contact_material& m, double restitution, bool clip_tension) {
  // Tsuji's ζ^{1/4} and α(e) are derived for Hertz's ζ^{3/2} (models/restitution.hpp).
  if (m.law != normal_law::hertz && (restitution != 1 || clip_tension))
    throw std::invalid_argument(fmt::format(
        "restitution e = {}{}: Tsuji's damping and its e(alpha) are derived for hertz; law winkler has no damping "
        "(give restitution 1, tension allow)",
        restitution, clip_tension ? ", tension clip" : ""));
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

int parse_capacity(const std::string& word) {
  if (word == "exact") return exact_capacity;
  for (const int n : {4, 8, 16, 32, 64})
    if (word == std::to_string(n)) return n;
  throw std::invalid_argument(fmt::format("capacity = '{}' must be one of 4, 8, 16, 32, 64 or exact", word));
}

restart_stamp current_restart_stamp() noexcept {
  // format 1: settings (capacity, dissipation, exchange, merge) and the materials, per type pair
  return {0x4c524645 /* "EFRL" */, 1, state_layout_version, vector_state_layout_version,
          static_cast<int>(sizeof(contact_material))};
}

std::size_t state_doubles(int capacity) {
  if (capacity == exact_capacity) return 1;  // the handle
  return with_capacity<scalar_slot>(capacity, [](auto slot) { return doubles_of(slot); });
}

void reset_state(const contact_material& m, double* slot) {
  with_capacity<scalar_slot>(m.capacity, [&]<class State>(std::type_identity<State>) { new (slot) State{}; });
}

namespace {
/// step_contact for the scalar engine of the law `normal`.
template <class Law>
contact_force step_fixed(const contact_material& m, const Law& normal, double* slot, double zeta,
                         double xi_increment) noexcept {
  const auto law = engine(m, normal);
  return with_capacity<scalar_slot>(m.capacity, [&]<class State>(std::type_identity<State>) {
    return step_state(law, state_in<State>(slot), zeta, xi_increment);
  });
}
/// The laws other than Hertz, out of line: the Hertz step below stays the code it was before
/// laws were added (one branch more).
[[gnu::noinline]] contact_force step_other_law(const contact_material& m, double relative_radius, double* slot,
                                               double zeta, double xi_increment) noexcept {
  return with_law(m, relative_radius, [&](const auto& normal) { return step_fixed(m, normal, slot, zeta, xi_increment); });
}
}  // namespace

contact_force step_contact(const contact_material& m, double relative_radius, double* slot, double zeta,
                           double xi_increment) noexcept {
  if (m.law != normal_law::hertz) return step_other_law(m, relative_radius, slot, zeta, xi_increment);
  return step_fixed(m, hertz_law(m.effective_modulus, relative_radius), slot, zeta, xi_increment);
}

contact_report report_contact(const contact_material& m, double relative_radius, const double* slot) noexcept {
  return with_capacity<scalar_slot>(m.capacity, [&]<class State>(std::type_identity<State>) {
    return with_engine(m, relative_radius, [&](const auto& law) { return report_state(law, state_in<State>(slot)); });
  });
}

// ---- 3D --------------------------------------------------------------------------------------

namespace {
/// A virgin 3D contact's frame for the unit normal n (t2 along ẑ projected on the tangent plane,
/// or x̂ near ±ẑ; t1 = t2 × n, so that for n ⟂ ẑ, t1 = ẑ × n).
template <class Slot>
void set_first_frame(Slot& c, const double* normal) noexcept {
  const vec3 n = vec3_of(normal);
  const contact_frame fr = frame_along(std::abs(n[2]) < 0.9 ? vec3{0, 0, 1} : vec3{1, 0, 0}, n);
  // t2 along the chosen axis: t1 = t2 × n (for n ⟂ ẑ, ẑ × n)
  c.t1 = cross3(fr.t1, n), c.n = n;
}

template <class Slot>
contact_force_3d step_framed(const contact_material& m, double relative_radius, Slot& c, double zeta,
                             const contact_motion& motion) {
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
  const double before = m.track_dissipation ? c.memory.dissipation : 0.0;  // as in step_state
  const double normal = with_vector_engine(m, relative_radius, [&](const auto& law) {
    law.step(c.memory, zeta, c.memory.xi + vec2{dot3(slip, to.t1), dot3(slip, to.t2)});
    return law.normal_force(c.memory);
  });
  const vec2 f = c.memory.tangential_force;
  return contact_force_3d{normal,
                          {-(f.x * to.t1[0] + f.y * to.t2[0]), -(f.x * to.t1[1] + f.y * to.t2[1]),
                           -(f.x * to.t1[2] + f.y * to.t2[2])},
                          m.track_dissipation ? c.memory.dissipation - before : 0.0};
}

template <class Slot>
contact_report report_framed(const Slot& c) noexcept {
  const auto& st = c.memory;
  return contact_report{norm(st.tangential_force), -1, static_cast<double>(st.bands.size()), st.dissipation, -1, -1};
}
}  // namespace

std::size_t state_doubles_3d(int capacity) {
  if (capacity == exact_capacity) return 1;  // the handle
  return with_capacity<vector_slot>(capacity, [](auto slot) { return doubles_of(slot); });
}

void reset_state_3d(const contact_material& m, double* slot, const double* normal) {
  with_capacity<vector_slot>(m.capacity, [&]<class Slot>(std::type_identity<Slot>) {
    set_first_frame(*new (slot) Slot{}, normal);
  });
}

contact_force_3d step_contact_3d(const contact_material& m, double relative_radius, double* slot, double zeta,
                                 const contact_motion& motion) {
  return with_capacity<vector_slot>(m.capacity, [&]<class Slot>(std::type_identity<Slot>) {
    return step_framed(m, relative_radius, state_in<Slot>(slot), zeta, motion);
  });
}

contact_report report_contact_3d(const contact_material& m, const double* slot) noexcept {
  return with_capacity<vector_slot>(m.capacity,
                                    [&]<class Slot>(std::type_identity<Slot>) { return report_framed(state_in<Slot>(slot)); });
}

// ---- exact memory (capacity exact) ------------------------------------------------------------

namespace {
/// A virgin state that keeps the band storage of what was there.
template <class State>
void make_virgin(State& st) noexcept {
  auto keep = std::move(st.bands);
  keep.clear();
  st = State{};
  st.bands = std::move(keep);
}
void make_virgin(exact_vector_slot& c) noexcept { make_virgin(c.memory); }

// Packed states (contact_model.hpp): 2D [n, λ, ξ, F_x, error bound, dissipation, top width,
// top span, slip error, n × (level, weight, force span, force below, merge error)];
// 3D [n, λ, ξ (2), F (2), dissipation, top width, top span, t1 (3), n (3),
// n × (level, weight (2), force span, force below (2))].
constexpr std::size_t packed_2d(std::size_t bands) noexcept { return 9 + 5 * bands; }
constexpr std::size_t packed_3d(std::size_t bands) noexcept { return 15 + 6 * bands; }

std::size_t band_count(const dynamic_state& st) noexcept { return st.bands.size(); }
std::size_t band_count(const exact_vector_slot& c) noexcept { return c.memory.bands.size(); }
std::size_t packed_of(const dynamic_state& st) noexcept { return packed_2d(band_count(st)); }
std::size_t packed_of(const exact_vector_slot& c) noexcept { return packed_3d(band_count(c)); }
std::size_t bytes_of(const dynamic_state& st) noexcept { return sizeof st + band_count(st) * sizeof(band); }
std::size_t bytes_of(const exact_vector_slot& c) noexcept { return sizeof c + band_count(c) * sizeof(vector_band); }

std::size_t pack_state(const dynamic_state& st, double* out) noexcept {
  std::size_t m = 0;
  for (const double v : {static_cast<double>(st.bands.size()), st.lambda, st.xi, st.tangential_force, st.error_bound,
                         st.dissipation, st.top_width, st.top_span, st.slip_error})
    out[m++] = v;
  for (std::size_t j = 0; j < st.bands.size(); ++j) {
    const band& b = st.bands[j];
    for (const double v : {b.level, b.weight, b.force_span, b.force_below, b.merge_error}) out[m++] = v;
  }
  return m;
}

std::size_t pack_state(const exact_vector_slot& c, double* out) noexcept {
  const auto& st = c.memory;
  std::size_t m = 0;
  for (const double v : {static_cast<double>(st.bands.size()), st.lambda, st.xi.x, st.xi.y, st.tangential_force.x,
                         st.tangential_force.y, st.dissipation, st.top_width, st.top_span, c.t1[0], c.t1[1], c.t1[2],
                         c.n[0], c.n[1], c.n[2]})
    out[m++] = v;
  for (std::size_t j = 0; j < st.bands.size(); ++j) {
    const vector_band& b = st.bands[j];
    for (const double v : {b.level, b.weight.x, b.weight.y, b.force_span, b.force_below.x, b.force_below.y}) out[m++] = v;
  }
  return m;
}

/// in[0] as a band count; throws for doubles that cannot be one (not a packed state).
std::size_t bands_in(const double* in) {
  const double n = in[0];
  if (!(n >= 0 && n < 1e9) || n != std::floor(n))
    throw std::invalid_argument(fmt::format("exact memory: {} is not a band count (not a packed state)", n));
  return static_cast<std::size_t>(n);
}

void unpack_state(dynamic_state& st, const double* in, std::size_t bands) {
  st.lambda = in[1], st.xi = in[2], st.tangential_force = in[3], st.error_bound = in[4];
  st.dissipation = in[5], st.top_width = in[6], st.top_span = in[7], st.slip_error = in[8];
  for (const double* b = in + 9; b < in + packed_2d(bands); b += 5) st.bands.push_back(band{b[0], b[1], b[2], b[3], b[4]});
}

void unpack_state(exact_vector_slot& c, const double* in, std::size_t bands) {
  auto& st = c.memory;
  st.lambda = in[1], st.xi = {in[2], in[3]}, st.tangential_force = {in[4], in[5]};
  st.dissipation = in[6], st.top_width = in[7], st.top_span = in[8];
  c.t1 = vec3_of(in + 9), c.n = vec3_of(in + 12);
  for (const double* b = in + 15; b < in + packed_3d(bands); b += 6)
    st.bands.push_back(vector_band{b[0], {b[1], b[2]}, b[3], {b[4], b[5]}});
}

/// The rank's exact states of one kind by handle (index + 1). A released state goes on the free
/// list with its band vector's capacity, and the next contact reuses it.
template <class State>
struct pool_of {
  std::vector<State> states;
  std::vector<char> live;     // handed out and not released
  std::vector<char> claimed;  // in the present sweep
  std::vector<std::size_t> free;
  State scratch;  // setup steps

  std::size_t index(double handle) const {
    const double k = handle - 1;
    if (!(k >= 0 && k < static_cast<double>(states.size())) || k != std::floor(k) ||
        !live[static_cast<std::size_t>(k)])
      throw std::invalid_argument(fmt::format("exact memory: handle {} is not a state of this rank", handle));
    return static_cast<std::size_t>(k);
  }
  State& operator[](double handle) { return states[index(handle)]; }
  const State& operator[](double handle) const { return states[index(handle)]; }
  /// A handle of a state with its old contents (virgin only for a state never used).
  double take() {
    if (free.empty()) {
      states.emplace_back();
      live.push_back(0);
      claimed.push_back(0);
      free.push_back(states.size() - 1);
    }
    const std::size_t k = free.back();
    free.pop_back();
    live[k] = 1;
    return static_cast<double>(k + 1);
  }
  double acquire() {
    const double h = take();
    make_virgin((*this)[h]);
    return h;
  }
  void release(double handle) {
    const std::size_t k = index(handle);
    live[k] = 0;
    free.push_back(k);
  }
  double clone(double handle) {
    const std::size_t from = index(handle);
    const double to = take();
    (*this)[to] = states[from];  // copy-assignment reuses the target's capacity
    if (index(to) < claimed.size()) claimed[index(to)] = 1;  // in a sweep: the clone is its caller's
    return to;
  }
  double unpack(const double* in, std::size_t* used) {
    const std::size_t bands = bands_in(in);
    const double h = acquire();
    unpack_state((*this)[h], in, bands);
    *used = packed_of((*this)[h]);
    return h;
  }
  bool claim(double handle) {
    const std::size_t k = index(handle);
    if (claimed[k]) return false;
    claimed[k] = 1;
    return true;
  }
  void end_sweep() {
    for (std::size_t k = 0; k < claimed.size(); ++k)
      if (live[k] && !claimed[k]) release(static_cast<double>(k + 1));
  }
  std::size_t bytes() const noexcept {
    std::size_t total = 0;
    for (const auto& st : states) total += bytes_of(st);
    return total;
  }
};
}  // namespace

/// 2D or 3D states, one pool used per store (the host's dimension).
struct exact_store::impl {
  int dimension;
  pool_of<dynamic_state> flat;
  pool_of<exact_vector_slot> spatial;
  template <class Run>
  decltype(auto) visit(Run&& run) {
    return dimension == 3 ? run(spatial) : run(flat);
  }
  template <class Run>
  decltype(auto) visit(Run&& run) const {
    return dimension == 3 ? run(spatial) : run(flat);
  }
};

exact_store::exact_store(int dimension) : impl_(std::make_unique<impl>()) {
  if (dimension != 2 && dimension != 3)
    throw std::invalid_argument(fmt::format("exact memory: dimension = {} must be 2 or 3", dimension));
  impl_->dimension = dimension;
}
exact_store::~exact_store() = default;

int exact_store::dimension() const noexcept { return impl_->dimension; }

double exact_store::acquire() {
  if (impl_->dimension == 3) throw std::invalid_argument("exact memory: a 3D state needs its normal (acquire_3d)");
  return impl_->flat.acquire();
}

double exact_store::acquire_3d(const double* normal) {
  if (impl_->dimension != 3) throw std::invalid_argument("exact memory: acquire_3d on a 2D store");
  const double h = impl_->spatial.acquire();
  set_first_frame(impl_->spatial[h], normal);
  return h;
}

void exact_store::release(double handle) {
  impl_->visit([&](auto& pool) { pool.release(handle); });
}
double exact_store::clone(double handle) {
  return impl_->visit([&](auto& pool) { return pool.clone(handle); });
}
std::size_t exact_store::packed_doubles(double handle) const {
  return impl_->visit([&](const auto& pool) { return packed_of(pool[handle]); });
}
std::size_t exact_store::packed_size(const double* packed) const {
  const std::size_t bands = bands_in(packed);
  return impl_->dimension == 3 ? packed_3d(bands) : packed_2d(bands);
}
std::size_t exact_store::pack(double handle, double* out) const {
  return impl_->visit([&](const auto& pool) { return pack_state(pool[handle], out); });
}
double exact_store::unpack(const double* in, std::size_t* used) {
  return impl_->visit([&](auto& pool) { return pool.unpack(in, used); });
}
void exact_store::begin_sweep() {
  impl_->visit([](auto& pool) { pool.claimed.assign(pool.states.size(), 0); });
}
bool exact_store::claim(double handle) {
  return impl_->visit([&](auto& pool) { return pool.claim(handle); });
}
void exact_store::end_sweep() {
  impl_->visit([](auto& pool) { pool.end_sweep(); });
}
std::size_t exact_store::states() const noexcept {
  return impl_->visit([](const auto& pool) { return pool.states.size(); });
}
std::size_t exact_store::bytes() const noexcept {
  return impl_->visit([](const auto& pool) { return pool.bytes(); });
}

namespace {
/// The state a step moves: the contact's own, or (scratch) a copy of it.
template <class State>
State& stepped(pool_of<State>& pool, double handle, bool scratch) {
  State& st = pool[handle];
  return scratch ? (pool.scratch = st) : st;
}
}  // namespace

contact_force step_exact(const contact_material& m, double relative_radius, exact_store& store, double handle,
                         double zeta, double xi_increment, bool scratch) {
  if (store.dimension() != 2) throw std::invalid_argument("exact memory: a 2D step on a 3D store");
  dynamic_state& st = stepped(store.pool().flat, handle, scratch);
  return with_engine(m, relative_radius, [&](const auto& law) { return step_state(law, st, zeta, xi_increment); });
}

contact_report report_exact(const contact_material& m, double relative_radius, const exact_store& store,
                            double handle) {
  if (store.dimension() != 2) throw std::invalid_argument("exact memory: a 2D report on a 3D store");
  const dynamic_state& st = store.pool().flat[handle];
  return with_engine(m, relative_radius, [&](const auto& law) { return report_state(law, st); });
}

contact_force_3d step_exact_3d(const contact_material& m, double relative_radius, exact_store& store, double handle,
                               double zeta, const contact_motion& motion, bool scratch) {
  if (store.dimension() != 3) throw std::invalid_argument("exact memory: a 3D step on a 2D store");
  return step_framed(m, relative_radius, stepped(store.pool().spatial, handle, scratch), zeta, motion);
}

contact_report report_exact_3d(const exact_store& store, double handle) {
  if (store.dimension() != 3) throw std::invalid_argument("exact memory: a 3D report on a 2D store");
  return report_framed(store.pool().spatial[handle]);
}

}  // namespace elfric::lammps
