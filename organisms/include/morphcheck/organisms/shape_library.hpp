#pragma once
// The shapes that ship with morphcheck (organisms/shapes/*.shape), compiled
// into the library so an installed binary needs no source tree.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "morphcheck/organisms/shape.hpp"

namespace morphcheck::organisms {

/// Names of the library's shapes, sorted (a shape's name is its file stem).
std::vector<std::string> library_names();

/// The library shape of that name (origin "library"), or nullopt.
std::optional<Shape> library_shape(std::string_view name);

/// The shape file text of a library shape, as shipped, or nullopt.
std::optional<std::string_view> library_text(std::string_view name);

}  // namespace morphcheck::organisms
