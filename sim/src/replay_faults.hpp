#pragma once
// The replay's fault injector: it strikes exactly where the trace does,
// keyed by sender, kind and occurrence. The replay arms a rule when the
// trace step that loses a message is the sender's current step; the rule
// then takes the first occurrence of that kind from that sender that the
// channel carries after arming, and only that one (every face's copy of it,
// for every receiver the rule names).
#include <cstdint>
#include <functional>
#include <vector>

#include "morphcheck/sim/fault_injector.hpp"

namespace morphcheck::sim {

class ReplayFaults final : public FaultInjector {
 public:
  /// The next `kind` message from `sender` is lost to `receiver` (kNoBody: to all). Returns the rule's number.
  std::size_t arm_drop(BodyId sender, MessageKind kind, BodyId receiver);
  /// Did the rule strike yet, and at which world step.
  bool struck(std::size_t rule) const { return drops_.at(rule).struck; }
  std::uint64_t struck_step(std::size_t rule) const { return drops_.at(rule).step; }
  /// The next lock that would close on this body's face fails.
  void arm_lock_failure(BodyId body, Face face) { lock_failures_.push_back({body, face, false}); }
  void set_stalled(BodyId robot, bool on);
  void kill(BodyId robot) { dead_.push_back(robot); }
  /// The world step about to run (the injector is asked inside it).
  void set_step(std::uint64_t step) { step_ = step; }

  /// Which deliveries the channel holds (the replay's scheduler decides).
  void set_hold(std::function<bool(const IrMessage&, BodyId)> rule) { hold_ = std::move(rule); }

  bool drop(const IrMessage& m, BodyId receiver, std::uint64_t occurrence) override;
  bool hold(const IrMessage& m, BodyId receiver) override { return hold_ && hold_(m, receiver); }
  /// Which extra channels a delivery is heard on (the trace's crosstalk).
  void set_crosstalk(std::function<FaceMask(const IrMessage&, BodyId, FaceMask)> rule) { crosstalk_ = std::move(rule); }
  FaceMask crosstalk(const IrMessage& m, BodyId receiver, FaceMask channels) override {
    return crosstalk_ ? crosstalk_(m, receiver, channels) : FaceMask{0};
  }
  bool lock_fails(BodyId body, Face face, BodyId partner) override;
  bool stalled(BodyId robot, std::uint64_t step) override;
  bool dead(BodyId robot, std::uint64_t step) override;

 private:
  struct Drop {
    BodyId sender = kNoBody;
    MessageKind kind = 0;
    BodyId receiver = kNoBody;
    bool struck = false;
    std::uint64_t step = 0;          // the world step whose deliveries it takes
    std::uint64_t occurrence = 0;
  };
  struct LockFailure {
    BodyId body = kNoBody;
    Face face = Face::back;
    bool used = false;
  };
  std::vector<Drop> drops_;
  std::vector<LockFailure> lock_failures_;
  std::vector<BodyId> stalled_;
  std::vector<BodyId> dead_;
  std::uint64_t step_ = 0;
  std::function<bool(const IrMessage&, BodyId)> hold_;
  std::function<FaceMask(const IrMessage&, BodyId, FaceMask)> crosstalk_;
};

}  // namespace morphcheck::sim
