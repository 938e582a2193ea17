// SPDX-License-Identifier: MIT
// The registry's laws as tangential laws: one std::variant of engines, visited once per call (C API, Python).
#pragma once
#include <variant>

#include <elfric/history/tangential_law.hpp>
#include <elfric/models/law_registry.hpp>

namespace elfric {

namespace detail {
/// std::variant<Engine<L>...> for the alternatives L of Variant (the scalar and the vector engines).
template <template <class> class Engine, class Variant>
struct engines_of;
template <template <class> class Engine, class... Law>
struct engines_of<Engine, std::variant<Law...>> {
  using type = std::variant<Engine<Law>...>;
};
}  // namespace detail

/// tangential_law<L> for every alternative L of any_law, in the same order.
using any_engine = detail::engines_of<tangential_law, any_law>::type;

/// The engine of `law` (f, κ and the options validated by tangential_law's constructor).
inline any_engine make_engine(const any_law& law, double friction, double kappa, history_options options = {}) {
  return std::visit([&](const auto& l) -> any_engine { return tangential_law(l, friction, kappa, options); }, law);
}

}  // namespace elfric
