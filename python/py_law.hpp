// SPDX-License-Identifier: MIT
// What the Python module's bindings share: the ndarray type and a law with what it was made from.
#pragma once
#include <map>
#include <optional>
#include <string>

#include <pybind11/numpy.h>

#include <elfric/models/law_registry.hpp>

namespace elfric::python {

using array = pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast>;
using parameters = std::map<std::string, std::string>;

/// A law with what it was made from (for pickling) and its κ when known (bodies or local springs).
struct py_law {
  any_law law;
  std::string name;
  parameters params;
  std::optional<double> effective_modulus, lateral_compliance, kappa;
};

}  // namespace elfric::python
