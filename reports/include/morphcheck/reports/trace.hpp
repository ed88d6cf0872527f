#pragma once
// Counterexample traces (model.md §5): the versioned JSON a tool reads and
// the text a person follows. Everything a reader needs is in the file; it
// never needs the model that wrote it.

#include <optional>
#include <string>
#include <vector>

namespace morphcheck::reports {

inline constexpr const char* kTraceFormat = "morphcheck-trace";
inline constexpr int kTraceVersion = 1;

struct TraceMessage {
  std::string kind;       // e.g. "MSG-InRange"
  std::string sender;
  std::string receiver;
  bool delivered = true;  // false: lost
};

struct TraceCell {
  std::string robot;      // node name
  int x = 0;
  int y = 0;
  std::string heading;    // "N", "E", "S" or "W": where the front face points
};

struct TraceStep {
  int index = 0;
  std::string robot;      // organism robots by node name, free robots as f1, f2, ...
  std::string before;
  std::string after;
  std::string event;
  std::vector<TraceMessage> messages;
  std::optional<std::vector<TraceCell>> cells;  // the organism after the step, when it changed
};

struct TraceConfig {
  std::string shape;                 // name as given
  std::string sequence;
  std::vector<std::string> node_names;  // pre-order
  std::string strategy;
  std::string variant;
  std::string mutation;
  int free_robots = 1;
  std::string faults;
  bool socket = true;
  bool jostling = true;
  std::string property;
};

struct Trace {
  TraceConfig config;
  std::vector<TraceCell> initial_cells;
  std::vector<TraceStep> steps;
  std::optional<int> loop_start;     // lassos only
  std::string violation;             // why the last state (or step) violates the property
};

/// Bad trace file: what and where (line and column in the file).
class TraceFormatError : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string trace_to_json(const Trace& trace);
/// Parses a trace written by this or an earlier version; `where` names the
/// source in messages. Throws TraceFormatError.
Trace trace_from_json(const std::string& text, const std::string& where);
/// The trace as numbered steps with grid drawings where the organism changes.
std::string trace_to_text(const Trace& trace);
/// The organism's cells as a small ASCII picture (robots by name, the socket as ##).
std::string draw_cells(const std::vector<TraceCell>& cells, bool socket);

}  // namespace morphcheck::reports
