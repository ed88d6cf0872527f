#include "spatial_grid.hpp"

#include <algorithm>

namespace morphcheck::sim {

void SpatialGrid::reset(float cell, float half_extent) {
  half_ = half_extent;
  inverse_cell_ = 1.0f / cell;
  side_ = static_cast<int>(std::ceil(2.0f * half_extent / cell));
  if (side_ < 1) side_ = 1;
  start_.assign(static_cast<std::size_t>(side_ * side_) + 1, 0);
}

void SpatialGrid::rebuild(const std::vector<b2Vec2>& centres) {
  // Counting sort of the bodies by cell: two passes, no allocation once warm.
  std::fill(start_.begin(), start_.end(), 0u);
  cell_index_.resize(centres.size());
  for (std::size_t i = 0; i < centres.size(); ++i) {
    const auto c = static_cast<std::uint32_t>(cell_of(centres[i].y) * side_ + cell_of(centres[i].x));
    cell_index_[i] = c;
    ++start_[c + 1];
  }
  for (std::size_t c = 1; c < start_.size(); ++c) start_[c] += start_[c - 1];
  items_.resize(centres.size());
  fill_.assign(start_.begin(), start_.end() - 1);
  for (std::size_t i = 0; i < centres.size(); ++i) items_[fill_[cell_index_[i]]++] = static_cast<std::uint32_t>(i);
}

}  // namespace morphcheck::sim
