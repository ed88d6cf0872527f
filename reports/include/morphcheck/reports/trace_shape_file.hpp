#pragma once
// The shape file behind a trace. A trace made from a shape file names its
// robots as the file does, and the names are no part of the model: to
// check them, `trace` needs the file. So the trace records the file's path
// and the SHA-256 of its bytes (TraceShapeFile), and `trace` looks for the
// file again: found with that digest, the trace's sequence and robot names
// must be the file's (verify_trace refuses them otherwise); not found, or
// changed since, `trace` says plainly that the names are not verified.

#include <optional>
#include <string>

#include "morphcheck/organisms/shape.hpp"
#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

/// Records in `trace` the shape file `shape` was read from; nothing for a
/// library shape or a sequence.
void record_shape_file(Trace& trace, const organisms::Shape& shape);

struct ShapeFileLookup {
  /// The file the trace was made from, found unchanged (or given, for a
  /// trace that records none): the names to verify against.
  std::optional<organisms::Shape> shape;
  /// One line for the reader ("robot names: ..."); empty when the names
  /// need no file (a library shape or a sequence: verify_trace checks them).
  std::string note;
};

/// Looks for the trace's shape file: `given` (`trace --shape-file`) when
/// not empty, else the recorded path as it is, else that path beside the
/// trace file. A file that is missing, unreadable or of another digest
/// gives a note, never an exception.
ShapeFileLookup find_shape_file(const Trace& trace, const std::string& trace_path, const std::string& given);

}  // namespace morphcheck::reports
