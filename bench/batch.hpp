// SPDX-License-Identifier: MIT
// Batch throughput: 10^6 contacts in structure-of-arrays form, the law evaluated in batches, on 1 and 2 std::threads.
#pragma once
#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstddef>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <elfric/history/step_batch.hpp>
#include <elfric/history/tangential_law.hpp>
#include <elfric/laws/hertz.hpp>

#include "competitors.hpp"
#include "paths.hpp"

namespace elfric::bench {

struct batch_result {
  std::string method;
  std::size_t contacts;
  std::size_t steps;
  double ns_per_step_1;  ///< wall ns per contact-step, one thread
  double ns_per_step_2;  ///< wall ns per contact-step, two threads
  double bytes_per_contact;
};

/// The host's arrays: inputs ζ, ξ and outputs F_z, F_x, one array each; contact i follows
/// a lap of kind i mod 3 (walk, impact, fretting). Per chunk of 512 contacts the kinematics
/// are gathered, F_z is evaluated for the whole chunk (a loop the compiler can vectorise),
/// then the tangential law runs over the chunk.
class batch_arrays {
 public:
  batch_arrays(const std::vector<const path_set*>& kinds, std::size_t contacts)
      : zeta_(contacts), xi_(contacts), fz_(contacts), fx_(contacts), mask_(kinds.front()->length - 1) {
    for (std::size_t i = 0; i < contacts; ++i) {
      const path_set& ps = *kinds[i % kinds.size()];
      lap_.push_back(ps.variants[(i / kinds.size()) % ps.variants.size()].data());
      offset_.push_back(static_cast<std::uint32_t>((i * 2654435761u) & mask_));
    }
  }
  [[nodiscard]] std::size_t size() const noexcept { return zeta_.size(); }

  /// One time step of contacts [lo, hi): `kernel(j0, j1)` does the tangential law on a chunk.
  template <class Kernel>
  void step(const hertz_law& law, std::size_t time, std::size_t lo, std::size_t hi, Kernel&& kernel) {
    constexpr std::size_t chunk = 512;
    for (std::size_t j0 = lo; j0 < hi; j0 += chunk) {
      const std::size_t j1 = std::min(hi, j0 + chunk);
      for (std::size_t j = j0; j < j1; ++j) {
        const sample p = lap_[j][(time + offset_[j]) & mask_];
        zeta_[j] = p.zeta;
        xi_[j] = p.xi;
      }
      for (std::size_t j = j0; j < j1; ++j) fz_[j] = law.force(zeta_[j]);
      kernel(j0, j1);
    }
  }
  std::vector<double> zeta_, xi_, fz_, fx_;

 private:
  std::size_t mask_;
  std::vector<const sample*> lap_;
  std::vector<std::uint32_t> offset_;
};

/// Runs `steps` time steps over all contacts split between `threads` std::threads; wall seconds.
template <class Kernel>
double run_batch(batch_arrays& arrays, const hertz_law& law, std::size_t& time, std::size_t steps,
                 unsigned threads, Kernel& kernel) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t n = arrays.size();
  std::vector<std::thread> pool;
  for (unsigned t = 0; t < threads; ++t) {
    const std::size_t lo = n * t / threads, hi = n * (t + 1) / threads;
    pool.emplace_back([&, lo, hi, t0 = time] {
      for (std::size_t s = 0; s < steps; ++s) arrays.step(law, t0 + s, lo, hi, kernel);
    });
  }
  for (auto& th : pool) th.join();
  time += steps;
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Warm-up (2 threads), then the same number of steps on 1 and on 2 threads.
template <class Kernel>
batch_result measure_batch(const std::string& method, batch_arrays& arrays, const hertz_law& law,
                           std::size_t warmup, std::size_t steps, double bytes, Kernel kernel) {
  std::size_t time = 0;
  run_batch(arrays, law, time, warmup, 2, kernel);
  const double t1 = run_batch(arrays, law, time, steps, 1, kernel);
  const double t2 = run_batch(arrays, law, time, steps, 2, kernel);
  const double per = 1e9 / static_cast<double>(arrays.size() * steps);
  return {method, arrays.size(), steps, t1 * per, t2 * per, bytes};
}

/// The engine on an array of fixed_state<N> (one allocation for all contacts, freed on return):
/// a plain loop over each chunk, or with `ahead`, one history/step_batch.hpp call per chunk.
template <std::size_t N>
batch_result engine_batch(batch_arrays& arrays, const tangential_law<hertz_law>& engine, std::size_t warmup,
                          std::size_t steps, std::optional<batch_prefetch> ahead = std::nullopt) {
  std::vector<fixed_state<N>> states(arrays.size());
  const std::string name = ahead ? fmt::format("capacity-{} step_batch {},{}", N, ahead->state_distance, ahead->band_distance)
                                 : fmt::format("capacity-{}", N);
  return measure_batch(name, arrays, engine.law(), warmup, steps, sizeof(fixed_state<N>),
                       [&](std::size_t j0, std::size_t j1) {
                         if (ahead) {
                           step_batch(engine, j1 - j0, strided(&states[j0]), strided<const double>(&arrays.zeta_[j0]),
                                      strided<const double>(&arrays.xi_[j0]), {strided(&arrays.fx_[j0])}, *ahead);
                           return;
                         }
                         for (std::size_t j = j0; j < j1; ++j) {
                           engine.step(states[j], arrays.zeta_[j], arrays.xi_[j]);
                           arrays.fx_[j] = states[j].tangential_force;
                         }
                       });
}

inline std::vector<batch_result> batch_throughput(const std::vector<const path_set*>& kinds, std::size_t contacts,
                                                  std::size_t warmup, std::size_t steps,
                                                  const tangential_law<hertz_law>& engine, const dem_shortcut& dem,
                                                  batch_prefetch ahead) {
  std::vector<batch_result> out;
  const hertz_law& law = engine.law();
  batch_arrays arrays(kinds, contacts);
  double sink = 0;
  out.push_back(measure_batch("hertz-force", arrays, law, warmup, steps, 0, [&](std::size_t j0, std::size_t j1) {
    for (std::size_t j = j0; j < j1; ++j) arrays.fx_[j] = 0;
  }));
  {
    std::vector<double> xi_prev(contacts, 0.0), a_prev(contacts, 0.0), force(contacts, 0.0);
    out.push_back(measure_batch("dem-shortcut", arrays, law, warmup, steps, 3 * sizeof(double),
                                [&](std::size_t j0, std::size_t j1) {
                                  for (std::size_t j = j0; j < j1; ++j) {
                                    dem_shortcut::state s{xi_prev[j], a_prev[j], force[j]};
                                    arrays.fx_[j] = dem.step(s, {arrays.zeta_[j], arrays.xi_[j]}).fx;
                                    xi_prev[j] = s.xi_prev, a_prev[j] = s.a_prev, force[j] = s.force;
                                  }
                                }));
  }
  out.push_back(engine_batch<4>(arrays, engine, warmup, steps));
  out.push_back(engine_batch<16>(arrays, engine, warmup, steps));
  out.push_back(engine_batch<16>(arrays, engine, warmup, steps, ahead));
  for (double v : arrays.fx_) sink += v;
  benchmark::DoNotOptimize(sink);
  return out;
}

}  // namespace elfric::bench
