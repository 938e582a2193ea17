// SPDX-License-Identifier: MIT
// The invariants of a band stack, checked after every step in builds with ELFRIC_CHECKED (docs/hardening.md).
#pragma once
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstdlib>

#include <elfric/history/contact_state.hpp>
#include <elfric/history/tangential_parameters.hpp>
#include <elfric/laws/law_access.hpp>

namespace elfric::detail {

template <NormalLaw Law, class S>
void check_invariants([[maybe_unused]] const tangential_parameters<Law>& p,
                      [[maybe_unused]] const contact_state<S>& st) noexcept {
#if defined(ELFRIC_CHECKED)
  const auto& bands = st.bands;
  const auto fail = [&](const char* what, std::size_t j) {
    std::fprintf(stderr, "elfric: engine invariant violated: %s (band %zu)\n", what, j);
    std::fprintf(stderr, "  lambda = %.17g, top_width = %.17g, top_span = %.17g (law: %.17g), F = %.17g\n", st.lambda,
                 st.top_width, st.top_span, force_drop(p.law, st.lambda, st.top_width), p.law.force(st.lambda));
    for (std::size_t i = 0; i < bands.size(); ++i)  // the whole state, to reproduce the step
      std::fprintf(stderr, "  band %zu: level = %.17g, weight = %.17g, force_span = %.17g\n", i, bands[i].level,
                   bands[i].weight, bands[i].force_span);
    std::abort();
  };
  if (bands.empty() || bands[0].level != 0) fail("the bottom band starts at 0", 0);
  for (std::size_t j = 0; j < bands.size(); ++j) {
    if (!(std::abs(bands[j].weight) <= p.f * (1 + 1e-15))) fail("|w| <= f", j);
    // the top band's width is kept exactly (top_width > 0, below): its level may round to λ
    if (j + 2 < bands.size() && !(bands[j].level < bands[j + 1].level)) fail("band levels increase strictly", j);
    if (j + 1 < bands.size() && !(bands[j].level <= bands[j + 1].level)) fail("band levels increase", j);
    if (!(bands[j].level <= st.lambda)) fail("band levels lie below lambda", j);
  }
  const double drift = std::abs(bands.back().level + st.top_width - st.lambda);
  if (!(st.top_width > 0) || drift > 1e-12 * st.lambda) fail("the top band's width matches its level", bands.size() - 1);
  const double span_drift = std::abs(st.top_span - force_drop(p.law, st.lambda, st.top_width));
  if (span_drift > 1e-12 * p.law.force(st.lambda)) fail("the top band's cached force span", bands.size() - 1);
#endif
}

}  // namespace elfric::detail
