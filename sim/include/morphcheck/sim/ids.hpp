#pragma once
#include <cstdint>
#include <limits>

namespace morphcheck::sim {

/// A body of the world: robots are numbered from 0 in the order they were
/// added; the socket is a body too (World::socket()).
using BodyId = std::uint32_t;
inline constexpr BodyId kNoBody = std::numeric_limits<BodyId>::max();

}  // namespace morphcheck::sim
