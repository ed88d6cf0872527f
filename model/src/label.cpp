#include "morphcheck/model/label.hpp"

namespace morphcheck::model {

std::string_view step_kind_name(StepKind kind) {
  switch (kind) {
    case StepKind::HearRecruitment: return "hear-recruitment";
    case StepKind::LeaveLocate: return "leave-locate";
    case StepKind::SeeBeacon: return "see-beacon";
    case StepKind::LoseBeacon: return "lose-beacon";
    case StepKind::HearExpelling: return "hear-expelling";
    case StepKind::Align: return "align";
    case StepKind::SenseLock: return "sense-lock";
    case StepKind::Stall: return "stall";
    case StepKind::Recover: return "recover";
    case StepKind::Die: return "die";
    case StepKind::StartRecruitment: return "start-recruitment";
    case StepKind::ReceiveInRange: return "receive-in-range";
    case StepKind::TimerExpires: return "timer-expires";
    case StepKind::ReceiveDockingReady: return "receive-docking-ready";
    case StepKind::ReceiveRelease: return "receive-release";
    case StepKind::Grant: return "grant";
    case StepKind::ReceiveInfo: return "receive-info";
    case StepKind::GrantTimeout: return "grant-timeout";
    case StepKind::CopyLost: return "copy-lost";
    case StepKind::GiveUp: return "give-up";
  }
  return "?";
}

std::uint64_t Label::pack() const {
  return static_cast<std::uint64_t>(kind) | (std::uint64_t{site} << 8) | (std::uint64_t{actor} << 16) |
         (std::uint64_t{delivered} << 32) | (std::uint64_t{lock_closed} << 33) | (std::uint64_t{phantom} << 34) |
         (std::uint64_t{stale} << 35) | (std::uint64_t{crosstalk} << 36) | (std::uint64_t{in_position} << 37) |
         (static_cast<std::uint64_t>(message) << 38) | (std::uint64_t{lost_link} << 42) |
         (std::uint64_t{crosstalk_site} << 48) | ((std::uint64_t{pushed} & 0xf) << 56);
}

Label Label::unpack(std::uint64_t bits) {
  Label l;
  l.kind = static_cast<StepKind>(bits & 0xff);
  l.site = static_cast<std::uint8_t>((bits >> 8) & 0xff);
  l.actor = static_cast<std::uint16_t>((bits >> 16) & 0xffff);
  l.delivered = ((bits >> 32) & 1) != 0;
  l.lock_closed = ((bits >> 33) & 1) != 0;
  l.phantom = ((bits >> 34) & 1) != 0;
  l.stale = ((bits >> 35) & 1) != 0;
  l.crosstalk = ((bits >> 36) & 1) != 0;
  l.in_position = ((bits >> 37) & 1) != 0;
  l.message = static_cast<Message>((bits >> 38) & 0xf);
  l.lost_link = static_cast<std::uint8_t>((bits >> 42) & 0x3f);
  l.crosstalk_site = static_cast<std::uint8_t>((bits >> 48) & 0xff);
  l.pushed = static_cast<std::uint8_t>((bits >> 56) & 0xf);
  return l;
}

bool is_fault_step(const Label& l) {
  switch (l.kind) {
    case StepKind::Stall:
    case StepKind::Die:
    case StepKind::CopyLost: return true;
    case StepKind::ReceiveDockingReady: return !l.lock_closed;  // dock-fail
    case StepKind::ReceiveInfo:                                  // bus-loss
    case StepKind::LeaveLocate: return !l.delivered;             // ir-loss:recruitment, and nothing else made it leave
    default: return false;
  }
}

}  // namespace morphcheck::model
