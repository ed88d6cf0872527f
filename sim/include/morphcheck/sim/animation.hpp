#pragma once
// Records a run and writes it as one self-contained HTML page (no network,
// no files beside it) that plays it back: robots coloured by state, docking
// joints, the socket, lit beacons, a time slider and a play button.
#include <cstdint>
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

class AnimationRecorder {
 public:
  /// Keeps one frame every `every_steps` control steps (10: one a second).
  explicit AnimationRecorder(std::uint64_t every_steps = 10) : every_(every_steps) {}

  /// Call after each World::step (and once before the first).
  void capture(const World& world);
  std::size_t frames() const { return frames_.size(); }
  /// Marks for the slider; the page lists them and jumps to one on a click.
  void set_marks(std::vector<AnimationMark> marks) { marks_ = std::move(marks); }

  /// The page. Its script writes the number of frames it loaded into
  /// <span id="frame-count">, and sets data-rendered on <body> once it has
  /// drawn the first frame (what the browser test checks).
  std::string html(const std::string& title = "morphcheck simulation") const;
  /// Writes html() to a file; throws std::runtime_error when it cannot.
  void write_html(const std::string& path, const std::string& title = "morphcheck simulation") const;

 private:
  std::uint64_t every_;
  std::vector<WorldSnapshot> frames_;
  std::vector<AnimationMark> marks_;
};

}  // namespace morphcheck::sim
