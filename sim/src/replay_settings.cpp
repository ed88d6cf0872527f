// What the replay may choose, and what it derives from the simulation's
// parameters: the free robots' placements, the controller's settings, the
// longest the channel may hold a message, and the deadlock window. The
// scheduler tries a small deterministic set of runs, the plain ones first
// (the controller as `simulate` runs it), then those with a setting the
// trace's model needs and `simulate` does not have, named in the outcome.
// A miss is reported from the run that followed the trace furthest.
#include <algorithm>
#include <optional>

#include <fmt/format.h>

#include "morphcheck/sim/protocol_controller.hpp"
#include "morphcheck/sim/animation.hpp"
#include "morphcheck/sim/replay.hpp"

namespace morphcheck::sim {

namespace {
constexpr int kPlacements = 3;
constexpr const char* kGiveUpOff = "controller: stuck-docking give-up off (the model's Docking has no give-up)";
}  // namespace

ReplayPlacement replay_placement(int index) {
  ReplayPlacement p;
  p.index = index;
  switch (index % kPlacements) {
    case 1: p.distance_factor = 0.625; break;
    case 2:
      p.lead_steps = 1;
      p.mirrored = true;
      break;
    default: break;
  }
  return p;
}

std::string describe(const ReplayPlacement& p) {
  return fmt::format("placement {}: {:.0f} cm in front of its face{}, switched on {}", p.index, 16.0 * p.distance_factor,
                     p.mirrored ? ", competitors on the other side first" : "",
                     p.lead_steps == 0 ? "when its first step is next"
                                       : fmt::format("{} trace step(s) before its first", p.lead_steps));
}

int ir_latency_steps(const SimDef&) {
  // World::step delivers the outbox at the end of the control step that
  // filled it (ir_channel.cpp's deliver_messages); the receiver reads its
  // inbox at its next control call. One period, for every message.
  return 1;
}

double deadlock_window_s(const SimDef& def, const model::ProtocolDef& protocol, const model::FaceTimerSteps& timers,
                         bool docking_give_up) {
  using T = ControllerTimers;
  const bool hardened = protocol.variant == model::Variant::Hardened;
  const int longest = std::max({timers.inrange_silence, hardened ? timers.grant_lapse : 0,
                                hardened ? T::child_gone_steps : 0,
                                T::recruitment_gone_periods * def.recruitment_period_steps, T::beacon_lost_steps,
                                T::socket_forget_steps, docking_give_up ? T::docking_stuck_factor * def.docking_steps : 0});
  const double margin_s = def.beacon.range_m / def.align_speed_mps +
                          (def.docking_steps + 2 * def.recruitment_period_steps) * def.control_period_s;
  return longest * def.control_period_s + margin_s;
}

ReplayResult replay(const ReplayScenario& scenario, const ReplayOptions& options) {
  std::vector<ReplayControl> controls{ReplayControl{}};
  // The model's Docking leaves only by the lock or by a stall, a fault the
  // trace's model may not have; our controller gives up after 10 s.
  if (options.named_settings && !scenario.faults.stall) controls.push_back(ReplayControl{false});
  const int placements = std::max(1, options.placements);
  std::optional<ReplayResult> first;
  // The animation shows the run reported, not every attempt one after another.
  std::optional<AnimationRecorder> first_frames;
  int attempts = 0;
  for (const ReplayControl& control : controls) {
    for (int p = 0; p < placements; ++p) {
      ReplayOptions o = options;
      std::optional<AnimationRecorder> frames;
      if (options.animation != nullptr) {
        frames = *options.animation;
        frames->clear_frames();
        o.animation = &*frames;
      }
      ReplayResult r = replay_once(scenario, o, replay_placement(p), control);
      ++attempts;
      if (!control.docking_give_up) r.settings.insert(r.settings.begin(), kGiveUpOff);
      r.attempts = attempts;
      if ((r.outcome == ReplayOutcome::error && !first) || r.outcome == ReplayOutcome::reproduced) {
        if (frames) *options.animation = std::move(*frames);
        return r;
      }
      // A miss: the run that followed the trace furthest (the earliest of equals) says where physics left it.
      if (!first || r.steps_followed > first->steps_followed) {
        first = std::move(r);
        first_frames = std::move(frames);
      }
    }
  }
  first->attempts = attempts;
  if (first_frames) *options.animation = std::move(*first_frames);
  return *first;
}

}  // namespace morphcheck::sim
