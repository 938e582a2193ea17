// SPDX-License-Identifier: MIT
// Every benchmarked method behind one shape: make_state(), step(state, sample) -> {F_z, F_x}, bytes(state).
#pragma once
#include <cstddef>
#include <string>
#include <type_traits>
#include <utility>

#include <elfric/history/spring_bed.hpp>
#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

#include "competitors.hpp"

namespace elfric::bench {

/// The history engine with fixed or dynamic storage; F_z from the law, as a DEM host needs both.
template <class Storage>
class engine_method {
 public:
  using state = contact_state<Storage>;
  engine_method(const hertz_law& law, double f, double kappa, history_options options)
      : engine_(law, f, kappa, options) {}
  [[nodiscard]] state make_state() const { return {}; }
  force_pair step(state& s, sample p) const noexcept {
    engine_.step(s, p.zeta, p.xi);
    return {engine_.normal_force(s), s.tangential_force};
  }
  /// The engine itself, for history/step_batch.hpp (fixture.hpp's host_loop::batch).
  [[nodiscard]] const tangential_law<hertz_law>& engine() const noexcept { return engine_; }
  /// Fixed storage: the whole struct. Dynamic: the struct plus the bands in use now.
  [[nodiscard]] static std::size_t bytes(const state& s) noexcept {
    return sizeof(state) + (is_dynamic ? s.bands.size() * sizeof(band) : 0);
  }

 private:
  static constexpr bool is_dynamic = std::is_same_v<Storage, dynamic_bands>;
  tangential_law<hertz_law> engine_;
};

/// The brute-force reference of docs/theory.md, as a per-contact object (it always tracks dissipation).
class spring_bed_method {
 public:
  using state = spring_bed;
  spring_bed_method(const hertz_law& law, double f, double kappa, double max_level, std::size_t springs)
      : law_(law), f_(f), kappa_(kappa), max_level_(max_level), springs_(springs) {}
  [[nodiscard]] state make_state() const { return spring_bed(law_, f_, kappa_, max_level_, springs_); }
  force_pair step(state& s, sample p) const {
    s.step(p.zeta, p.xi);
    return {law_.force(p.zeta), s.tangential_force()};
  }
  [[nodiscard]] static std::size_t bytes(const state& s) noexcept { return sizeof(state) + s.bytes(); }

 private:
  hertz_law law_;
  double f_, kappa_, max_level_;
  std::size_t springs_;
};

/// A competitor with a plain-struct state (dem_shortcut, monotone_table).
template <class Model>
class competitor_method {
 public:
  using state = typename Model::state;
  explicit competitor_method(Model model) : model_(std::move(model)) {}
  [[nodiscard]] state make_state() const { return {}; }
  force_pair step(state& s, sample p) const noexcept { return model_.step(s, p); }
  [[nodiscard]] static std::size_t bytes(const state&) noexcept { return sizeof(state); }

 private:
  Model model_;
};

/// The floor: the bare Hertz force, no tangential law, no per-contact memory.
class hertz_force_method {
 public:
  struct state {};
  explicit hertz_force_method(const hertz_law& law) : law_(law) {}
  [[nodiscard]] state make_state() const { return {}; }
  force_pair step(state&, sample p) const noexcept { return {law_.force(p.zeta), 0.0}; }
  [[nodiscard]] static std::size_t bytes(const state&) noexcept { return 0; }

 private:
  hertz_law law_;
};

}  // namespace elfric::bench
