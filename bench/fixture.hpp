// SPDX-License-Identifier: MIT
// The measured loop of a DEM host: many contacts, each on its own path, all stepped once per time step.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <functional>
#include <memory>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include <benchmark/benchmark.h>

#include <elfric/history/step_batch.hpp>

#include "methods.hpp"
#include "paths.hpp"

namespace elfric::bench {

/// What contact_array sums so that the work cannot be elided; other force types (the vector
/// section's) bring their own overload, found by ADL.
inline double checksum(force_pair r) noexcept { return r.fz + r.fx; }

/// Contact c follows lap c mod P of the path set from offset ((c / P)·977) mod L, so that
/// neighbouring contacts are at unrelated points of their paths; the laps are closed, so
/// time wraps round. One benchmark iteration is one time step of every contact: ns per
/// contact-step is the iteration time over the contact count. The state array (contacts ×
/// state size, megabytes for the engine) and the path array (P·L·16 bytes) are not cache-hot.
/// `Sample` is the path point: `sample`, or the vector section's `vector_sample`.
/// With `lockstep` every contact follows the first lap from the same offset instead: every
/// contact takes the same branches as the one before it (the floor of issue 15, measured with
/// few contacts, so that their states stay in L1).
/// Contacts of the floor: 8 exact states of at most ~2 kB (the paths' peak) fit a 32 kB L1.
inline constexpr std::size_t floor_contacts = 8;

/// How the host reaches the method each time step (issue 15, item 2). `per_contact`: contact
/// by contact, reading each one's path point (a plain DEM loop, the main table). A host with
/// kinematics arrays gathers ζ and ξ of every contact first and reads F_z and F_x from arrays
/// after: `gathered` loops over the arrays contact by contact, `batch` makes one
/// history/step_batch.hpp call with its software prefetch (engine methods only).
enum class host_loop { per_contact, gathered, batch };

template <class Method, class Sample = sample>
class contact_array {
 public:
  template <class Paths>
  contact_array(std::shared_ptr<const Method> method, const Paths& paths, std::size_t contacts, bool lockstep = false,
                host_loop loop = host_loop::per_contact, batch_prefetch ahead = {})
      : method_(std::move(method)), mask_(paths.length - 1), loop_(loop), ahead_(ahead) {
    if constexpr (!requires { method_->engine(); }) {  // step_batch needs the engine: never a silent no-op
      if (loop == host_loop::batch) throw std::invalid_argument("contact_array: host_loop::batch needs an engine method");
    }
    const std::size_t p = lockstep ? 1 : paths.variants.size();
    for (std::size_t c = 0; c < contacts; ++c) {
      lap_.push_back(paths.variants[c % p].data());
      offset_.push_back(lockstep ? 0 : ((c / p) * 977) & mask_);
    }
  }
  [[nodiscard]] std::size_t contacts() const noexcept { return lap_.size(); }

  /// One time step of every contact; returns a checksum so the work cannot be elided.
  double step_all() {
    ensure_states();
    double sum = 0;
    if constexpr (std::is_same_v<Sample, sample>) {
      if (loop_ != host_loop::per_contact) return step_arrays();
    }
    for (std::size_t c = 0; c < lap_.size(); ++c) {
      sum += checksum(method_->step(states_[c], lap_[c][(time_ + offset_[c]) & mask_]));
    }
    ++time_;
    return sum;
  }

  /// For valgrind --tool=callgrind --toggle-collect='*contact_array*profile*': `steps` time steps, nothing else.
  [[gnu::noinline]] double profile(std::size_t steps) {
    ensure_states();
    double sum = 0;
    for (std::size_t i = 0; i < steps; ++i) sum += step_all();
    return sum;
  }

  /// Google Benchmark body. The first call builds the states and warms them up (at most a
  /// lap, at most ~50 ms), so that stacks and vectors are in their steady state; later calls continue.
  void run(benchmark::State& st) {
    warm_up();
    for (auto _ : st) benchmark::DoNotOptimize(step_all());
  }
  /// `limit`: the profile passes a whole lap's worth, since under valgrind 50 ms is a few steps
  /// and the dynamic states would still be growing (allocating) in the profiled steps.
  void warm_up(std::chrono::milliseconds limit = std::chrono::milliseconds(50)) {
    if (warm_) return;
    const auto start = std::chrono::steady_clock::now();
    for (std::size_t i = 0; i <= mask_; ++i) {
      benchmark::DoNotOptimize(step_all());
      if (std::chrono::steady_clock::now() - start > limit) break;
    }
    warm_ = true;
  }

 private:
  void ensure_states() {
    if (states_.empty())
      for (std::size_t c = 0; c < lap_.size(); ++c) states_.push_back(method_->make_state());
    if (loop_ != host_loop::per_contact && zeta_.empty()) zeta_.assign(lap_.size(), 0), xi_ = fx_ = fz_ = zeta_;
  }
  /// The host with kinematics arrays: gather, step (a loop, or one step_batch call), read the forces.
  double step_arrays() {
    const std::size_t n = lap_.size();
    for (std::size_t c = 0; c < n; ++c) {
      const sample& p = lap_[c][(time_ + offset_[c]) & mask_];
      zeta_[c] = p.zeta, xi_[c] = p.xi;
    }
    if constexpr (requires { method_->engine(); }) {
      if (loop_ == host_loop::batch) {
        step_batch(method_->engine(), n, strided(states_.data()), strided<const double>(zeta_.data()),
                   strided<const double>(xi_.data()), {strided(fx_.data()), strided(fz_.data())}, ahead_);
      }
    }
    if (loop_ == host_loop::gathered) {
      for (std::size_t c = 0; c < n; ++c) {
        const force_pair r = method_->step(states_[c], sample{zeta_[c], xi_[c]});
        fz_[c] = r.fz, fx_[c] = r.fx;
      }
    }
    double sum = 0;
    for (std::size_t c = 0; c < n; ++c) sum += fz_[c] + fx_[c];
    ++time_;
    return sum;
  }

  std::shared_ptr<const Method> method_;
  std::size_t mask_;
  std::vector<const Sample*> lap_;
  std::vector<std::size_t> offset_;
  std::vector<typename Method::state> states_;
  std::size_t time_ = 0;
  bool warm_ = false;
  host_loop loop_;
  batch_prefetch ahead_;
  std::vector<double> zeta_, xi_, fx_, fz_;  // the host's arrays (not per_contact)
};

/// A `--profile NAME` job (elfric-bench, docs/performance.md): the array warms up for a whole
/// lap, then contact_array::profile runs `steps` time steps, the only code callgrind's
/// --toggle-collect='*contact_array*profile*' counts.
template <class Array>
std::function<void(std::size_t)> profile_job(std::shared_ptr<Array> array) {
  return [array](std::size_t steps) {
    array->warm_up(std::chrono::hours(1));  // the whole lap
    benchmark::DoNotOptimize(array->profile(steps));
  };
}

/// Scaling with path length: one iteration runs every contact through one whole lap from a
/// fresh contact (the separation step at the start clears the memory but keeps vector capacity).
template <class Method>
class lap_runner {
 public:
  lap_runner(std::shared_ptr<const Method> method, const path_set& paths, std::size_t contacts)
      : method_(std::move(method)), paths_(&paths), contacts_(contacts) {}
  [[nodiscard]] std::size_t steps_per_iteration() const noexcept { return contacts_ * paths_->length; }

  void run(benchmark::State& st) {
    if (states_.empty())
      for (std::size_t c = 0; c < contacts_; ++c) states_.push_back(method_->make_state());
    for (auto _ : st) benchmark::DoNotOptimize(lap());
  }
  /// Peak bytes per contact over one lap (untimed).
  std::size_t peak_bytes() const {
    std::size_t peak = 0;
    for (const auto& lap : paths_->variants) {
      auto s = method_->make_state();
      for (const sample& p : lap) {
        method_->step(s, p);
        peak = std::max(peak, Method::bytes(s));
      }
    }
    return peak;
  }

 private:
  double lap() {
    double sum = 0;
    const auto& laps = paths_->variants;
    for (std::size_t c = 0; c < contacts_; ++c) {
      auto& s = states_[c];
      method_->step(s, {0.0, 0.0});
      for (const sample& p : laps[c % laps.size()]) sum += method_->step(s, p).fx;
    }
    return sum;
  }

  std::shared_ptr<const Method> method_;
  const path_set* paths_;
  std::size_t contacts_;
  std::vector<typename Method::state> states_;
};

/// Accuracy on every lap of a path set from a fresh contact, against the exact engine's F_x
/// (`reference[v][i]`): max |F_x − F_x,exact| / (f F_z) over the points in contact, and the peak bytes.
struct accuracy {
  double max_error = 0;
  double max_error_vs_peak = 0;  ///< max |F_x − F_x,exact| / (f·max F_z of the lap): the error a host feels
  std::size_t peak_bytes = 0;
};

struct reference_forces {
  std::vector<std::vector<force_pair>> laps;
};

template <class Method>
reference_forces record(const Method& method, const path_set& paths) {
  reference_forces ref;
  for (const auto& lap : paths.variants) {
    auto s = method.make_state();
    auto& out = ref.laps.emplace_back();
    for (const sample& p : lap) out.push_back(method.step(s, p));
  }
  return ref;
}

template <class Method>
accuracy measure_accuracy(const Method& method, const path_set& paths, const reference_forces& ref, double f) {
  accuracy acc;
  for (std::size_t v = 0; v < paths.variants.size(); ++v) {
    auto s = method.make_state();
    const auto& lap = paths.variants[v];
    double worst = 0, peak_fz = 0;
    for (std::size_t i = 0; i < lap.size(); ++i) {
      const force_pair r = method.step(s, lap[i]);
      const force_pair exact = ref.laps[v][i];
      if (exact.fz > 0) acc.max_error = std::max(acc.max_error, std::abs(r.fx - exact.fx) / (f * exact.fz));
      if (!std::isfinite(r.fx)) acc.max_error = INFINITY;
      worst = std::max(worst, std::abs(r.fx - exact.fx));
      peak_fz = std::max(peak_fz, exact.fz);
      acc.peak_bytes = std::max(acc.peak_bytes, Method::bytes(s));
    }
    acc.max_error_vs_peak = std::max(acc.max_error_vs_peak, worst / (f * peak_fz));
  }
  return acc;
}

}  // namespace elfric::bench
