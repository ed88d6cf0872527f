#pragma once
// Conformance: the simulation checks the abstract model (docs/simulation.md,
// "Conformance"). Every control period the monitor abstracts the running
// experiment into the abstract model's terms (each robot's core state, the
// recruiting faces, the children's phases, the sites aligning and docking
// robots stand at); whenever that changes, the change must be a path of at
// most `max_steps` transitions of the abstract model of the same instance
// (shape, strategy, variant, faults, world), searched with the model's own
// successor function. A change no such path explains is a physical step the
// model lacks: a "holds" of the checker may then be unsound.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "morphcheck/model/label.hpp"
#include "morphcheck/model/site_state.hpp"
#include "morphcheck/sim/ids.hpp"

namespace morphcheck::sim {

class Experiment;

struct ConformanceOptions {
  int max_steps = 4;         // the longest model path one observed change may take
  int max_beliefs = 512;     // model states kept as consistent with what was seen; beyond: incomplete
  int max_skipped = 3;       // observed changes in a row that may pass before the model catches up
  /// Tests only: a rule the model is made to lack (its successors are dropped).
  std::function<bool(const model::Label&)> omit;
};

/// A physical step the model lacks.
struct MissingStep {
  double time_s = 0.0;
  int cycle = 0;
  std::vector<BodyId> robots;   // robots whose abstract record changed
  std::string before;           // the abstract state before (the last one the model explained)
  std::string after;            // ... and the one no model path of max_steps reaches
  std::string changes;          // what changed, robot by robot and face by face
};

struct ConformanceReport {
  /// Per rule of the model (conformance_rule_name), how often physics took it.
  std::map<std::string, std::uint64_t> taken;
  /// Rules the model offered (enabled in a state the run was in) at least once.
  std::set<std::string> offered;
  std::vector<MissingStep> missing;
  std::uint64_t changes = 0;          // observed changes of the abstract state
  std::uint64_t explained = 0;        // ... explained by a model path
  int cycles_checked = 0;             // assembly phases monitored
  int cycles_complete = 0;            // ... that reached the model's complete state
  /// Why the check stopped short (the belief set overflowed, the model cannot
  /// represent a state); empty when every change was checked.
  std::vector<std::string> incomplete;
};

class ConformanceMonitor {
 public:
  ConformanceMonitor(const Experiment& experiment, ConformanceOptions options = {});
  ~ConformanceMonitor();
  ConformanceMonitor(const ConformanceMonitor&) = delete;
  ConformanceMonitor& operator=(const ConformanceMonitor&) = delete;

  /// Call after every Experiment::step().
  void observe();
  /// Ends the check (pending unexplained changes become missing steps).
  const ConformanceReport& finish();
  const ConformanceReport& report() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The name of a model rule as the conformance report counts it: the step
/// kind (model::step_kind_name) and what distinguishes its outcomes, e.g.
/// "stall:docking", "see-beacon:lost", "receive-docking-ready:lock-failed".
std::string conformance_rule_name(const model::Label& label, const model::FreeRobot* actor);

}  // namespace morphcheck::sim
