// SPDX-License-Identifier: MIT
// One vector spring along a segment: the closed form against a fine radial-return sub-stepping.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <random>

#include <elfric/history/spring_bed.hpp>
#include <elfric/history/vector_spring.hpp>
#include <elfric/history/vector_spring_bed.hpp>
#include <elfric/laws/hertz.hpp>

using namespace elfric;

namespace {
/// Radial return in n sub-steps: first order, so its gap shrinks like 1/n.
spring_segment substepped(double h, vec2 u, double z0, double dz, vec2 dxi, double fk, int n) {
  double work = 0;
  for (int k = 1; k <= n; ++k) {
    const double z = z0 + dz * k / n;
    const double r = std::max(0.0, fk * (z - h));
    const vec2 trial = u + (1.0 / n) * dxi;
    const double t = norm(trial);
    if (t > r) {
      const vec2 back = t > 0 ? (r / t) * trial : vec2{};
      work += r * (t - r);  // friction force at the end of the sub-step times its slip
      u = back;
    } else {
      u = trial;
    }
  }
  return {u, work};
}
}  // namespace

TEST_CASE("Vector spring against sub-stepping") {
  // Vector spring segment against sub-stepping
  std::mt19937_64 rng(17);
  std::uniform_real_distribution<double> uni(-1, 1);
  const double fk = 0.25;
  double worst_u = 0, worst_w = 0;
  for (int c = 0; c < 120; ++c) {
    const double h = 0.5 * (1 + uni(rng)) * 0.8;
    const double z0 = h + 0.5 * (1 + uni(rng)) * 0.5 - (c % 5 == 0 ? 0.3 : 0.0);
    const double dz = (c % 3 == 0) ? 0.0 : 0.4 * uni(rng);
    const double r0 = std::max(0.0, fk * (z0 - h));
    const double ang = 3.14159 * uni(rng);
    const vec2 u0 = r0 * 0.5 * (1 + uni(rng)) * vec2{std::cos(ang), std::sin(ang)};
    const vec2 dxi{0.2 * uni(rng), 0.2 * uni(rng)};
    const spring_segment exact = spring_step(h, u0, z0, dz, dxi, fk);
    const spring_segment fine = substepped(h, u0, z0, dz, dxi, fk, 200000);
    const double scale = fk * 0.5;
    worst_u = std::max(worst_u, norm(exact.elongation - fine.elongation) / scale);
    worst_w = std::max(worst_w, std::abs(exact.work - fine.work) / (scale * scale));
    CHECK(exact.work >= 0);
    const double bound = std::max(0.0, fk * (z0 + dz - h));
    INFO("bound " << bound << " norm " << norm(exact.elongation) << " case " << c);
    CHECK(norm(exact.elongation) <= bound * (1 + 1e-14));
  }
  std::printf("spring segment vs 2e5 radial-return sub-steps: |u| %.2e, work %.2e\n", worst_u, worst_w);
  CHECK(worst_u < 1e-5);
  CHECK(worst_w < 1e-5);
}

TEST_CASE("Vector spring: retraced segment") {
  // A spring that just reaches its disc at the end of a falling segment (the segment retraces
  // one that loaded it): its exit root is the segment's end up to rounding. A root rounded just
  // beyond the end was once rejected, and the spring slid the whole segment (work 5.6e-2 here,
  // found by the node bed's tests against the scalar engine); it sticks, with no work.
  const spring_segment s = spring_step(0.02825, {0.064199095943010168, 0}, 0.97620812318842776, -0.76318669082313928,
                                       {0.0023186197084936779, 0}, 0.36);
  CHECK(s.work == 0);
  CHECK(s.elongation.x == Approx(0.064199095943010168 + 0.0023186197084936779).epsilon(1e-15));
}
