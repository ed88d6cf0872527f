#pragma once
// A transition of the abstract model, packed into 64 bits so the engine can
// store and compare it cheaply; reports turn it into text and JSON.

#include <cstdint>
#include <string_view>

#include "morphcheck/model/messages.hpp"

namespace morphcheck::model {

enum class StepKind : std::uint8_t {
  // free robots
  HearRecruitment, LeaveLocate, SeeBeacon, LoseBeacon, HearExpelling, Align, SenseLock, Stall, Recover, Die,
  // recruiter faces and organism robots
  StartRecruitment, ReceiveInRange, TimerExpires, ReceiveDockingReady, ReceiveRelease, Grant, ReceiveInfo, GrantTimeout,
  // a message copy lost or ignored: the step changes no state (faults of retransmitted messages)
  CopyLost,
  // a free robot in Docking whose give-up timer ran out (docking_give_up.hpp): its own timer, not a fault
  GiveUp,
};

/// The rule's name in reports ("hear-recruitment", "receive-docking-ready", ...).
std::string_view step_kind_name(StepKind kind);

struct Label {
  StepKind kind{};
  std::uint8_t site = 0;        // the face concerned
  std::uint16_t actor = 0;      // the free robot's code before the step, or the organism node
  bool delivered = true;        // the message this step sent (or received) was delivered, not lost
  bool lock_closed = true;      // ReceiveDockingReady: the lock closed
  bool phantom = false;         // ReceiveDockingReady: it closed on no robot in docking pose
  bool stale = false;           // the robot left a copy of its repeated message in flight
  bool crosstalk = false;       // the message was also heard on a neighbouring face (`crosstalk_site`)
  bool in_position = true;      // ReceiveDockingReady: a robot held the docking position
  std::uint8_t lost_link = 0;   // single entry, bus-loss: 1 + the node cut off from MSG-NewRobotAttached
  std::uint8_t crosstalk_site = 0;
  std::uint8_t pushed = 0;      // ReceiveDockingReady: free bodies pushed out of the docking cell
  Message message = Message::None;  // CopyLost: the message kind

  std::uint64_t pack() const;
  static Label unpack(std::uint64_t bits);
};

/// The step is only a fault, no process's protocol step or channel's
/// delivery: a stall, a death, a copy lost or ignored, the organism info
/// lost, a lock that fails to close, or a robot giving up because every
/// MSG-Recruitment was lost. No fairness constraint covers it.
bool is_fault_step(const Label& l);

}  // namespace morphcheck::model
