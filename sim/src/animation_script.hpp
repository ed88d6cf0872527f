#pragma once
// Internal to sim: the animation page's player (animation.cpp writes the
// page around it).
namespace morphcheck::sim::detail {

/// The player: it reads the page's `run-data` JSON and draws into #arena.
/// What the page reports for tests: <span id="frame-count"> (frames
/// loaded), <body data-rendered> (bodies drawn, once the first frame is),
/// <body data-time> and <body data-frame> (the frame shown).
extern const char* const kAnimationScript;

}  // namespace morphcheck::sim::detail
