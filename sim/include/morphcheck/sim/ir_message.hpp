#pragma once
// What travels on the IR communication channel. The simulation does not know
// what a kind means: the protocol controller gives each of its message tokens
// (MSG-Recruitment, MSG-InRange, ...) a number.
#include <cstdint>

#include "morphcheck/sim/faces.hpp"
#include "morphcheck/sim/ids.hpp"

namespace morphcheck::sim {

using MessageKind = std::uint8_t;  // the paper's 1-byte message tokens

/// A message as it was sent.
struct IrMessage {
  MessageKind kind = 0;
  BodyId sender = kNoBody;
  Face face = Face::front;     // the sender's face whose LED sent it
  /// The robot it is addressed to (hardened MSG-Grant and the release
  /// acknowledgement), or kNoBody for everyone who hears it. Every robot in
  /// reach still hears it; the address only tells it whether it is meant.
  BodyId to = kNoBody;
};

/// A message as one robot heard it: on which of its channels (faces).
struct HeardMessage {
  IrMessage message;
  FaceMask channels = 0;       // one face, or two adjacent ones
  double bearing = 0.0;        // radians in the receiver's frame: mean direction of the channels
};

/// A send request from a controller: the message goes out of every face in faces.
struct OutgoingMessage {
  MessageKind kind = 0;
  FaceMask faces = 0;
  BodyId to = kNoBody;         // the addressee, or kNoBody
};

}  // namespace morphcheck::sim
