#pragma once
// The shape file format, version 1 (docs/shape-format.md):
//
//   morphcheck-shape 1
//   # a comment
//   name: organism2
//   sequence: BBBLB00RB00000LB00RB00
//   names: 2 5 6 7 10 11 9 8 3 4 1 0
//   source: where it comes from
//
// Bad input raises ShapeFileError with file, line and column.

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>

#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape.hpp"

namespace morphcheck::organisms {

inline constexpr int kShapeFormatVersion = 1;
inline constexpr std::string_view kShapeFormatMagic = "morphcheck-shape";

/// A shape file that cannot be read. what() is "file:line:column: error:
/// message", the form editors and compilers use.
class ShapeFileError : public std::runtime_error {
 public:
  ShapeFileError(std::string file, std::size_t line, std::size_t column, std::string message);
  const std::string& file() const { return file_; }
  std::size_t line() const { return line_; }      // 1-based; 0 when the file could not be opened
  std::size_t column() const { return column_; }  // 1-based
  const std::string& message() const { return message_; }  // without the position prefix

 private:
  std::string file_;
  std::size_t line_;
  std::size_t column_;
  std::string message_;
};

/// Parses the text of a shape file; `file` is only used in error messages
/// and as the shape's origin.
Shape parse_shape_text(std::string_view text, std::string_view file, std::size_t max_robots = kMaxRobots);

/// Reads and parses a file; an unreadable file is a ShapeFileError at line 0.
Shape read_shape_file(const std::filesystem::path& path, std::size_t max_robots = kMaxRobots);

/// Writes a shape in the current format version (names only when set).
std::string format_shape_text(const Shape& shape);

}  // namespace morphcheck::organisms
