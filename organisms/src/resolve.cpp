#include "morphcheck/organisms/resolve.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <filesystem>
#include <system_error>

#include "morphcheck/organisms/shape_file.hpp"
#include "morphcheck/organisms/shape_library.hpp"

namespace morphcheck::organisms {

namespace {

bool looks_like_path(std::string_view a) {
  return a.find('/') != std::string_view::npos || a.ends_with(".shape");
}

// Sequences never contain lower-case letters; a word that has them and fails
// to resolve is a mistyped name, not a malformed sequence.
bool looks_like_word(std::string_view a) {
  for (char c : a) if (c >= 'a' && c <= 'z') return true;
  return false;
}

}  // namespace

Shape resolve_shape(std::string_view argument, std::size_t max_robots) {
  if (looks_like_path(argument)) return read_shape_file(std::filesystem::path(argument), max_robots);
  if (auto shape = library_shape(argument)) return *std::move(shape);
  std::error_code ec;
  const std::filesystem::path path(argument);
  if (!argument.empty() && std::filesystem::is_regular_file(path, ec)) return read_shape_file(path, max_robots);
  if (looks_like_word(argument)) {
    throw ShapeNotFound(fmt::format("unknown shape '{}': not a library shape ({}), not a file, not a sequence",
                                    argument, fmt::join(library_names(), ", ")));
  }
  Shape shape;
  shape.tree = parse_sequence(argument, max_robots);
  shape.name = std::string(argument);
  shape.origin = "sequence";
  return shape;
}

}  // namespace morphcheck::organisms
