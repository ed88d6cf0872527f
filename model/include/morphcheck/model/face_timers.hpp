#pragma once
// A recruiting face's timers as rules of the core: which timer a face runs in
// which state, which events restart it, and what it fires when it runs out.
// The paper's T_i silences MSG-Recruitment after MSG-InRange (Algorithm 2,
// lines 15-17: "pause MSG-Recruitment, (re)start T_i"); the hardened T_g
// lapses a reservation whose grantee has gone silent. The abstract model
// offers the expiry as an event whenever the face is in the timed state (it
// has no clock); the robot facade (robot.hpp) counts the timers down, one
// tick per control period, so a controller only supplies the ticks.

#include <cstdint>
#include <string_view>

#include "morphcheck/model/protocol.hpp"
#include "morphcheck/model/recruiter.hpp"

namespace morphcheck::model {

enum class FaceTimer : std::uint8_t {
  None,
  InRangeSilence,  // paper T_i: while the face is Paused
  GrantLapse,      // hardened T_g: while the face is Reserved and the grantee says nothing
};
std::string_view to_string(FaceTimer t);

/// How long each timer runs, in control periods.
struct FaceTimerSteps {
  int inrange_silence = 150;   // T_i, Stage 2012 (the calibration table of issue 8)
  int grant_lapse = 300;       // T_g, 30 s (ours)
  int of(FaceTimer t) const;
};

/// The timer a face in this state runs.
FaceTimer face_timer(const ProtocolDef& def, const Face& face);

/// Whether an event on a face in a timed state starts its timer again, the
/// face staying in that state: `paper` restarts T_i on every MSG-InRange
/// heard while paused; `hardened` restarts T_g on every message from the
/// grantee (its repeated MSG-InRange, MSG-DockingReady or MSG-Release).
/// Entering a timed state always starts its timer (the facade sees that).
bool restarts_timer(const ProtocolDef& def, const Face& before, FaceEvent event, const FaceInput& input);

/// The face event a timer fires when it runs out.
FaceEvent expiry_event(FaceTimer t);

}  // namespace morphcheck::model
