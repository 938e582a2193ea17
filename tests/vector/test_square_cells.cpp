// SPDX-License-Identifier: MIT
// An independent check of the radial reference without the symmetry assumption: square cells, vector tractions.
//
// The contact disc is covered by square cells with a uniform traction each; the influence of
// a uniformly loaded rectangle at a point is Love's (1929) closed form for ∫∫ dA/ρ. Nothing
// here assumes that the traction is constant on rings: the cells may take any direction. The
// increment itself is solved by the same projection fixed point (traction_increment.hpp) as
// the reference; what is independent is the geometry, the kernel and the discretisation.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <numbers>

#include <elfric/history/radial_reference.hpp>
#include <elfric/history/traction_increment.hpp>
#include <elfric/laws/hertz.hpp>

using namespace elfric;

namespace {
const hertz_law hertz(1.0, 1.0);
constexpr double f = 0.3, kappa = 0.75, zeta0 = 0.01;
const double delta = f * kappa * zeta0;

/// ∫∫ dx dy / sqrt(x² + y²) over [x1, x2] × [y1, y2] (Love 1929; Johnson 1985, §3.4).
double rectangle_potential(double x1, double x2, double y1, double y2) {
  const auto g = [](double x, double y) {
    double v = 0;
    if (x != 0) v += x * std::asinh(y / std::abs(x));
    if (y != 0) v += y * std::asinh(x / std::abs(y));
    return v;
  };
  return g(x2, y2) - g(x1, y2) - g(x2, y1) + g(x1, y1);
}

class square_cells {
 public:
  explicit square_cells(int per_radius) {
    const double a = hertz.contact_radius(zeta0), side = a / per_radius;
    for (int i = -per_radius; i < per_radius; ++i)
      for (int j = -per_radius; j < per_radius; ++j) {
        const vec2 c{(i + 0.5) * side, (j + 0.5) * side};
        if (norm(c) < a) centre_.push_back(c);
      }
    const std::size_t n = centre_.size();
    const double modulus = hertz.stiffness(zeta0) / (2 * a), scale = kappa / (std::numbers::pi * modulus);
    elements_.area.assign(n, side * side);
    elements_.influence.resize(n * n);
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j) {
        const vec2 d = centre_[j] - centre_[i];
        elements_.influence[i * n + j] =
            scale * rectangle_potential(d.x - side / 2, d.x + side / 2, d.y - side / 2, d.y + side / 2);
      }
    q_.assign(n, {});
    s_.assign(n, {});
    bound_.assign(n, 0.0);
  }
  /// One implicit increment to (ζ, ξ) (the caller sub-steps as the reference does).
  void increment(double zeta, vec2 xi) {
    for (std::size_t i = 0; i < centre_.size(); ++i) bound_[i] = f * hertz.pressure(norm(centre_[i]), zeta);
    solve_traction_increment(elements_, bound_, xi, q_, s_);
  }
  [[nodiscard]] vec2 force() const {
    vec2 sum{};
    for (std::size_t i = 0; i < q_.size(); ++i) sum += elements_.area[i] * q_[i];
    return sum;
  }

 private:
  std::vector<vec2> centre_, q_, s_;
  std::vector<double> bound_;
  traction_elements elements_;
};

/// Drives both solvers along straight pieces at ζ0 in increments of `step` δ; worst |ΔF|/(fF_z).
double compare(const std::vector<vec2>& vertices, int per_radius, double step, double& cm_error) {
  square_cells cells(per_radius);
  radial_reference ref(hertz, f, kappa, zeta0, {80, step});
  cells.increment(zeta0, {});
  ref.step(zeta0, {});
  const double unit = f * hertz.force(zeta0);
  double worst = 0;
  vec2 xi{};
  cm_error = 0;
  for (const vec2& target : vertices) {
    const int n = static_cast<int>(std::ceil(norm(target - xi) / (step * delta)));
    const vec2 from = xi;
    for (int k = 1; k <= n; ++k) cells.increment(zeta0, from + (static_cast<double>(k) / n) * (target - from));
    ref.step(zeta0, target);
    xi = target;
    worst = std::max(worst, norm(cells.force() - ref.tangential_force()) / unit);
    if (xi.y == 0 && from == vec2{}) {  // the first leg is Cattaneo–Mindlin: the cells' own error
      const double exact = f * (hertz.force(zeta0) - hertz.force(zeta0 - xi.x / (f * kappa)));
      cm_error = std::abs(cells.force().x - exact) / unit;
    }
  }
  return worst;
}
}  // namespace

TEST_CASE("Square cells confirm radial reference") {
  // Square cells confirm the radial reference
  // An L-shaped path: 0.6δ along x, then 0.6δ along y (the slip zone turns; tractions rotate).
  double cm_error = 0;
  const double worst = compare({{0.6 * delta, 0}, {0.6 * delta, 0.6 * delta}}, 8, 0.1, cm_error);
  std::printf("square cells (8 per radius) vs radial reference, L path: %.2e of fFz (cells' own CM error %.2e)\n",
              worst, cm_error);
  // The gap is the cells' discretisation error: of the order of their error on Cattaneo–Mindlin.
  CHECK(worst < 3 * cm_error + 2e-3);
}
