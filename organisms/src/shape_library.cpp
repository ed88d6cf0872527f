#include "morphcheck/organisms/shape_library.hpp"

#include "morphcheck/organisms/shape_file.hpp"
#include "shape_library_data.hpp"

namespace morphcheck::organisms {

namespace {

constexpr std::string_view kExtension = ".shape";

std::string_view stem(std::string_view file_name) { return file_name.substr(0, file_name.size() - kExtension.size()); }

}  // namespace

std::vector<std::string> library_names() {
  std::vector<std::string> names;
  for (const detail::EmbeddedShape& s : detail::embedded_shapes()) names.emplace_back(stem(s.file_name));
  return names;
}

std::optional<std::string_view> library_text(std::string_view name) {
  for (const detail::EmbeddedShape& s : detail::embedded_shapes()) {
    if (stem(s.file_name) == name) return s.text;
  }
  return std::nullopt;
}

std::optional<Shape> library_shape(std::string_view name) {
  for (const detail::EmbeddedShape& s : detail::embedded_shapes()) {
    if (stem(s.file_name) != name) continue;
    // A broken library file is a build defect that tests catch; parse errors
    // still name the shipped file.
    Shape shape = parse_shape_text(s.text, s.file_name);
    shape.origin = "library";
    return shape;
  }
  return std::nullopt;
}

}  // namespace morphcheck::organisms
