#pragma once
// Internal: the shape files compiled into the library (the definition is
// generated at build time by cmake/embed_shapes.cmake).

#include <span>
#include <string_view>

namespace morphcheck::organisms::detail {

struct EmbeddedShape {
  std::string_view file_name;         // e.g. "organism2.shape"
  std::string_view text;              // the file's bytes
};

/// Sorted by file name.
std::span<const EmbeddedShape> embedded_shapes();

}  // namespace morphcheck::organisms::detail
