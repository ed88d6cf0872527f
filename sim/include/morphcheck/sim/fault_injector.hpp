#pragma once
// Where faults enter the world. The checker's fault words (ir-loss per kind,
// crosstalk, stall, lock failure, death) are meant to be turned into one of
// these; the world asks it at every point where a fault can strike.
#include <cstdint>
#include <vector>

#include "morphcheck/sim/faces.hpp"
#include "morphcheck/sim/ids.hpp"
#include "morphcheck/sim/ir_message.hpp"

namespace morphcheck::sim {

class FaultInjector {
 public:
  virtual ~FaultInjector() = default;
  /// Drop this delivery? occurrence counts the sender's sends of this kind
  /// from this face, from 0.
  virtual bool drop(const IrMessage&, BodyId /*receiver*/, std::uint64_t /*occurrence*/) { return false; }
  /// Extra channels on which the receiver also hears the message (crosstalk:
  /// a message meant for one face arriving on its neighbour).
  virtual FaceMask crosstalk(const IrMessage&, BodyId /*receiver*/, FaceMask /*channels*/) { return 0; }
  /// Does this lock fail to close?
  virtual bool lock_fails(BodyId /*body*/, Face /*face*/, BodyId /*partner*/) { return false; }
  /// Are this robot's wheels stalled at this control step?
  virtual bool stalled(BodyId /*robot*/, std::uint64_t /*step*/) { return false; }
  /// Is this robot dead (no control, no LEDs, brakes on) from this step on?
  virtual bool dead(BodyId /*robot*/, std::uint64_t /*step*/) { return false; }
  /// Keep this delivery in the channel for now? Asked again at every step
  /// until it says no; the receiver then hears the message as it would have
  /// when it arrived (channels, bearing). The replay uses it to hold a
  /// message the trace has in flight, which IR, taking one period, never has.
  virtual bool hold(const IrMessage&, BodyId /*receiver*/) { return false; }
};

/// A fault injector driven by a list of rules, for tests and scripted faults.
class RuleFaults final : public FaultInjector {
 public:
  struct Drop {
    int kind = -1;                       // -1: any kind
    BodyId sender = kNoBody;             // kNoBody: any sender
    BodyId receiver = kNoBody;           // kNoBody: any receiver
    std::int64_t occurrence = -1;        // -1: every occurrence
  };
  struct Window {                        // [from, to) in control steps
    BodyId robot = kNoBody;
    std::uint64_t from = 0;
    std::uint64_t to = UINT64_MAX;
  };

  std::vector<Drop> drops;
  std::vector<Window> stalls;
  std::vector<Window> deaths;            // `to` is ignored: death is for ever
  std::vector<BodyId> failing_locks;     // locks on these bodies never close
  bool crosstalk_to_neighbours = false;  // every message also heard on the adjacent channels

  bool drop(const IrMessage& m, BodyId receiver, std::uint64_t occurrence) override;
  FaceMask crosstalk(const IrMessage& m, BodyId receiver, FaceMask channels) override;
  bool lock_fails(BodyId body, Face face, BodyId partner) override;
  bool stalled(BodyId robot, std::uint64_t step) override;
  bool dead(BodyId robot, std::uint64_t step) override;
};

}  // namespace morphcheck::sim
