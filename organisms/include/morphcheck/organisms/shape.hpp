#pragma once
// A named shape: a tree with optional node names and a note on where it
// comes from. What the shape file, the library and the resolver hand out.

#include <string>

#include "morphcheck/organisms/tree.hpp"

namespace morphcheck::organisms {

struct Shape {
  std::string name;                   // library/file name; for a raw sequence, the sequence itself
  Tree tree;                          // node names set when the source gives them
  std::string source;                 // provenance, free text; may be empty
  std::string origin;                 // where it was read: "library", a file path, or "sequence"
  std::string digest;                 // a shape file's: the SHA-256 of its bytes (content_digest.hpp); else empty
};

}  // namespace morphcheck::organisms
