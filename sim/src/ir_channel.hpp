#pragma once
#include "world_state.hpp"

namespace morphcheck::sim {

/// Delivers every queued message to the robots that hear it, into their
/// inboxes, and empties the queue.
void deliver_messages(WorldState& w);

/// The receiving channels (faces) whose field holds a bearing in the
/// receiver's frame: one, or two adjacent ones where the fields overlap.
FaceMask channels_for_bearing(double bearing, double field_deg);

/// The mean direction of a set of channels, in the receiver's frame.
double bearing_of_channels(FaceMask channels);

}  // namespace morphcheck::sim
