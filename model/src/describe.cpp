#include "morphcheck/model/describe.hpp"

#include <fmt/format.h>

#include "morphcheck/model/docking_give_up.hpp"

namespace morphcheck::model {

namespace {

std::optional<NewcomerEvent> newcomer_event(StepKind kind) {
  switch (kind) {
    case StepKind::HearRecruitment: return NewcomerEvent::HeardRecruitment;
    case StepKind::LeaveLocate: return NewcomerEvent::RecruitmentGone;
    case StepKind::SeeBeacon: return NewcomerEvent::BeaconSeen;
    case StepKind::LoseBeacon: return NewcomerEvent::BeaconLost;
    case StepKind::HearExpelling: return NewcomerEvent::HeardExpelling;
    case StepKind::Align: return NewcomerEvent::Aligned;
    case StepKind::SenseLock: return NewcomerEvent::LockSensed;
    case StepKind::Stall: return NewcomerEvent::Stalled;
    case StepKind::GiveUp: return NewcomerEvent::Stalled;
    case StepKind::Recover: return NewcomerEvent::Recovered;
    case StepKind::Grant: return NewcomerEvent::Granted;
    case StepKind::ReceiveRelease: return NewcomerEvent::ReleaseAcked;
    default: return std::nullopt;
  }
}

std::string face_word(const SiteState& st) {
  std::string w(to_string(st.face.status));
  if (st.face.status == FaceStatus::Filled && st.face.beacon) w += ", beacon still on";
  if (recruiting(st.face) && !st.face.beacon) w += ", beacon off";
  return w;
}

}  // namespace

bool taken_by_free_robot(const Label& label) {
  if (label.kind == StepKind::CopyLost) return label.message != Message::OrganismInfo;
  return newcomer_event(label.kind).has_value() || label.kind == StepKind::Die;
}

std::string site_name(const AbstractModel& m, int s) {
  const Site& site = m.sites()[s];
  return fmt::format("robot {}'s {} face", m.instance().target.display_name(site.recruiter), organisms::side_name(site.side));
}

std::string organism_state(const AbstractModel& m, const Decoded& d, NodeId node) {
  for (std::size_t s = 0; s < m.sites().size(); ++s) {
    if (m.sites()[s].recruiter != node) continue;
    if (recruiting(m.site(d, static_cast<int>(s)).face)) return "Recruitment";
  }
  return "InOrganism";
}

StepNote describe_step(const AbstractModel& m, const Decoded& before, const Label& label, std::string_view actor) {
  const organisms::Tree& tree = m.instance().target;
  const ProtocolDef& def = m.protocol();
  StepNote note;
  const int s = label.site;
  const bool has_site_ref = s < static_cast<int>(m.sites().size());
  const std::string recruiter = has_site_ref ? tree.display_name(m.sites()[s].recruiter) : "?";
  const std::string where = has_site_ref ? site_name(m, s) : "?";
  const std::string me(actor);

  if (label.kind == StepKind::CopyLost) {
    // A copy of a retransmitted message lost, or heard on the wrong face: nothing changes.
    note.by_free_robot = taken_by_free_robot(label);
    note.free_code_before = note.free_code_after = label.actor;
    if (note.by_free_robot) {
      note.before = note.after = describe_free_state(m.free_robot(label.actor));
    } else {
      note.node = label.actor;
      note.before = note.after = "InOrganism (waiting for organism info)";
    }
    const bool to_recruiter = label.message != Message::Expelling && label.message != Message::Grant &&
                              label.message != Message::OrganismInfo;
    if (label.crosstalk) {
      note.event = fmt::format("a copy of {} for {} was heard on {} and ignored (it names another face)",
                               wire_name(label.message), where, site_name(m, label.crosstalk_site));
    } else {
      note.event = fmt::format("a copy of {} was lost (it is sent again)", wire_name(label.message));
    }
    note.messages.push_back({label.message, to_recruiter ? me : recruiter, to_recruiter ? recruiter : me, false});
    return note;
  }
  if (label.kind == StepKind::Die) {
    note.by_free_robot = true;
    note.free_code_before = label.actor;
    FreeRobot body = m.free_robot(label.actor);
    note.before = describe_free_state(body);
    body.dead = true;
    body.robot.releasing = false;
    note.free_code_after = m.free_code(body);
    note.after = describe_free_state(body);
    note.event = body.spot == Spot::Away ? std::string("died") : fmt::format("died at the {} of {}", to_string(body.spot), where);
    return note;
  }
  if (const auto ev = newcomer_event(label.kind)) {
    note.by_free_robot = true;
    note.free_code_before = label.actor;
    const FreeRobot& f = m.free_robot(label.actor);
    const NewcomerStep step = newcomer_step(def, f.robot, *ev);
    note.before = describe_free_state(f);
    note.event = std::string(to_string(*ev));
    if (step.joins_organism) {
      note.node = m.sites()[s].child;
      note.after = "InOrganism";
      note.event = fmt::format("docking completed: now robot {} at {}", note.node == organisms::kNoNode ? "(off-target)"
                                                                          : tree.display_name(note.node), where);
      return note;
    }
    const FreeRobot next = m.free_robot_after(f, step.next, *ev, s);
    note.free_code_after = m.free_code(next);
    note.after = describe_free_state(next);
    switch (label.kind) {
      case StepKind::HearRecruitment:
        note.event = fmt::format("heard MSG-Recruitment from {}", where);
        note.messages.push_back({Message::Recruitment, recruiter, me, true});
        break;
      case StepKind::SeeBeacon:
        note.event = fmt::format("beacon of {} detected", where);
        note.messages.push_back({Message::InRange, me, recruiter, label.delivered});
        break;
      case StepKind::Align:
        note.event = fmt::format("aligned with {} and ready", where);
        note.messages.push_back({Message::DockingReady, me, recruiter, label.delivered});
        break;
      case StepKind::LoseBeacon:
        note.event = fmt::format("lost the beacon of {}", where);
        break;
      case StepKind::GiveUp:
        note.event = fmt::format("{} at {}: no lock within the give-up time", kGiveUpEvent, where);
        break;
      case StepKind::HearExpelling:
        note.messages.push_back({Message::Expelling, def.variant == Variant::Paper ? "a competitor at " + where : recruiter,
                                 me, true});
        break;
      case StepKind::Grant:
        note.event = fmt::format("{} granted its face to this robot", recruiter);
        note.messages.push_back({Message::InRange, me, recruiter, true});
        note.messages.push_back({Message::Grant, recruiter, me, label.delivered});
        break;
      case StepKind::ReceiveRelease:
        note.event = fmt::format("{} acknowledged the release of {}", recruiter, where);
        note.messages.push_back({Message::Release, me, recruiter, true});
        break;
      default:
        break;
    }
    if (label.crosstalk) {
      note.event += fmt::format("; also heard on {}", site_name(m, label.crosstalk_site));
    }
    if (label.stale) note.event += "; a copy of its repeated message is still in flight";
    return note;
  }

  // An organism robot acts.
  note.node = label.actor;
  const std::string me_node = tree.display_name(label.actor);
  const SiteState& st = has_site_ref ? m.site(before, s) : SiteState{};
  const std::string side = has_site_ref ? std::string(organisms::side_name(m.sites()[s].side)) : "?";
  switch (label.kind) {
    case StepKind::StartRecruitment:
      note.before = organism_state(m, before, label.actor);
      note.after = "Recruitment";
      note.event = "recruitment required: beacon on, MSG-Recruitment repeated";
      break;
    case StepKind::ReceiveInRange:
      note.before = fmt::format("Recruitment ({}: {})", side, face_word(st));
      note.after = def.variant == Variant::Paper ? fmt::format("Recruitment ({}: paused)", side)
                                                 : fmt::format("Recruitment ({}: reserved for a robot that left)", side);
      note.event = def.variant == Variant::Paper ? "MSG-InRange received; timer T started"
                                                 : "a stale copy of MSG-InRange received: the face is granted to its sender";
      note.messages.push_back({Message::InRange, "a free robot", me_node, true});
      break;
    case StepKind::TimerExpires:
      note.before = fmt::format("Recruitment ({}: paused)", side);
      note.after = fmt::format("Recruitment ({}: broadcasting)", side);
      note.event = "timer T ran out: MSG-Recruitment resumed";
      break;
    case StepKind::GrantTimeout:
      note.before = fmt::format("Recruitment ({}: reserved)", side);
      note.after = fmt::format("Recruitment ({}: broadcasting)", side);
      note.event = "nothing heard from the grantee for T_g: the grant lapses";
      break;
    case StepKind::ReceiveDockingReady: {
      note.before = organism_state(m, before, label.actor);
      const bool other_open = [&] {
        for (std::size_t t = 0; t < m.sites().size(); ++t) {
          if (static_cast<int>(t) == s || m.sites()[t].recruiter != label.actor) continue;
          if (recruiting(m.site(before, static_cast<int>(t)).face)) return true;
        }
        return false;
      }();
      if (!label.lock_closed) {
        note.after = note.before;
        note.event = fmt::format("MSG-DockingReady received on {}; the lock failed to close", where);
        break;
      }
      note.after = other_open ? "Recruitment" : "InOrganism";
      note.event = label.phantom
                       ? fmt::format("MSG-DockingReady received on {}; the lock closed on no robot", where)
                       : fmt::format("MSG-DockingReady received; lock closed on {}, beacon {}", where,
                                     def.mutation == Mutation::BeaconStaysOn ? "left on" : "off");
      if (!label.in_position) note.event += " (nobody was in the docking position)";
      if (label.pushed > 0) note.event += fmt::format("; {} free robot{} pushed out of the docking cell", label.pushed,
                                                      label.pushed == 1 ? "" : "s");
      note.messages.push_back({Message::OrganismInfo, me_node, "the newcomer", true});
      if (def.strategy == Strategy::SingleEntry) {
        note.messages.push_back({Message::NewRobotAttached, me_node, "the organism", label.lost_link == 0});
        if (label.lost_link != 0) {
          note.event += fmt::format("; MSG-NewRobotAttached lost on the way to robot {}",
                                    tree.display_name(static_cast<NodeId>(label.lost_link - 1)));
        }
      }
      break;
    }
    case StepKind::ReceiveInfo:
      note.before = "InOrganism (waiting for organism info)";
      if (!label.delivered) {
        note.after = "InOrganism (no organism info)";
        note.event = "organism info lost on the bus";
      } else if (def.strategy == Strategy::MultipleEntries) {
        const std::string& seq = m.node_sequence(label.actor);
        note.after = faces_to_open(seq).empty() ? "InOrganism" : "Recruitment";
        note.event = fmt::format("organism info received: sequence '{}'", seq);
      } else {
        note.after = "InOrganism";
        note.event = fmt::format("organism info received: ID {}", tree.display_name(m.node_identity(label.actor)));
      }
      note.messages.push_back({Message::OrganismInfo, recruiter, me_node, label.delivered});
      break;
    default:
      break;
  }
  return note;
}

}  // namespace morphcheck::model
