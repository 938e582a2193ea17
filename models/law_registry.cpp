#include <elfric/models/law_registry.hpp>

#include <fmt/format.h>

#include <elfric/models/parse.hpp>

namespace elfric {

const std::vector<law_info>& law_catalogue() {
  static const std::vector<law_info> catalogue = {
      {"hertz", "paraboloid r^2/(2R) (Hertz 1882)", {{"R", "radius of curvature"}}, true},
      {"power", "axisymmetric profile c*r^n (Sneddon 1965)",
       {{"c", "profile coefficient [length^(1-n)]"}, {"n", "exponent, > 0"}}, true},
      {"cone", "cone r*tan(theta) (Love 1939)",
       {{"theta", "angle between flank and surface [rad], in (0, pi/2)"}}, true},
      {"flat-punch", "flat cylindrical punch (Boussinesq 1885)", {{"a", "punch radius"}}, true},
  };
  return catalogue;
}

const law_info& find_law_info(std::string_view name) {
  for (const auto& info : law_catalogue())
    if (info.name == name) return info;
  throw input_error(fmt::format("--law = '{}' is not a known law (see elfric --help)", name));
}

namespace {

class parameter_reader {
 public:
  parameter_reader(const law_info& info, const std::map<std::string, std::string>& given)
      : info_(info), given_(given) {
    for (const auto& [key, value] : given) {
      bool known = false;
      for (const auto& p : info.parameters) known = known || p.name == key;
      if (!known)
        throw input_error(fmt::format("--param {} = '{}' is not a parameter of law {}", key, value,
                                      info.name));
    }
  }
  [[nodiscard]] double number(std::string_view key) const {
    const auto it = given_.find(std::string(key));
    if (it == given_.end())
      throw input_error(fmt::format("--param {} is missing (law {} needs it)", key, info_.name));
    return parse_number(it->second, fmt::format("--param {}", key));
  }

 private:
  const law_info& info_;
  const std::map<std::string, std::string>& given_;
};

}  // namespace

any_law make_law(std::string_view name, const std::map<std::string, std::string>& parameters,
                 std::optional<double> effective_modulus) {
  const law_info& info = find_law_info(name);
  const parameter_reader read(info, parameters);
  if (info.needs_bodies && !effective_modulus)
    throw input_error(fmt::format("law {} needs the bodies' elastic constants (--body)", name));
  const double e_star = effective_modulus.value_or(0.0);
  if (name == "hertz") return hertz_law(e_star, read.number("R"));
  if (name == "power") return power_law(e_star, read.number("c"), read.number("n"));
  if (name == "cone") return cone_law(e_star, read.number("theta"));
  if (name == "flat-punch") return flat_punch_law(e_star, read.number("a"));
  throw input_error(fmt::format("--law = '{}' is registered but has no factory", name));
}

std::string_view law_name(const any_law& law) {
  return std::visit([](const auto& l) -> std::string_view { return l.name(); }, law);
}

}  // namespace elfric
