// SPDX-License-Identifier: MIT
// What the C API's opaque handles hold (elfric.h declares them incomplete); shared by its translation units.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include <elfric/models/any_engine.hpp>
#include <elfric/models/any_vector_engine.hpp>
#include <elfric/models/material.hpp>

struct elfric_pair {
  elfric::contact_pair pair;
};

struct elfric_law {
  elfric::any_law law;
  std::string name;
  std::string description;  ///< canonical text of name, parameters and bodies: the engines' tags start here
};

struct elfric_engine {
  elfric::any_engine engine;
  bool finite_approach;
  std::uint64_t tag;
  /// The two-component engine of the same law, f, κ and tracking; none when two_component_law is false.
  std::optional<elfric::any_vector_engine> vector;
  std::string law_name;    ///< for the vector functions' refusal
  double merge_tolerance;  ///< the vector engine has none: its functions refuse a nonzero one
  elfric::merge_rule full_stack_merge;  ///< nor a merge rule: they refuse force_relative
};
