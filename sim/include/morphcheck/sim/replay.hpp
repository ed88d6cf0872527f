#pragma once
// Replaying an abstract counterexample with the real controller in Box2D
// (issue 9): could this happen to real robots? The scenario is the trace in
// sim terms (the cli converts a parsed `morphcheck-trace`; sim does not read
// trace files, reports/ sits above it). The replay places the trace's
// robots, drops the messages the trace loses, holds free robots back until
// the steps the trace puts before theirs have happened, watches the
// property, and says either when the property failed or at which step the
// physics went another way, and which world rule (docs/model-semantics.md) that
// divergence points at.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "morphcheck/model/docking_give_up.hpp"
#include "morphcheck/model/face_timers.hpp"
#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/messages.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/organisms/tree.hpp"
#include "morphcheck/sim/ids.hpp"
#include "morphcheck/sim/sim_def.hpp"

namespace morphcheck::sim {

class AnimationRecorder;

struct ReplayMessage {
  model::Message kind = model::Message::None;
  std::string sender;     // as the trace names robots ("0", "f1", ...); "" when the trace names none
  std::string receiver;
  bool delivered = true;  // false: the trace loses it, and so does the replay's channel
};

/// One event the protocol core handled in a step, for one robot.
struct ReplayInput {
  std::string robot;      // node name or f1, f2, ...
  std::string event;      // the core's event name (model::words_of), e.g. "heard-in-range"
  std::string face;       // "back", "left", "right", "front" or ""
  std::string after;      // the robot's local state after it (model::Robot::describe())
};

/// A face that receives a child: the recruiter's node name and the side.
struct ReplaySite {
  std::string recruiter;
  organisms::Side side = organisms::Side::Back;
};

struct ReplayStep {
  int index = 0;
  std::string robot;
  std::string text;                  // the trace's words for the step (for reports)
  std::vector<ReplayMessage> messages;
  std::vector<ReplayInput> inputs;   // empty: an environment step (a loss, a death) with no core event
  std::string becomes;               // a free robot that docked here: the node it became
  std::optional<ReplaySite> site;    // the site the step is about, when the trace names one
  bool give_up = false;              // the model's stuck-docking give-up: the controller's own timer, never injected
};

struct ReplayScenario {
  organisms::Tree tree;              // node names set (the trace's node_names)
  model::ProtocolDef protocol;
  model::FaultSet faults;
  int free_robots = 1;               // K
  bool socket = true;
  bool jostling = true;
  /// The trace's faults include `jostle`: a competitor may knock a robot out
  /// of the docking position (the replay injects it as a stall of that robot).
  bool jostle_fault = false;
  /// The trace's model's stuck-docking give-up (configuration.docking_give_up;
  /// traces of versions 1 to 3: off). Off: the model's Docking has none, so
  /// the replay also tries the controller with its give-up off, a named setting.
  model::DockingGiveUp docking_give_up = model::DockingGiveUp::Off;
  std::string world = "exclusive";   // the world the trace was found in
  std::string property;              // the property the trace violates
  std::vector<std::string> initial_organism;  // node names docked at the start (the seed first)
  std::vector<ReplayStep> steps;
  std::optional<int> loop_start;     // lassos: the first step of the cycle
};

struct ReplayOptions {
  std::uint64_t seed = 1;
  SimDef def = default_sim_def();
  /// How many of the free robots' placements (ReplayPlacement) to try, in order.
  int placements = 3;
  /// Whether to try the settings the trace's model needs that `simulate`
  /// does not have (the stuck-docking give-up off), once the plain tries fail.
  bool named_settings = true;
  /// A trace step not followed within this much simulated time: the run diverged there.
  double step_timeout_s = 60.0;
  /// Safety properties: once every step is followed, how long the monitor may take to see it.
  double settle_s = 30.0;
  /// Whole run, simulated; reached: outcome `error`.
  double time_limit_s = 3600.0;
  /// Lassos: how many times the cycle must be seen again.
  int loop_rounds = 3;
  AnimationRecorder* animation = nullptr;   // not owned; captured every step when set
};

enum class ReplayOutcome : std::uint8_t { reproduced, not_reproduced, error };
const char* to_string(ReplayOutcome o);

/// Where the free robots start and when they are switched on: one of a small
/// deterministic set the replay tries in order (replay_settings.cpp).
///  0: 16 cm in front of the face each goes for, switched on when its first step is next;
///  1: 10 cm in front (it aligns and docks sooner: within the recruiter's T_i);
///  2: as 0, competitors for one face on the other side first, switched on one trace step before its first.
struct ReplayPlacement {
  int index = 0;
  double distance_factor = 1.0;   // of the start distance in front of the face
  bool mirrored = false;          // competitors for one face start on the other side first
  int lead_steps = 0;             // switched on when the trace step this many before its first is next
};
ReplayPlacement replay_placement(int index);
std::string describe(const ReplayPlacement& p);

/// How the controller runs in one attempt. The default is `simulate`'s.
struct ReplayControl {
  bool docking_give_up = true;    // the stuck-docking give-up (ProtocolController::Shared)
};

/// The IR channel's latency: a message sent in a control step is delivered
/// at the end of that step's physics and read at the next control step, one
/// control period. The replay holds a delivery no longer than this.
int ir_latency_steps(const SimDef& def);

/// No core state change for longer than this, with the shape unfinished
/// after the trace's last step, is a deadlock. The variant's longest timer
/// (T_i; hardened T_g and T_u; the controller's sensing timers; the
/// stuck-docking give-up when on) plus a margin for the slowest physical
/// step with no core event in between: aligning across the beacon's reach
/// at aligning speed, a lock closing, and two MSG-Recruitment periods.
double deadlock_window_s(const SimDef& def, const model::ProtocolDef& protocol, const model::FaceTimerSteps& timers,
                         bool docking_give_up);

/// When a trace step was followed in the concrete run.
struct ReplayMark {
  int step = 0;
  double time_s = 0.0;
  int round = 0;        // lassos: 0 the first pass, 1.. the cycle seen again
};

/// A message the replay's channel dropped because the trace loses it.
struct ReplayLoss {
  int step = 0;
  model::Message kind = model::Message::None;
  std::string sender;
  std::string receiver;     // "" for every receiver
  double time_s = 0.0;
  bool struck = false;      // false: the channel never carried such a message after the step
};

struct ReplayResult {
  ReplayOutcome outcome = ReplayOutcome::error;
  std::string property;
  // reproduced
  std::optional<double> failed_at_s;   // simulated time at which the property failed
  std::string monitor;                 // what the monitor saw
  // not reproduced
  int diverged_step = -1;              // the trace step the concrete run left (steps.size(): after the last)
  std::optional<double> diverged_at_s; // simulated time at which that was seen
  std::string expected;                // what the trace does there
  std::string physics;                 // what the physics did instead
  std::string world_rule;              // the world's rule (docs/model-semantics.md; or the open-site rule) the divergence points at
  // error
  std::string error;

  /// Every setting of the run that `simulate` does not have, and every fault
  /// injected that the physics did not do, in words; empty: a plain run.
  std::vector<std::string> settings;
  ReplayPlacement placement;           // the placement of the run reported
  int attempts = 1;                    // runs tried (placements x settings) up to the one reported
  double deadlock_window_s = 0.0;
  double max_hold_s = 0.0;             // the longest the channel may hold a delivery
  std::string verification;            // how the trace was verified (set by the caller that verified it)
  /// Receipts physics made that the trace leaves out (a message it keeps in
  /// flight longer than IR does), in words; the run went on along the trace.
  std::vector<std::string> extra_steps;

  int steps_followed = 0;              // trace steps followed in the first pass
  int rounds = 0;                      // lassos: times the cycle was seen again
  double simulated_s = 0.0;
  std::uint64_t trajectory_hash = 0;
  std::vector<ReplayMark> marks;
  std::vector<ReplayLoss> losses;
  std::vector<std::pair<std::string, BodyId>> robots;  // trace names and the bodies that played them
};

/// Runs the scenario with each placement (and then with the named settings
/// the trace's model needs) until one run reproduces it; reports that run,
/// or, when none does, the run that followed the trace furthest (the
/// earliest of equals). Never throws for a scenario it cannot
/// build: that is outcome `error` with the reason.
ReplayResult replay(const ReplayScenario& scenario, const ReplayOptions& options = {});

/// One run with one placement and one controller setting.
ReplayResult replay_once(const ReplayScenario& scenario, const ReplayOptions& options, const ReplayPlacement& placement,
                         const ReplayControl& control);

}  // namespace morphcheck::sim
