// SPDX-License-Identifier: MIT
// The registry's laws as two-component tangential laws: one std::variant of engines, visited once per call (C API).
#pragma once
#include <optional>
#include <variant>

#include <elfric/history/vector_tangential_law.hpp>
#include <elfric/models/any_engine.hpp>
#include <elfric/models/law_registry.hpp>

namespace elfric {

/// vector_tangential_law<L> for every alternative L of any_law, in the same order; only those
/// with two_component_law<L> are ever made.
using any_vector_engine = detail::engines_of<vector_tangential_law, any_law>::type;

/// The two-component engine of `law` (f and κ validated by its constructor), or none when
/// two_component_law is false for the law (2D, or no finite approach).
inline std::optional<any_vector_engine> make_vector_engine(const any_law& law, double friction, double kappa,
                                                           bool track_dissipation) {
  return std::visit(
      [&](const auto& l) -> std::optional<any_vector_engine> {
        if constexpr (two_component_law<std::decay_t<decltype(l)>>)
          return vector_tangential_law(l, friction, kappa, track_dissipation);
        else
          return std::nullopt;
      },
      law);
}

}  // namespace elfric
