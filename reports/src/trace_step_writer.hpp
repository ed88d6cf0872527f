#pragma once
// Internal to reports: turns one transition of the abstract model into a
// TraceStep, giving free robots concrete identities (f1, f2, ...) although
// the model stores only how many robots are in each local state. The trace
// builder writes a counterexample with it, and the trace verifier rebuilds
// each step of a file with it and compares: one rule for both, so a trace
// the checker writes is what the verifier expects.

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/reports/trace.hpp"

namespace morphcheck::reports::detail {

/// The organism's robots (node names) and the cells they lie on in state d.
std::vector<TraceCell> organism_cells(const model::AbstractModel& m, const model::Decoded& d);

/// The free robots of a trace, each with a stable name and its current code.
class FreeRoster {
 public:
  FreeRoster(const model::Decoded& d, int slots);
  /// The lowest-numbered robot in local state `code`.
  std::size_t pick(std::uint16_t code) const;
  const std::string& name(std::size_t i) const { return robots_[i].name; }
  void set(std::size_t i, std::uint16_t code) { robots_[i].code = code; }
  void remove(std::size_t i) { robots_.erase(robots_.begin() + static_cast<std::ptrdiff_t>(i)); }
  /// Brings the roster in line with the multiset of a state: robots whose
  /// state another step changed (a lock closing on them) follow, preferring
  /// the same site; robots that appear are newcomers from outside.
  void reconcile(const model::AbstractModel& m, const model::Decoded& next);
  /// Names and codes, in order: two rosters with the same entries name the
  /// robots of every later step alike.
  std::vector<std::pair<std::string, std::uint16_t>> entries() const;
  int issued() const { return issued_; }

 private:
  struct Robot {
    std::string name;
    std::uint16_t code;
  };
  void add(std::uint16_t code);
  std::vector<Robot> robots_;
  int issued_ = 0;
};

/// Writes the steps of one run: holds the roster between steps. Copyable,
/// so that the verifier can follow several candidate runs at once.
class TraceStepWriter {
 public:
  TraceStepWriter(const model::AbstractModel& m, const model::Decoded& initial);
  /// The step `label` from `before` to `after`, numbered `index`; `inputs`
  /// are the core inputs the model recorded for that successor. Advances
  /// the roster to `after`.
  TraceStep write(int index, const model::Decoded& before, std::uint64_t label, const model::Decoded& after,
                  const std::vector<model::CoreInput>& inputs);
  const FreeRoster& roster() const { return roster_; }

 private:
  const model::AbstractModel* m_;
  FreeRoster roster_;
};

}  // namespace morphcheck::reports::detail
