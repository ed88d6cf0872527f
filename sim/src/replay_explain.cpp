// Why a concrete run left its trace: what the bodies were doing where the
// trace needed an event, and which world rule of model.md §3 (or the
// open-site rule of §1) that points at. The rules are the abstraction's
// claims about physics; a divergence that fits one confirms the rule (the
// permissive world's counterexample is ruled out by it), one that fits none
// points at the abstraction, the simulation or the replay.
#include <cmath>

#include <fmt/format.h>

#include "replay_internal.hpp"

namespace morphcheck::sim::replay_detail {

namespace {

constexpr double kOnCellM = 0.06;

std::optional<organisms::NodeId> node(const ReplayScenario& sc, const std::string& name) {
  return sc.tree.find_by_name(name);
}

const RobotView* view_of(const std::vector<RobotView>& robots, BodyId b) {
  for (const RobotView& r : robots) {
    if (r.body == b) return &r;
  }
  return nullptr;
}

bool needs_beacon(const std::string& e) {
  return e == "beacon-seen" || e == "aligned" || e == "heard-recruitment";
}

}  // namespace

Explanation explain(const World& world, const SceneGeometry& g, const ReplayScenario& sc,
                    const std::vector<RobotView>& robots, const ReplayStep& step, const ReplayInput& expected,
                    BodyId robot, const std::string& observed) {
  const RobotView* me = view_of(robots, robot);
  const std::string who = me != nullptr ? me->name : expected.robot;
  const std::string state = me != nullptr ? me->controller->robot().describe() : "?";
  const std::string did = observed.empty() ? fmt::format("{} stayed in {}", who, state)
                                           : fmt::format("{} took {} instead (now {})", who, observed, state);
  // The bus delivers the organism information at the next control period;
  // the model may keep it in flight over other steps (and lose it later).
  if (observed == "organism-info" && expected.event != "organism-info") {
    return {fmt::format("{}: the bus delivered it one period after the lock, where the trace keeps it in flight",
                        did),
            rule::kBusInFlight};
  }
  // The site the step is about: the trace's words, or, for the recruiter's
  // own events, its face.
  std::optional<organisms::NodeId> recruiter;
  std::optional<organisms::Side> side;
  if (step.site) {
    recruiter = node(sc, step.site->recruiter);
    side = step.site->side;
  } else if (!expected.face.empty() && expected.face != "front") {
    recruiter = node(sc, expected.robot);
    for (organisms::Side s : organisms::kAllSides) {
      if (organisms::side_name(s) == expected.face) side = s;
    }
  }
  BodyId rec_body = kNoBody;
  if (recruiter && side) {
    for (const RobotView& r : robots) {
      if (r.name == sc.tree.display_name(*recruiter) && r.in_organism()) rec_body = r.body;
    }
  }
  if (rec_body != kNoBody && side) {
    const Face f = face_of(*side);
    const std::string site = fmt::format("robot {}'s {} face", sc.tree.display_name(*recruiter), face_name(f));
    // Who holds the docking position (its front in the face's capture zone, or locked there).
    BodyId holder = kNoBody;
    const FaceLink& l = world.link(rec_body, f);
    if (l.latch != LatchState::open && l.partner != robot) holder = l.partner;
    for (const RobotView& r : robots) {
      if (holder != kNoBody) break;
      if (r.body != robot && !r.in_organism() && world.alignment(r.body, rec_body, f).within_capture) holder = r.body;
    }
    const RobotView* h = holder != kNoBody ? view_of(robots, holder) : nullptr;
    const std::string holder_name = h != nullptr ? h->name : fmt::format("body {}", holder);
    if (expected.event == "heard-recruitment" && holder != kNoBody) {
      return {fmt::format("{} never heard MSG-Recruitment from {}: occluded by {} at the docking position, which "
                          "blocks the face's IR as well as its beacon ({})",
                          who, site, holder_name, did),
              rule::kOcclusion};
    }
    if (observed.rfind("beacon-lost", 0) == 0 && holder != kNoBody) {
      return {fmt::format("{} lost the beacon of {}: occluded by {} at the docking position ({}), where the trace has "
                          "{} {}",
                          who, site, holder_name, did, expected.robot, expected.event),
              rule::kOcclusion};
    }
    if (needs_beacon(expected.event) && holder != kNoBody) {
      const bool lost = observed == "beacon-lost" || observed == "recruitment-gone";
      return {fmt::format("{} {} the beacon: occluded by {} at the docking position of {} ({})", who,
                          lost ? "lost" : "never saw", holder_name, site, did),
              rule::kOcclusion};
    }
    if (expected.event == "recruitment-gone") {
      return {fmt::format("{}: MSG-Recruitment kept coming from {} ({}) and nothing collided with {}", did, site,
                          has(world.beacons(rec_body), f) ? "its beacon lit" : "its beacon off", who),
              rule::kRecruitmentGone};
    }
    if (expected.event == "heard-docking-ready" || expected.event == "lock-closed") {
      // The model's lock closes on nobody (the phantom); physics closes it on whoever is in the capture zone.
      BodyId in_zone = kNoBody;
      for (const RobotView& r : robots) {
        if (!r.in_organism() && world.alignment(r.body, rec_body, f).within_capture) in_zone = r.body;
      }
      if (step.text.find("on no robot") != std::string::npos) {
        if (in_zone != kNoBody) {
          const RobotView* z = view_of(robots, in_zone);
          return {fmt::format("{}: the lock of {} closes on {}, still in its capture zone ({}), where the model's lock "
                              "closes on nobody",
                              did, site, z->name, z->controller->robot().describe()),
                  rule::kStalledKeepsCell};
        }
        return {fmt::format("{}: the lock of {} has no body within the docking tolerance to close on", did, site),
                rule::kLockOnBody};
      }
    }
    if (expected.event == "lock-closed" && observed == "lock-failed") {
      std::string where = "nobody";
      for (const RobotView& r : robots) {
        if (r.in_organism()) continue;
        const Alignment a = world.alignment(r.body, rec_body, f);
        if (a.within_capture) where = fmt::format("{} (gap {:.1f} cm, lateral {:.1f} cm)", r.name, 100 * a.gap_m, 100 * a.lateral_m);
      }
      return {fmt::format("the lock of {} found no body within the docking tolerance (in the capture zone: {})", site,
                          where),
              rule::kLockOnBody};
    }
    if (expected.event == "stalled" && sc.jostle_fault && observed == "lock-sensed") {
      // The replay held its wheels for the jostle (a stall of a robot in Docking); the stall detector
      // counts only wheels asked to turn that do not, and a robot in Docking asks little, then nothing.
      return {fmt::format("{}: the jostle was injected as a stall of {}'s wheels at {}, but its stall detector needs "
                          "3 s of wheels asked to turn that do not, and a robot in Docking creeps in at half the "
                          "aligning speed, then, flush, asks nothing: the lock (2 s) closed on it first",
                          did, expected.robot, site),
              rule::kJostling};
    }
    if (expected.event == "stalled") {
      std::string others;
      for (const RobotView& r : robots) {
        if (r.body == robot || r.in_organism()) continue;
        others += fmt::format("{}{} in {}", others.empty() ? "" : ", ", r.name, r.controller->robot().describe());
      }
      return {fmt::format("{}: nothing stalled {} at {} (the other free robots: {})", did, expected.robot, site,
                          others.empty() ? "none" : others),
              sc.faults.stall ? rule::kStallInDocking : rule::kJostling};
    }
    std::vector<std::string> docked;
    for (const RobotView& r : robots) {
      if (r.in_organism()) docked.push_back(r.name);
    }
    const std::string blocker = g.approach_blocker(*recruiter, *side, docked);
    if (!blocker.empty()) {
      return {fmt::format("{}: {} can never be reached, its approach cell is {}", did, site, blocker), rule::kOpenSite};
    }
    // Another free robot standing on the site's docking or approach cell.
    const Pose c = g.docking_cell(*recruiter, *side), a = g.approach_cell(*recruiter, *side);
    for (const RobotView& r : robots) {
      if (r.body == robot || r.in_organism()) continue;
      const Pose p = world.pose(r.body);
      if (std::hypot(p.x - c.x, p.y - c.y) < kOnCellM || std::hypot(p.x - a.x, p.y - a.y) < kOnCellM) {
        if (needs_beacon(expected.event)) {
          return {fmt::format("{}: {} stands at {}'s {}", did, r.name, site,
                              std::hypot(p.x - c.x, p.y - c.y) < kOnCellM ? "docking cell" : "approach cell"),
                  rule::kBlocking};
        }
      }
    }
    if ((expected.event == "heard-docking-ready" || expected.event == "lock-closed") &&
        observed.rfind("timer-expired", 0) == 0) {
      return {fmt::format("{} at {}: the newcomer's alignment and lock took longer than T_i", did, site),
              rule::kTimerRace};
    }
    if (expected.event == "heard-docking-ready" || expected.event == "lock-closed") {
      return {fmt::format("{} at {}", did, site), rule::kOneBody};
    }
  }
  if (observed == "stalled" && !sc.faults.stall && sc.docking_give_up == model::DockingGiveUp::Off &&
      state.rfind("Recover", 0) == 0) {
    return {fmt::format("{}: the controller's stuck-docking give-up fired (ours: 10 s in Docking without a lock)", did),
            rule::kGiveUp};
  }
  if (observed == "heard-expelling") {
    return {fmt::format("{}: a competitor's MSG-Expelling reached it", did), "none of model.md §3 (the protocol's expelling)"};
  }
  return {did, "none identified"};
}

}  // namespace morphcheck::sim::replay_detail
