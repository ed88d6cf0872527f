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

class AnimationRecorder {
 public:
  /// Keeps one frame every `every_steps` control steps (10: one a second).
  explicit AnimationRecorder(std::uint64_t every_steps = 10) : every_(every_steps) {}

  /// Call after each World::step (and once before the first).
  void capture(const World& world);
  std::size_t frames() const { return frames_.size(); }

  /// The page. Its script writes the number of frames it loaded into
  /// <span id="frame-count">, and sets data-rendered on <body> once it has
  /// drawn the first frame (what the browser test checks).
  std::string html(const std::string& title = "morphcheck simulation") const;
  /// Writes html() to a file; throws std::runtime_error when it cannot.
  void write_html(const std::string& path, const std::string& title = "morphcheck simulation") const;

 private:
  std::uint64_t every_;
  std::vector<WorldSnapshot> frames_;
};

}  // namespace morphcheck::sim
