// The runtime registry of normal laws: one closed std::variant, chosen once per contact, visited outside hot loops.
#pragma once
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <elfric/laws/hertz.hpp>
#include <elfric/laws/power_law.hpp>

namespace elfric {

/// Every law the CLI and the tables can name. Adding a law: one alternative here,
/// one entry in law_catalogue() and make_law() (law_registry.cpp).
using any_law = std::variant<hertz_law, power_law, cone_law, flat_punch_law>;

struct law_parameter {
  std::string_view name;
  std::string_view meaning;
};

struct law_info {
  std::string_view name;
  std::string_view summary;
  std::vector<law_parameter> parameters;
  bool needs_bodies;  ///< takes E* from --body; local laws bring their own stiffness
};

/// What the CLI knows of each law, in the order of `elfric --help`.
const std::vector<law_info>& law_catalogue();
const law_info& find_law_info(std::string_view name);  ///< throws input_error for an unknown law

/// A law by name with text parameters ("R" → "0.01"). effective_modulus is E* of the
/// contact pair (required by laws with needs_bodies). Unknown, missing or bad
/// parameters throw (input_error or invalid_parameter) naming the parameter and value.
any_law make_law(std::string_view name, const std::map<std::string, std::string>& parameters,
                 std::optional<double> effective_modulus);

/// The law's name, whatever alternative it holds.
std::string_view law_name(const any_law& law);

}  // namespace elfric
