#pragma once
// A uniform grid of body centres, rebuilt once per control step, so that
// sensors and the IR channel find the few bodies near a point in a handful
// of cells, instead of asking Box2D's tree (a 40-robot step made 40 tree
// queries for proximity alone: a fifth of the step, docs/performance.md).
#include <box2d/box2d.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "morphcheck/sim/ids.hpp"

namespace morphcheck::sim {

class SpatialGrid {
 public:
  /// cell: cell side in units; half_extent: the grid covers [-h, h]^2
  /// (bodies outside fall into the border cells).
  void reset(float cell, float half_extent);
  void rebuild(const std::vector<b2Vec2>& centres);

  /// Calls f(BodyId) for every body whose centre's cell overlaps the box
  /// p +- r; the caller checks the exact distance.
  template <class F>
  void for_each_near(b2Vec2 p, float r, F&& f) const {
    const int x0 = cell_of(p.x - r);
    const int x1 = cell_of(p.x + r);
    const int y0 = cell_of(p.y - r);
    const int y1 = cell_of(p.y + r);
    for (int y = y0; y <= y1; ++y) {
      for (int x = x0; x <= x1; ++x) {
        const auto c = static_cast<std::size_t>(y * side_ + x);
        for (std::uint32_t i = start_[c]; i < start_[c + 1]; ++i) f(static_cast<BodyId>(items_[i]));
      }
    }
  }

 private:
  int cell_of(float coordinate) const {
    const int i = static_cast<int>(std::floor((coordinate + half_) * inverse_cell_));
    return i < 0 ? 0 : (i >= side_ ? side_ - 1 : i);
  }

  float half_ = 0.0f;
  float inverse_cell_ = 1.0f;
  int side_ = 1;
  std::vector<std::uint32_t> start_;   // cell c holds items_[start_[c] .. start_[c+1])
  std::vector<std::uint32_t> items_;
  std::vector<std::uint32_t> cell_index_;
  std::vector<std::uint32_t> fill_;
};

}  // namespace morphcheck::sim
