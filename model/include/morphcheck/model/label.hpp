#pragma once
// A transition of the abstract model, packed into 64 bits so the engine can
// store and compare it cheaply; reports turn it into text and JSON.

#include <cstdint>

namespace morphcheck::model {

enum class StepKind : std::uint8_t {
  // free robots
  HearRecruitment, LeaveLocate, SeeBeacon, LoseBeacon, HearExpelling, Align, SenseLock, Stall, Recover,
  // recruiter faces and organism robots
  StartRecruitment, ReceiveInRange, TimerExpires, ReceiveDockingReady, ReceiveRelease, Grant, ReceiveInfo,
};

struct Label {
  StepKind kind{};
  std::uint8_t site = 0;        // the face concerned
  std::uint16_t actor = 0;      // the free robot's code before the step, or the organism node
  bool delivered = true;        // the message this step sent was delivered (not lost)
  bool lock_closed = true;      // ReceiveDockingReady: the lock closed
  bool phantom = false;         // ReceiveDockingReady: it closed on no robot
  std::uint8_t lost_link = 0;   // single entry, bus-loss: 1 + the node cut off from MSG-NewRobotAttached

  std::uint64_t pack() const;
  static Label unpack(std::uint64_t bits);
};

}  // namespace morphcheck::model
