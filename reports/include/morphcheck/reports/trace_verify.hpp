#pragma once
// Checks that a trace file is evidence (issue 10, item 5): the model the
// trace names is rebuilt from its configuration, and the steps must be a run
// of it from its initial state (each step one of the successors of the
// state the previous step left, written exactly as the checker writes it),
// ending in a state or a step that violates the property the trace names.

#include <cstddef>
#include <cstdint>
#include <string>

#include "morphcheck/organisms/shape.hpp"
#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports {

/// A trace that reads well but is not a run of its model, or does not end
/// in a violation of its property. A TraceFormatError, so that whoever
/// reads traces treats both as bad input; the message names the file, the
/// JSON path (e.g. "/steps/3") and what differs.
class TraceMismatchError : public TraceFormatError {
  using TraceFormatError::TraceFormatError;
};

struct TraceVerifyLimits {
  /// always-assemblable: states explored from the last state to show that
  /// the finished shape is unreachable from it.
  std::uint64_t max_states = 2'000'000;
  /// Candidate runs followed at once, where successors of one state are
  /// written alike (robots in the same local state are interchangeable).
  std::size_t max_runs = 1024;
};

struct TraceVerification {
  /// false: every step is a transition, but a limit stopped the check of the
  /// end (nothing was found wrong, nothing was proved).
  bool complete = true;
  std::string summary;   // one line, "verified: ..." or "unverified: limit: ..."
};

/// Throws TraceMismatchError (or TraceFormatError for a configuration the
/// model refuses); `where` names the file in messages. `shape_file`: the
/// shape file the trace was made from (trace_shape_file.hpp), whose
/// sequence and robot names the trace's must be.
TraceVerification verify_trace(const Trace& trace, const std::string& where, const TraceVerifyLimits& limits = {},
                               const organisms::Shape* shape_file = nullptr);

}  // namespace morphcheck::reports
