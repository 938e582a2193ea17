// SPDX-License-Identifier: MIT
// elfric error type: bad input names the parameter and the value (checked once, at construction).
#pragma once
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>

#include <fmt/format.h>

namespace elfric {

/// Thrown for a parameter outside its domain; what() reads
/// "hertz: radius = -1, but must be > 0".
class invalid_parameter : public std::invalid_argument {
 public:
  invalid_parameter(std::string_view owner, std::string_view parameter, double value,
                    std::string_view requirement)
      : std::invalid_argument(fmt::format("{}: {} = {}, but must be {}", owner, parameter,
                                          value, requirement)),
        parameter_(parameter) {}
  [[nodiscard]] const std::string& parameter() const noexcept { return parameter_; }

 private:
  std::string parameter_;
};

/// A request the model cannot answer (e.g. force control beyond gross slip).
class model_error : public std::domain_error {
 public:
  using std::domain_error::domain_error;
};

namespace detail {
/// Whether every value is finite, in one test: x·0 is ±0 for a finite x and NaN for ±∞ or NaN.
/// A step tests its inputs together and finds which one is bad only when it refuses.
template <class... T>
[[nodiscard]] constexpr bool all_finite(T... values) noexcept {
  return ((values * 0.0) + ... + 0.0) == 0.0;
}
inline double require_positive(std::string_view owner, std::string_view name, double v) {
  if (!(std::isfinite(v) && v > 0)) throw invalid_parameter(owner, name, v, "finite and > 0");
  return v;
}
inline double require_nonnegative(std::string_view owner, std::string_view name, double v) {
  if (!(std::isfinite(v) && v >= 0)) throw invalid_parameter(owner, name, v, "finite and >= 0");
  return v;
}
/// A coefficient that divides displacements (κ, f in ξ/(fκ)): a subnormal one overflows the
/// quotient for ordinary ξ, so it must be a normal double (>= 2.2e-308) or, where allowed, 0.
inline double require_normal_positive(std::string_view owner, std::string_view name, double v) {
  if (!(std::isfinite(v) && v >= std::numeric_limits<double>::min()))
    throw invalid_parameter(owner, name, v, "finite and >= 2.2e-308 (a normal double > 0)");
  return v;
}
inline double require_zero_or_normal(std::string_view owner, std::string_view name, double v) {
  if (!(v == 0 || (std::isfinite(v) && v >= std::numeric_limits<double>::min())))
    throw invalid_parameter(owner, name, v, "0 or finite and >= 2.2e-308 (a normal double)");
  return v;
}
}  // namespace detail
}  // namespace elfric
