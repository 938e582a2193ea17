// SPDX-License-Identifier: MIT
// The node bed: the vector spring bed (vector_spring_bed.hpp) compressed to at most M adaptive nodes.
//
// State: nodes (h_k, u_k ∈ R²), 0 = h_0 < h_1 < … < h_{n−1} < ζ, n <= M, and u(ζ) = 0; the
// elongation of the spring at level h is linear in h between nodes. A step is a straight
// segment (ζ0, ξ0) → (ζ1, ξ1) (docs/vector.md, "The node bed"):
// 1. nodes that change nothing are added: at ζ0 with u = 0 (on a rise, the springs entering
//    during the step start there at zero elongation and their end state is linear in h), at a
//    falling ζ1 (u interpolated), and at every slip front of the segment in the material that
//    stays: where |u(h) + Δξ| = fκ(ζ1 − h), a quadratic in h since u is linear there; then
//    `refinement` nodes (default M/4) spread evenly in h over the intervals that slide (new
//    material with |Δξ| > fκΔζ, material leaving contact, material whose end trial is outside
//    its disc), where the springs' directions turn with depth and their work is not linear in h;
// 2. every node is moved by the exact one-spring segment (spring_step). The end gap
//    fκ(ζ1 − h) − |u(h) + Δξ| is concave in h, so between two nodes that stick every spring
//    sticks and the interval stays exact; a sliding interval is the interpolation of its
//    nodes' exact motions: that is the model's approximation;
// 3. nodes at or above ζ1 have left contact;
// 4. while more than M nodes remain, the node k >= 1 with the least K_k |u_k − û_k| is dropped
//    (û_k: the interpolation of its neighbours, K_k its stiffness share below). Dropping it
//    changes u by a hat of height u_k − û_k, so F by exactly K_k (u_k − û_k)/κ, and the
//    stiffness-weighted change of the memory ∫|Δu| dF_z' is the same K_k |u_k − û_k|.
// Force (docs/theory.md, the MDR form): F = Σ_j s_j (u_j − u_{j+1})/κ with the secant slopes
// s_j = (F_z(h_{j+1}) − F_z(h_j))/(h_{j+1} − h_j), equivalently F = Σ_k K_k u_k/κ with
// K_k = s_k − s_{k−1} = ∫ φ_k dF_z' (φ_k the hat of node k, s_{−1} = 0: h_0 = 0 takes the point
// stiffness F_z'(0+)). K_k >= 0 for a convex F_z, and Σ K_k (ζ − h_k) = F_z(ζ), so the spring
// bound |u_k| <= fκ(ζ − h_k) gives |F| <= f F_z. Only F_z at the levels, cached per node.
// Dissipation (the model's, not the reference's): each node's exact segment work W_k (per unit
// tangential stiffness) times its share K_k/κ on the step's nodes (after 1, before 3), the top
// of the step max(ζ0, ζ1) carrying W = 0: (1/κ) ∫ Ŵ dF_z' with Ŵ the interpolation of the W_k,
// as the vector bed weights each spring's work by its cell's stiffness.
#pragma once
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <type_traits>
#include <utility>

#include <elfric/history/vec2.hpp>
#include <elfric/history/vector_spring.hpp>
#include <elfric/laws/errors.hpp>
#include <elfric/laws/normal_law.hpp>

namespace elfric {

/// One node: a spring level (fixed for the node's life), F_z there (cached) and its elongation.
struct bed_node {
  double level;
  double force;
  vec2 elongation;
};

/// The node bed's state: count nodes and, at index count, the top (ζ, F_z(ζ), u = 0).
template <std::size_t M>
struct node_bed_state {
  double zeta = 0, dissipation = 0;
  vec2 xi{}, tangential_force{};
  std::size_t count = 0;
  std::array<bed_node, M + 1> nodes{};
};

namespace detail {

inline double secant(const bed_node& a, const bed_node& b) noexcept { return (b.force - a.force) / (b.level - a.level); }

/// K_k of node k among nodes[0..top], nodes[top] being the top (see the file comment).
inline double stiffness_share(const bed_node* nodes, std::size_t k) noexcept {
  return secant(nodes[k], nodes[k + 1]) - (k > 0 ? secant(nodes[k - 1], nodes[k]) : 0.0);
}

/// u at level h between nodes a and b (a.level <= h <= b.level).
inline vec2 interpolate(const bed_node& a, const bed_node& b, double h) noexcept {
  const double t = (h - a.level) / (b.level - a.level);
  return a.elongation + t * (b.elongation - a.elongation);
}

/// The levels in (a, b), at least `spacing` from both, where the spring ends the segment just on
/// its disc: |u(h) + Δξ|² = (fκ(ζ1 − h))², u linear in h (θ = (h − h_a)/(h_b − h_a)); ascending.
struct front_levels {
  std::array<double, 2> level{};
  int count = 0;
};
inline front_levels slip_fronts(const bed_node& a, const bed_node& b, vec2 dxi, double zeta1, double fk,
                                double spacing) noexcept {
  const double width = b.level - a.level, rho0 = fk * (zeta1 - a.level), rho1 = fk * width;
  const vec2 t0 = a.elongation + dxi, dt = b.elongation - a.elongation;
  const double qa = rho1 * rho1 - dot(dt, dt), qb = -rho0 * rho1 - dot(t0, dt), qc = rho0 * rho0 - dot(t0, t0);
  std::array<double, 2> theta{NAN, NAN};
  if (qa == 0) {
    if (qb != 0) theta[0] = -qc / (2 * qb);
  } else if (const double disc = qb * qb - qa * qc; disc >= 0) {
    const double q = -(qb + std::copysign(std::sqrt(disc), qb));  // no cancellation (Press et al., §5.6)
    theta = {q / qa, q != 0 ? qc / q : NAN};
  }
  if (theta[0] > theta[1]) std::swap(theta[0], theta[1]);
  front_levels out;
  const double margin = spacing / width;
  for (double t : theta)
    if (t > margin && t < 1 - margin) out.level[static_cast<std::size_t>(out.count++)] = a.level + t * width;
  return out;
}

/// K_k |u_k − û_k| of node k between its neighbours a and b: what dropping it changes (file comment).
inline double drop_cost(const bed_node& a, const bed_node& k, const bed_node& b) noexcept {
  const vec2 off = k.elongation - interpolate(a, b, k.level);
  return (secant(k, b) - secant(a, k)) * std::sqrt(dot(off, off));
}

/// Drops the cheapest node of list[1..top) until `capacity` remain below list[top], one at a time
/// (a drop changes only its neighbours' costs); returns capacity.
template <std::size_t N>
std::size_t drop_cheapest(std::array<bed_node, N>& list, std::size_t top, std::size_t capacity) noexcept {
  std::array<std::size_t, N> prev, next;  // the nodes still in, as a doubly linked list
  std::array<double, N> cost;
  for (std::size_t k = 1; k < top; ++k) prev[k] = k - 1, next[k] = k + 1, cost[k] = drop_cost(list[k - 1], list[k], list[k + 1]);
  next[0] = 1, prev[top] = top - 1;
  for (std::size_t n = top; n > capacity; --n) {
    std::size_t best = next[0];
    for (std::size_t k = next[best]; k < top; k = next[k])
      if (cost[k] < cost[best]) best = k;
    const std::size_t lo = prev[best], hi = next[best];
    next[lo] = hi, prev[hi] = lo;
    if (lo > 0) cost[lo] = drop_cost(list[prev[lo]], list[lo], list[hi]);
    if (hi < top) cost[hi] = drop_cost(list[lo], list[hi], list[next[hi]]);
  }
  std::size_t out = 1;
  for (std::size_t k = next[0]; k <= top; k = k == top ? top + 1 : next[k]) list[out++] = list[k];
  return capacity;
}

}  // namespace detail

/// The vector spring bed with its springs compressed to at most M nodes (M >= 2), u linear
/// between them: a model of the two-component problem (docs/vector.md, "The node bed"),
/// allocated once (the state is trivially copyable); a step moves about M + refinement nodes by
/// the exact spring segment and drops as many with O(M) work each. Laws with a finite approach.
template <NormalLaw Law, std::size_t M>
  requires(Law::has_finite_approach && M >= 2)
class vector_node_bed {
 public:
  using state_type = node_bed_state<M>;
  static_assert(std::is_trivially_copyable_v<state_type>);

  vector_node_bed(Law law, double friction, double kappa, std::size_t refinement = std::max<std::size_t>(1, M / 4))
      : law_(std::move(law)),
        f_(detail::require_nonnegative("node bed", "friction coefficient f", friction)),
        kappa_(detail::require_positive("node bed", "kappa", kappa)),
        refinement_(refinement) {
    if (refinement > M) throw invalid_parameter("node bed", "refinement", static_cast<double>(refinement), "<= the capacity M");
  }

  /// The straight segment to (ζ1, ξ1). Throws invalid_parameter for a non-finite ζ1 or ξ1 (or one
  /// infinitely far from ξ), leaving the state alone.
  void step(double zeta1, vec2 xi1) {
    check_input(zeta1, xi1);
    const double dz = zeta1 - s_.zeta;
    const vec2 dxi = xi1 - s_.xi;
    check_distance(dxi, xi1);
    if (dz == 0 && dxi == vec2{}) return;  // nothing moves, nothing slips
    if (s_.zeta > 0 || zeta1 > 0) move_nodes(zeta1, dz, dxi);
    s_.zeta = zeta1;
    s_.xi = xi1;
  }

  [[nodiscard]] vec2 tangential_force() const noexcept { return s_.tangential_force; }
  /// F_z(ζ) of the law (0 when apart).
  [[nodiscard]] double normal_force() const noexcept { return s_.count > 0 ? s_.nodes[s_.count].force : 0.0; }
  [[nodiscard]] double dissipation() const noexcept { return s_.dissipation; }
  [[nodiscard]] double zeta() const noexcept { return s_.zeta; }
  [[nodiscard]] vec2 xi() const noexcept { return s_.xi; }
  [[nodiscard]] std::size_t nodes() const noexcept { return s_.count; }
  [[nodiscard]] const bed_node& node(std::size_t k) const noexcept { return s_.nodes[k]; }
  [[nodiscard]] const state_type& state() const noexcept { return s_; }

 private:
  // Old nodes (with the top) + a cut + 2 fronts per interval + M in sliding intervals + the new
  // top: at most 4M + 6.
  static constexpr std::size_t work_capacity = 4 * M + 6;
  using work_list = std::array<bed_node, work_capacity>;

  static void check_input(double zeta1, vec2 xi1) {
    if (!std::isfinite(zeta1)) throw invalid_parameter("node bed", "zeta", zeta1, "finite");
    if (!std::isfinite(xi1.x)) throw invalid_parameter("node bed", "xi_x", xi1.x, "finite");
    if (!std::isfinite(xi1.y)) throw invalid_parameter("node bed", "xi_y", xi1.y, "finite");
  }
  static void check_distance(vec2 dxi, vec2 xi1) {
    if (!std::isfinite(dxi.x)) throw invalid_parameter("node bed", "xi_x", xi1.x, "finitely far from the current xi");
    if (!std::isfinite(dxi.y)) throw invalid_parameter("node bed", "xi_y", xi1.y, "finitely far from the current xi");
  }

  /// Steps 1–4 of the file comment, from (ζ, ξ) = s_'s to ζ1 = ζ + dz, ξ + dxi.
  void move_nodes(double zeta1, double dz, vec2 dxi) {
    work_list list, scratch;  // not zeroed: every entry used is written first
    std::size_t n = gather(list, zeta1);
    n = refine(list, n, scratch, zeta1, dxi);
    n = subdivide(scratch, n, list, zeta1, dxi);
    std::array<double, work_capacity> work;
    for (std::size_t k = 0; k < n; ++k) {
      const spring_segment seg = spring_step(list[k].level, list[k].elongation, s_.zeta, dz, dxi, f_ * kappa_);
      list[k].elongation = seg.elongation;
      work[k] = seg.work;
    }
    s_.dissipation += step_dissipation(list, n - 1, work);
    // The first node at or above ζ1 is at ζ1 (the rise's top, the cut, or a node already there):
    // it is the new top, u = 0 by definition (spring_step's ζ0 + Δζ may round past ζ1).
    std::size_t kept = 0;
    while (kept < n && list[kept].level < zeta1) ++kept;
    if (kept == 0) {  // apart: no memory
      s_.count = 0;
      s_.tangential_force = {};
      return;
    }
    list[kept].elongation = {};
    if (kept > M) kept = detail::drop_cheapest(list, kept, M);
    s_.count = kept;
    std::copy(list.begin(), list.begin() + static_cast<std::ptrdiff_t>(kept + 1), s_.nodes.begin());
    s_.tangential_force = force_of(s_.nodes.data(), kept);
  }

  /// The step's nodes before refinement, ascending, the last at the step's top max(ζ0, ζ1): the
  /// old nodes with their top (or the first spring, at h = 0, when the bodies were apart), a
  /// node at a falling ζ1 > 0 (u interpolated), the new top (u = 0) on a rise. Returns the count.
  std::size_t gather(work_list& base, double zeta1) const {
    std::size_t n = 0;
    if (!(s_.zeta > 0)) base[n++] = {0, 0, {}};
    for (std::size_t k = 0; s_.zeta > 0 && k <= s_.count; ++k) {
      const bed_node& nd = s_.nodes[k];
      if (k > 0 && zeta1 > 0 && s_.nodes[k - 1].level < zeta1 && zeta1 < nd.level)
        base[n++] = {zeta1, law_.force(zeta1), detail::interpolate(s_.nodes[k - 1], nd, zeta1)};
      base[n++] = nd;
    }
    if (zeta1 > base[n - 1].level) base[n++] = {zeta1, law_.force(zeta1), {}};
    return n;
  }

  /// The least gap between nodes a step makes: the shares K_k of a thinner interval are
  /// differences of secants that rounding dominates, and a node that close moves F by ~1e-9 f F_z.
  double spacing(double zeta1) const noexcept { return 1e-9 * std::max(s_.zeta, zeta1); }

  /// base with its slip fronts inserted (in the intervals below min(ζ0, ζ1)); the new count.
  std::size_t refine(const work_list& base, std::size_t n, work_list& list, double zeta1, vec2 dxi) const {
    const double stays = std::min(s_.zeta, zeta1);
    std::size_t out = 0;
    for (std::size_t k = 0; k < n; ++k) {
      list[out++] = base[k];
      if (k + 1 == n || base[k + 1].level > stays) continue;
      const detail::front_levels fr = detail::slip_fronts(base[k], base[k + 1], dxi, zeta1, f_ * kappa_, spacing(zeta1));
      for (int i = 0; i < fr.count; ++i) {
        const double h = fr.level[static_cast<std::size_t>(i)];
        list[out++] = {h, law_.force(h), detail::interpolate(base[k], base[k + 1], h)};
      }
    }
    return out;
  }

  /// Do the springs between nodes a and b slide during the segment? New material (above ζ0)
  /// slides iff |Δξ| > fκΔζ; material that stays slides wholly or not at all once the fronts are
  /// in (but for a tangency), so its midpoint tells: its end trial is outside its disc; material
  /// leaving contact is pulled in by its shrinking disc.
  bool slides(const bed_node& a, const bed_node& b, vec2 dxi, double zeta1) const noexcept {
    const double fk = f_ * kappa_;
    if (a.level >= s_.zeta) return norm(dxi) > fk * (zeta1 - s_.zeta);
    const double mid = 0.5 * (a.level + b.level);
    return norm(detail::interpolate(a, b, mid) + dxi) > fk * (zeta1 - mid);
  }

  /// M more nodes spread evenly in h over the sliding intervals: there the springs' directions
  /// turn with depth, which only nodes can follow, and their work is not linear in h.
  std::size_t subdivide(const work_list& list, std::size_t n, work_list& out, double zeta1, vec2 dxi) const {
    std::array<bool, work_capacity> sliding;
    double total = 0;
    for (std::size_t k = 0; k + 1 < n; ++k)
      if ((sliding[k] = slides(list[k], list[k + 1], dxi, zeta1))) total += list[k + 1].level - list[k].level;
    const double share = static_cast<double>(refinement_) / total;
    std::size_t m = 0;
    double covered = 0;
    for (std::size_t k = 0; k < n; ++k) {
      out[m++] = list[k];
      if (k + 1 == n || !sliding[k]) continue;
      const double width = list[k + 1].level - list[k].level;
      const auto before = static_cast<std::size_t>(std::round(share * covered));
      covered += width;
      // the interval's part of `refinement`, by cumulative rounding so that the parts add up to it
      const auto pieces = static_cast<double>(static_cast<std::size_t>(std::round(share * covered)) - before + 1);
      if (width / pieces < spacing(zeta1)) continue;  // as thin as a front left out (refine)
      for (double i = 1; i < pieces; ++i) {
        const double h = list[k].level + width * i / pieces;
        out[m++] = {h, law_.force(h), detail::interpolate(list[k], list[k + 1], h)};
      }
    }
    return m;
  }

  /// (1/κ) Σ_k K_k W_k over list[0..top), list[top] the step's top (W = 0 there).
  double step_dissipation(const work_list& list, std::size_t top, const std::array<double, work_capacity>& work) const {
    double sum = 0;
    for (std::size_t k = 0; k < top; ++k)
      if (work[k] != 0) sum += detail::stiffness_share(list.data(), k) * work[k];
    return sum / kappa_;
  }

  /// F = Σ_j s_j (u_j − u_{j+1})/κ over nodes[0..top], u = 0 at nodes[top].
  vec2 force_of(const bed_node* nodes, std::size_t top) const noexcept {
    vec2 sum{};
    for (std::size_t j = 0; j < top; ++j) sum += detail::secant(nodes[j], nodes[j + 1]) * (nodes[j].elongation - nodes[j + 1].elongation);
    return (1 / kappa_) * sum;
  }

  Law law_;
  double f_, kappa_;
  std::size_t refinement_;
  state_type s_{};
};

}  // namespace elfric
