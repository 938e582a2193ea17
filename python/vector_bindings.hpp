// SPDX-License-Identifier: MIT
// The Python module's two-component classes (VectorTangentialLaw, VectorContact): history/vector_tangential_law.hpp.
#pragma once
#include <pybind11/pybind11.h>

namespace elfric::python {

/// Registers VectorTangentialLaw and VectorContact; Law must be registered already.
void add_vector_bindings(pybind11::module_& m);

}  // namespace elfric::python
