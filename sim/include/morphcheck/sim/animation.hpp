#pragma once
// Records a run and writes it as one self-contained HTML page (no network,
// no files beside it) that plays it back: robots coloured by state, docking
// joints, the socket, lit beacons, a time slider and a play button.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "morphcheck/sim/snapshot.hpp"
#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {

/// A moment to mark on the page's time slider (the replay: a trace step
/// followed, a message lost), with the bodies it concerns, drawn
/// highlighted while the slider is at or just after it.
struct AnimationMark {
  double time_s = 0.0;
  std::string label;
  std::vector<BodyId> bodies;
  bool loss = false;   // a message lost: drawn in red
};

/// What the page says above the picture and where it opens (the replay:
/// its outcome, the step where the run diverged, the world rule).
struct AnimationSummary {
  std::string outcome;              // a heading, e.g. "not reproduced"; empty: none
  std::vector<std::string> facts;   // one line each
  std::optional<double> focus_s;    // the moment the page opens on; none: the last frame
  std::string focus_label;          // what happens then, on the slider's purple tick
  std::string chart_svg;            // an <svg> element shown below the picture (the trace's chart)
};

class AnimationRecorder {
 public:
  /// Keeps one frame every `every_steps` control steps (10: one a second).
  /// A fixed interval of simulated time, whatever the run's length: the
  /// page says it, and `#t=` lands within one interval of any time.
  explicit AnimationRecorder(std::uint64_t every_steps = 10) : every_(every_steps) {}

  /// Call after each World::step (and once before the first).
  void capture(const World& world);
  std::size_t frames() const { return frames_.size(); }
  /// Marks for the slider; the page lists them and jumps to one on a click.
  void set_marks(std::vector<AnimationMark> marks) { marks_ = std::move(marks); }
  void set_summary(AnimationSummary summary) { summary_ = std::move(summary); }
  /// Forgets the frames (a replay keeps only its reported attempt's).
  void clear_frames() { frames_.clear(); }

  /// The page. Its script writes the number of frames it loaded into
  /// <span id="frame-count">, sets data-rendered on <body> once it has
  /// drawn the first frame, and data-time (s, one decimal) and data-frame
  /// to the frame shown (what the browser tests check).
  std::string html(const std::string& title = "morphcheck simulation") const;
  /// Writes html() to a file; throws std::runtime_error when it cannot.
  void write_html(const std::string& path, const std::string& title = "morphcheck simulation") const;

 private:
  std::uint64_t every_;
  std::vector<WorldSnapshot> frames_;
  std::vector<AnimationMark> marks_;
  AnimationSummary summary_;
};

}  // namespace morphcheck::sim
