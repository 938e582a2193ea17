// SPDX-License-Identifier: MIT
// The C API over the library: handles around any_law / any_engine, exceptions turned into status codes.
// The two-component functions are in elfric_vector_c.cpp.
#include <cmath>
#include <cstdint>
#include <new>
#include <optional>
#include <string>
#include <type_traits>

#include <fmt/format.h>

#include <elfric/laws/errors.hpp>
#include <elfric/laws/law_access.hpp>
#include <elfric/models/any_engine.hpp>
#include <elfric/models/law_registry.hpp>
#include <elfric/models/material.hpp>
#include <elfric/models/parse.hpp>

#include "batch_loop.hpp"
#include "elfric.h"
#include "guarded.hpp"
#include "handles.hpp"
#include "state_block.hpp"

namespace {

using namespace elfric;
using capi::bad_state, capi::guarded, capi::need, capi::need_ptr, capi::unsupported, capi::with_block_capacity;

double finite(const char* owner, const char* name, double v) {
  if (!std::isfinite(v)) throw invalid_parameter(owner, name, v, "finite");
  return v;
}

/// FNV-1a 64 (Fowler, Noll & Vo 1991): the same configuration gives the same tag in every process.
std::uint64_t fnv1a(std::string_view text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

/// elfric_engine_options::full_stack_merge as the library's rule; any other value is refused by name.
merge_rule merge_rule_of(int value) {
  switch (value) {
    case ELFRIC_MERGE_LEAST_BOUND: return merge_rule::least_bound;
    case ELFRIC_MERGE_FORCE_RELATIVE: return merge_rule::force_relative;
    default:
      throw std::invalid_argument(fmt::format(
          "full_stack_merge = {} must be ELFRIC_MERGE_LEAST_BOUND (0) or ELFRIC_MERGE_FORCE_RELATIVE (1)", value));
  }
}

template <class Pair>
int make_pair_handle(elfric_pair** out, Pair make) {
  return guarded([&] {
    elfric_pair*& slot = need(out, "out");
    slot = new elfric_pair{make()};
  });
}

template <class Read>
int law_query(const elfric_law* law, double* out, Read read) {
  return guarded([&] {
    const auto& l = need(law, "law").law;
    double& result = need(out, "out");
    result = std::visit(read, l);
  });
}

/// Visits the engine and the state's fixed_state<N> once: run(engine, state).
template <class Run>
void with_state(const elfric_engine* engine, const void* block, Run&& run) {
  const auto& e = need(engine, "engine");
  const auto header = capi::checked_header(block, e.tag);
  with_block_capacity(header.capacity, [&](auto n) {
    constexpr std::size_t N = decltype(n)::value;
    capi::check_payload_size<fixed_state<N>>(header);
    std::visit([&](const auto& eng) { run(eng, capi::payload<N>(const_cast<void*>(block))); }, e.engine);
  });
}

void require_displacement(const elfric_engine* engine) {
  if (!need(engine, "engine").finite_approach)
    throw unsupported(
        "displacement control: this law has no finite approach (2D law by half-width); use force control or a "
        "reference depth d");
}

template <class Step>
int step_with(const elfric_engine* engine, void* state, elfric_step_result* out, Step step) {
  return guarded([&] {
    with_state(engine, state, [&](const auto& eng, auto& st) {
      const step_result r = step(eng, st);
      if (out) *out = {static_cast<int>(r.regime), r.sliding};
    });
  });
}

template <class Query>
int points_query(const elfric_engine* engine, const void* state, std::size_t n, const double* x, double* y,
                 Query query) {
  return guarded([&] {
    if (n > 0) need(x, "x"), need(y, "q");
    with_state(engine, state, [&](const auto& eng, const auto& st) {
      for (std::size_t i = 0; i < n; ++i) y[i] = query(eng, st, x[i]);
    });
  });
}

}  // namespace

extern "C" {

const char* elfric_last_error(void) { return capi::last_error.c_str(); }
const char* elfric_version(void) { return "0.1.0"; }

int elfric_pair_equal(double E, double nu, elfric_pair** out) {
  return make_pair_handle(out, [&] { return contact_pair::equal(material(E, nu)); });
}
int elfric_pair_dissimilar(double E1, double nu1, double E2, double nu2, elfric_pair** out) {
  return make_pair_handle(out, [&] { return contact_pair::dissimilar(material(E1, nu1), material(E2, nu2)); });
}
int elfric_pair_rigid(double E, double nu, elfric_pair** out) {
  return make_pair_handle(out, [&] { return contact_pair::rigid(material(E, nu)); });
}
void elfric_pair_destroy(elfric_pair* pair) { delete pair; }

int elfric_pair_get(const elfric_pair* pair, elfric_pair_constants* out) {
  return guarded([&] {
    const auto& p = need(pair, "pair").pair;
    need(out, "out") = elfric_pair_constants{p.effective_modulus(), p.effective_shear_modulus(),
                                             p.compliance_ratio(),  p.dundurs_alpha(),
                                             p.dundurs_beta(),      p.plane_strain_lateral_compliance()};
  });
}

int elfric_law_create(const char* name, const char* parameters, const elfric_pair* pair, elfric_law** out) {
  return guarded([&] {
    elfric_law*& slot = need(out, "out");
    const std::string law_name = need_ptr(name, "name");
    const std::string_view text = trim(parameters ? parameters : "");
    const auto params = text.empty() ? std::map<std::string, std::string>{} : parse_key_values(text, "parameters");
    std::optional<double> e_star, lateral;
    if (pair) e_star = pair->pair.effective_modulus(), lateral = pair->pair.plane_strain_lateral_compliance();
    any_law law = make_law(law_name, params, e_star, lateral);
    std::string description = law_name;
    for (const auto& [k, v] : params) description += fmt::format("|{}={}", k, v);
    if (e_star) description += fmt::format("|E*={}|chi={}", *e_star, *lateral);
    slot = new elfric_law{std::move(law), law_name, std::move(description)};
  });
}
void elfric_law_destroy(elfric_law* law) { delete law; }
const char* elfric_law_name(const elfric_law* law) { return law ? law->name.c_str() : nullptr; }
int elfric_law_has_finite_approach(const elfric_law* law) {
  if (!law) return -1;
  return std::visit([](const auto& l) { return std::decay_t<decltype(l)>::has_finite_approach ? 1 : 0; }, law->law);
}

int elfric_law_force(const elfric_law* law, double lambda, double* fz) {
  return law_query(law, fz, [&](const auto& l) { return l.force(finite("law", "lambda", lambda)); });
}
int elfric_law_contact_radius(const elfric_law* law, double lambda, double* a) {
  return law_query(law, a, [&](const auto& l) { return l.contact_radius(finite("law", "lambda", lambda)); });
}
int elfric_law_stiffness(const elfric_law* law, double lambda, double* k) {
  return law_query(law, k, [&](const auto& l) { return l.stiffness(finite("law", "lambda", lambda)); });
}
int elfric_law_pressure(const elfric_law* law, double x, double lambda, double* p) {
  return law_query(law, p, [&](const auto& l) {
    return l.pressure(finite("law", "x", x), finite("law", "lambda", lambda));
  });
}
int elfric_law_approach(const elfric_law* law, double fz, double* lambda) {
  return law_query(law, lambda, [&](const auto& l) {
    return approach(l, detail::require_nonnegative("law", "Fz", fz));
  });
}
int elfric_law_force_difference(const elfric_law* law, double lambda1, double lambda0, double* difference) {
  return law_query(law, difference, [&](const auto& l) {
    return force_difference(l, finite("law", "lambda1", lambda1), finite("law", "lambda0", lambda0));
  });
}

void elfric_engine_options_default(elfric_engine_options* options) {
  if (options) *options = {0.0, 1, ELFRIC_MERGE_LEAST_BOUND};
}

int elfric_engine_create(const elfric_law* law, double f, double kappa, const elfric_engine_options* options,
                         elfric_engine** out) {
  return guarded([&] {
    elfric_engine*& slot = need(out, "out");
    const auto& l = need(law, "law");
    elfric_engine_options o;
    elfric_engine_options_default(&o);
    if (options) o = *options;
    const merge_rule rule = merge_rule_of(o.full_stack_merge);
    any_engine engine =
        make_engine(l.law, f, kappa, history_options{o.merge_tolerance, o.track_dissipation != 0, rule});
    // The rule joins the tag only when it is not the default, so blocks written before it existed stay valid.
    const std::string config =
        fmt::format("{}|f={}|kappa={}|delta={}|track={}{}", l.description, f, kappa, o.merge_tolerance,
                    o.track_dissipation != 0, rule == merge_rule::force_relative ? "|merge=force_relative" : "");
    // The two-component form is made here, once, so that the handle stays immutable (shared by threads).
    std::optional<any_vector_engine> vector = make_vector_engine(l.law, f, kappa, o.track_dissipation != 0);
    slot = new elfric_engine{std::move(engine), elfric_law_has_finite_approach(law) == 1, fnv1a(config),
                             std::move(vector), l.name, o.merge_tolerance, rule};
  });
}
void elfric_engine_destroy(elfric_engine* engine) { delete engine; }

size_t elfric_state_size(const elfric_engine* engine, int capacity) {
  std::size_t size = 0;
  guarded([&] {
    need(engine, "engine");
    size = with_block_capacity(capacity, [](auto n) { return capi::block_size<n()>; });
  });
  return size;
}

int elfric_state_init(const elfric_engine* engine, int capacity, void* state, size_t size) {
  return guarded([&] {
    const auto& e = need(engine, "engine");
    with_block_capacity(capacity, [&](auto n) { capi::init_block<capi::scalar_block, n()>(state, size, e.tag); });
  });
}

int elfric_state_check(const elfric_engine* engine, const void* state) {
  return guarded([&] { with_state(engine, state, [](const auto&, const auto&) {}); });
}

int elfric_step(const elfric_engine* engine, void* state, double zeta, double xi, elfric_step_result* out) {
  return step_with(engine, state, out, [&](const auto& eng, auto& st) {
    require_displacement(engine);
    capi::require_step_inputs(zeta, xi);
    if constexpr (std::decay_t<decltype(eng.law())>::has_finite_approach) return eng.step(st, zeta, xi);
    return step_result{};
  });
}
int elfric_step_normal(const elfric_engine* engine, void* state, double zeta, elfric_step_result* out) {
  return step_with(engine, state, out, [&](const auto& eng, auto& st) {
    require_displacement(engine);
    finite("step", "zeta", zeta);
    if constexpr (std::decay_t<decltype(eng.law())>::has_finite_approach) return eng.step_normal(st, zeta);
    return step_result{};
  });
}
int elfric_step_tangential(const elfric_engine* engine, void* state, double xi, elfric_step_result* out) {
  return step_with(engine, state, out, [&](const auto& eng, auto& st) {
    require_displacement(engine);
    finite("step", "xi", xi);
    if constexpr (std::decay_t<decltype(eng.law())>::has_finite_approach) return eng.step_tangential(st, xi);
    return step_result{};
  });
}
int elfric_step_force(const elfric_engine* engine, void* state, double fz, double fx, elfric_step_result* out) {
  return step_with(engine, state, out, [&](const auto& eng, auto& st) { return eng.step_force(st, fz, fx); });
}

int elfric_contact_get(const elfric_engine* engine, const void* state, elfric_contact* out) {
  return guarded([&] {
    elfric_contact& c = need(out, "out");
    with_state(engine, state, [&](const auto& eng, const auto& st) {
      const slip_zone z = eng.slip(st);
      const tangent_stiffness k = eng.stiffness(st);
      c = {st.lambda,      st.xi,          eng.normal_force(st), st.tangential_force,
           st.dissipation, st.error_bound, z.stick_level,        z.stick_radius,
           z.contact_radius, z.direction,  static_cast<int>(st.bands.size()),
           k.dfx_dxi_forward, k.dfx_dxi_backward, k.dfx_dzeta_loading, k.dfx_dzeta_unloading};
    });
  });
}

int elfric_traction(const elfric_engine* engine, const void* state, size_t n, const double* x, double* q) {
  return points_query(engine, state, n, x, q,
                      [](const auto& eng, const auto& st, double xi) { return eng.traction(st, xi); });
}
int elfric_pressure(const elfric_engine* engine, const void* state, size_t n, const double* x, double* p) {
  return points_query(engine, state, n, x, p,
                      [](const auto& eng, const auto& st, double xi) { return eng.pressure(st, xi); });
}

int elfric_step_batch(const elfric_engine* engine, int control, size_t n, void* states, size_t state_stride,
                      const double* u, size_t u_stride, const double* v, size_t v_stride, double* fx,
                      size_t fx_stride, size_t* done) {
  std::size_t stepped = 0;
  const int status = guarded([&] {
    const auto& e = need(engine, "engine");
    if (control != ELFRIC_DISPLACEMENT && control != ELFRIC_FORCE)
      throw std::invalid_argument(fmt::format("control = {} must be ELFRIC_DISPLACEMENT (0) or ELFRIC_FORCE (1)", control));
    if (control == ELFRIC_DISPLACEMENT) require_displacement(engine);
    if (n == 0) return;
    need_ptr(states, "states"), need_ptr(u, "u"), need_ptr(v, "v");
    const auto first = capi::checked_header(states, e.tag);
    with_block_capacity(first.capacity, [&](auto cap) {
      constexpr std::size_t N = decltype(cap)::value;
      std::visit(
          [&](const auto& eng) {
            const capi::batch_arrays arrays{static_cast<unsigned char*>(states),
                                            state_stride ? state_stride : capi::block_size<N>,
                                            {u, u_stride}, {v, v_stride}, {fx, fx_stride}};
            capi::step_batch_loop<N>(eng, static_cast<elfric_control>(control), n, arrays, e.tag, stepped);
          },
          e.engine);
    });
  });
  if (done) *done = stepped;
  return status;
}

}  // extern "C"
