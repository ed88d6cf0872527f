#pragma once
// What a SHAPE argument on the command line (or in a config) means. In order:
//   1. it ends in ".shape" or contains a '/': a shape file (it must exist);
//   2. it is a library name (organism1, cross, ...): that library shape;
//   3. it names an existing file: that shape file;
//   4. otherwise: a raw symbol sequence ("" is the seed alone).
// A library name therefore wins over a file of the same name in the current
// directory; write ./name to mean the file. Sequences use only B, L, R and 0,
// and no library name is a valid sequence, so 2 and 4 never compete.

#include <stdexcept>
#include <string>
#include <string_view>

#include "morphcheck/organisms/sequence.hpp"
#include "morphcheck/organisms/shape.hpp"

namespace morphcheck::organisms {

/// The argument is none of the above: a word that is no library name, no
/// file and no sequence. what() lists the library names.
class ShapeNotFound : public std::runtime_error {
 public:
  explicit ShapeNotFound(const std::string& what) : std::runtime_error(what) {}
};

/// Resolves a SHAPE argument. Throws ShapeFileError (bad or missing file),
/// ParseError (bad raw sequence) or ShapeNotFound.
Shape resolve_shape(std::string_view argument, std::size_t max_robots = kMaxRobots);

}  // namespace morphcheck::organisms
