// SPDX-License-Identifier: MIT
// How elfric-bench writes a number into its JSON: non-finite as null, so that validation fails on it.
#pragma once
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>

namespace elfric::bench {

constexpr double nan = std::numeric_limits<double>::quiet_NaN();

/// JSON has no NaN or infinity: a non-finite number is written as null (and fails validation).
inline std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.6g}", v) : "null"; }

}  // namespace elfric::bench
