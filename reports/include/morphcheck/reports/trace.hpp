#pragma once
// Counterexample traces (docs/checker.md, "Output formats"): the versioned JSON a tool reads and
// the text a person follows. Everything a reader needs is in the file; it
// never needs the model that wrote it (trace_verify.hpp rebuilds the model
// to check that the file is a run of it).

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace morphcheck::reports {

inline constexpr const char* kTraceFormat = "morphcheck-trace";
// 2: configuration.world, steps[].inputs. 3: a competitor's knock-out of a
// robot in Docking is the fault `jostle`; in versions 1 and 2 it came with
// `jostling`, so the reader adds `jostle` to their faults. 4:
// configuration.docking_give_up (the controller's stuck-docking give-up);
// versions 1 to 3 were written by a model without it, so they read as "off".
inline constexpr int kTraceVersion = 4;

struct TraceMessage {
  std::string kind;       // e.g. "MSG-InRange"
  std::string sender;
  std::string receiver;
  bool delivered = true;  // false: lost
  // Optional (version 3, written since the message sequence chart): the
  // face of the organism robot at that end ("back", "left", "right"), empty
  // for a free robot's end, the bus, or a file written before.
  std::string sender_face;
  std::string receiver_face;
};

struct TraceCell {
  std::string robot;      // node name
  int x = 0;
  int y = 0;
  std::string heading;    // "N", "E", "S" or "W": where the front face points
};

/// One event the protocol core handled in a step, for one robot: what a
/// robot facade must be fed to replay the trace (model/robot.hpp).
struct TraceInput {
  std::string robot;                   // as TraceStep::robot names robots
  std::string event;                   // the core's event name, e.g. "heard-in-range"
  std::string face;                    // "back", "left", "right", or "" when no face is concerned
  bool in_position = true;             // heard-docking-ready: a robot holds the docking position
  std::optional<int> count;            // organism-info, single entry: the robot count handed over
  std::optional<std::string> sequence; // organism-info, multiple entries: the sequence handed over
  std::string after;                   // the robot's local state after the event, as the core describes it
};

struct TraceStep {
  int index = 0;
  std::string robot;      // organism robots by node name, free robots as f1, f2, ...
  std::string before;
  std::string after;
  std::string event;
  std::vector<TraceMessage> messages;
  std::optional<std::vector<TraceCell>> cells;  // the organism after the step, when it changed
  std::vector<TraceInput> inputs;    // version 2: the core events of this step, in the order handled
  std::string becomes;               // a free robot that docked in this step: the node it became
  // Optional (version 3, written since the message sequence chart): the
  // fault this step is, when it is only a fault ("stall", "death",
  // "copy-lost", "crosstalk", "dock-fail", "bus-loss", "ir-loss"); empty
  // for a protocol step (a message it loses is in `messages`).
  std::string fault;
};

/// The shape file a trace was made from (optional in version 3): the path
/// as `check` was given it and the SHA-256 of its bytes, so that `trace`
/// can find the file again and know it unchanged (trace_shape_file.hpp).
struct TraceShapeFile {
  std::string path;
  std::string sha256;                // 64 lowercase hex digits
};

struct TraceConfig {
  std::string shape;                 // name as given
  std::optional<TraceShapeFile> shape_file;  // absent: a library shape or a sequence (or a trace before the field)
  std::string sequence;
  std::vector<std::string> node_names;  // pre-order
  std::string strategy;
  std::string variant;
  std::string mutation;
  int free_robots = 1;
  std::string faults;
  bool socket = true;
  bool jostling = true;
  bool stalled_keep_cell = true;     // optional in version 2 (absent: true, the only value before it was written)
  std::string world = "exclusive";   // version 2; a version-1 trace was written in today's "permissive" world
  std::string docking_give_up = "after-delivery";  // version 4; versions 1 to 3: "off"
  std::string property;
};

struct Trace {
  int version = kTraceVersion;       // as read; version 1 steps have no inputs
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
