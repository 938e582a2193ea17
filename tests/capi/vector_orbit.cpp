// SPDX-License-Identifier: MIT
// The C++ reference for examples/fortran/orbit.f90: the same orbit, twist, tilt and batch on the vector engine.
#include <cmath>
#include <cstdio>

#include <elfric/history/vector_frame.hpp>
#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/laws/hertz.hpp>
#include <elfric/models/material.hpp>

namespace {

using namespace elfric;

void print(const fixed_vector_state<16>& st) {
  std::printf("%.17g %.17g %.17g %.17g %.17g\n", st.xi.x, st.xi.y, st.tangential_force.x, st.tangential_force.y,
              st.dissipation);
}

}  // namespace

int main() {
  const double f = 0.3, zeta = 2e-6, r = 0.2e-6, pi = 4 * std::atan(1.0);
  const int per_turn = 32;
  const contact_pair steel = contact_pair::equal(material(210e9, 0.3));
  const vector_tangential_law engine(hertz_law(steel.effective_modulus(), 0.005), f, steel.compliance_ratio());
  fixed_vector_state<16> st;
  engine.step(st, zeta, vec2{});
  std::printf("# xi_x xi_y Fx Fy dissipation\n");
  for (int k = 1; k <= 2 * per_turn; ++k) {
    const double t = 2 * pi * k / per_turn;
    engine.step(st, zeta, vec2{r * (std::cos(t) - 1), r * std::sin(t)});
    print(st);
  }
  twist_memory(st, 0.3);
  print(st);
  const contact_frame lab{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  const double ca = std::cos(0.1), sa = std::sin(0.1), cb = std::cos(0.5), sb = std::sin(0.5);
  const contact_frame tilted{{cb, sb * ca, sb * sa}, {-sb, cb * ca, cb * sa}, {0, -sa, ca}};
  tilt_memory(st, lab, tilted);
  print(st);
  fixed_vector_state<16> a, b;
  engine.step(a, zeta, vec2{r, 0});
  engine.step(b, zeta, vec2{0, r});
  std::printf("batch %.17g %.17g %.17g %.17g\n", a.tangential_force.x, a.tangential_force.y, b.tangential_force.x,
              b.tangential_force.y);
  return 0;
}
