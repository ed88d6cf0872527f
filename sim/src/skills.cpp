#include "morphcheck/sim/skills.hpp"

#include <algorithm>
#include <cmath>

#include "morphcheck/sim/noise.hpp"

namespace morphcheck::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Tuning of the skills, ours (the Stage controller's own gains are not
// published). Distances in metres, rates in rad/s, times in control steps.
constexpr double kAvoidDistance = 0.06;     // spin away from anything nearer ahead
constexpr double kSpinRate = 1.2;
constexpr int kMinAvoidSteps = 5;
constexpr int kMaxAvoidSteps = 20;
constexpr double kRandomTurnChance = 0.04;  // per step, while wandering freely
constexpr int kMaxRandomTurnSteps = 15;
constexpr double kBearingGain = 1.5;
constexpr double kImbalanceGain = 1.2;
constexpr double kSeenThreshold = 0.02;     // beacon intensity that counts as seen
constexpr double kReliableSum = 0.1;        // both front detectors together: steer on their imbalance
constexpr double kLean = 0.2;
constexpr double kCloseInDistance = 0.025;  // below this the beacon LEDs miss the detectors
constexpr double kDockDistance = 0.01;      // in position: send DockingReady (the lock captures at 3 cm)
constexpr double kSquareGain = 8.0;         // rad/s per metre of front proximity difference
constexpr double kFlushDistance = 0.003;  // stop pushing: the lock pulls the rest

std::size_t at(Face f, int side) { return static_cast<std::size_t>(sensor_index(f, side)); }

double front_left_beacon(const SensorReadings& s) { return s.beacon[at(Face::front, 1)]; }
double front_right_beacon(const SensorReadings& s) { return s.beacon[at(Face::front, 0)]; }

/// Turn rate that squares the front face to a flat obstacle: the two front
/// proximity sensors read alike.
double squaring_turn(const SensorReadings& s) {
  const double left = s.proximity[at(Face::front, 1)];
  const double right = s.proximity[at(Face::front, 0)];
  return std::clamp(kSquareGain * (right - left), -0.5, 0.5);
}

}  // namespace

WheelSpeeds differential(double speed_mps, double turn_rate, const SimDef& def) {
  const double half_difference = 0.5 * turn_rate * def.wheel_base_m;
  return WheelSpeeds{speed_mps - half_difference, speed_mps + half_difference};
}

double nearest_ahead(const SensorReadings& s) {
  return std::min({s.proximity[at(Face::front, 0)], s.proximity[at(Face::front, 1)],
                   s.proximity[at(Face::left, 0)], s.proximity[at(Face::right, 1)]});
}

WheelSpeeds RandomWalk::step(const SensorReadings& s, const SimDef& def, std::mt19937_64& rng) {
  const double ahead = nearest_ahead(s);
  if (ahead < kAvoidDistance && !avoiding_) {
    // Spin away from the nearer side, for a random while.
    const double left = std::min(s.proximity[at(Face::front, 1)], s.proximity[at(Face::left, 0)]);
    const double right = std::min(s.proximity[at(Face::front, 0)], s.proximity[at(Face::right, 1)]);
    turn_rate_ = left < right ? -kSpinRate : kSpinRate;
    turn_steps_left_ = kMinAvoidSteps + static_cast<int>(uniform01(rng) * (kMaxAvoidSteps - kMinAvoidSteps));
    avoiding_ = true;
  }
  if (turn_steps_left_ > 0) {
    --turn_steps_left_;
    const double speed = avoiding_ ? 0.0 : def.wander_speed_mps;
    if (turn_steps_left_ == 0) avoiding_ = false;
    return differential(speed, turn_rate_, def);
  }
  avoiding_ = false;
  if (uniform01(rng) < kRandomTurnChance) {
    turn_rate_ = uniform(rng, -1.0, 1.0);
    turn_steps_left_ = 1 + static_cast<int>(uniform01(rng) * kMaxRandomTurnSteps);
  }
  return differential(def.wander_speed_mps, 0.0, def);
}

WheelSpeeds head_for_bearing(double bearing, double speed_mps, const SimDef& def) {
  const double turn = std::clamp(kBearingGain * bearing, -kSpinRate, kSpinRate);
  const double forward = std::abs(bearing) < kPi / 2 ? speed_mps * std::cos(bearing) : 0.0;
  return differential(forward, turn, def);
}

AlignCommand align_to_beacon(const SensorReadings& s, const SimDef& def) {
  AlignCommand c;
  c.front_distance_m = std::min(s.proximity[at(Face::front, 0)], s.proximity[at(Face::front, 1)]);
  const double left = front_left_beacon(s);
  const double right = front_right_beacon(s);
  const auto strongest = std::max_element(s.beacon.begin(), s.beacon.end());
  c.beacon_seen = *strongest >= kSeenThreshold;

  if (c.front_distance_m < kCloseInDistance) {
    // Closing in on proximity: square up and creep to dock distance.
    c.beacon_seen = c.beacon_seen || left + right > 0.0;
    const double turn = squaring_turn(s);
    c.in_position = c.front_distance_m <= kDockDistance && std::abs(turn) < 0.25;
    const double speed = c.in_position ? 0.0 : 0.5 * def.align_speed_mps;
    c.wheels = differential(speed, turn, def);
    return c;
  }
  if (left + right >= kReliableSum) {
    c.imbalance = (left - right) / (left + right);
    const double speed = def.align_speed_mps * std::max(0.25, 1.0 - 2.0 * std::abs(c.imbalance));
    c.wheels = differential(speed, kImbalanceGain * c.imbalance, def);
    return c;
  }
  if (c.beacon_seen) {
    const int sensor = static_cast<int>(strongest - s.beacon.begin());
    const auto face = static_cast<Face>(sensor / kSensorsPerFace);
    if (face == Face::front) {
      // At the edge of the range the readings are mostly noise: keep going
      // in, leaning a little towards the stronger side.
      c.wheels = differential(def.align_speed_mps, left > right ? kLean : -kLean, def);
    } else {
      // Seen on another face only: turn on the spot towards that face.
      c.wheels = differential(0.0, face == Face::right ? -kSpinRate : kSpinRate, def);
    }
    return c;
  }
  return c;  // nothing seen: stand still, the controller decides (beacon lost)
}

WheelSpeeds docking_approach(const SensorReadings& s, const SimDef& def) {
  const double front = std::min(s.proximity[at(Face::front, 0)], s.proximity[at(Face::front, 1)]);
  if (front <= kFlushDistance) return WheelSpeeds{};
  return differential(0.5 * def.align_speed_mps, squaring_turn(s), def);
}

bool StallDetector::update(const WheelSpeeds& commanded, const SensorReadings& s, int patience) {
  const double asked = 0.5 * (commanded.left_mps + commanded.right_mps);
  const bool stuck = std::abs(asked) > 0.005 && std::abs(s.speed_mps) < 0.2 * std::abs(asked);
  stuck_steps_ = stuck ? stuck_steps_ + 1 : 0;
  return stuck_steps_ >= patience;
}

void BackOff::start(const SimDef& def, double distance_m) {
  steps_left_ = static_cast<int>(std::lround(distance_m / def.wander_speed_mps / def.control_period_s));
}

WheelSpeeds BackOff::step(const SimDef& def) {
  if (steps_left_ == 0) return WheelSpeeds{};
  --steps_left_;
  return differential(-def.wander_speed_mps, 0.0, def);
}

void Recover::start(const SimDef& def, std::mt19937_64& rng) {
  back_steps_left_ = 20;  // 20 steps back at the wandering speed: 5 cm
  const double angle = uniform(rng, kPi / 2, kPi) * (uniform01(rng) < 0.5 ? -1.0 : 1.0);
  turn_rate_ = angle > 0 ? kSpinRate : -kSpinRate;
  turn_steps_left_ = static_cast<int>(std::lround(std::abs(angle) / kSpinRate / def.control_period_s));
}

WheelSpeeds Recover::step(const SimDef& def) {
  if (back_steps_left_ > 0) {
    --back_steps_left_;
    return differential(-def.wander_speed_mps, 0.0, def);
  }
  if (turn_steps_left_ > 0) {
    --turn_steps_left_;
    return differential(0.0, turn_rate_, def);
  }
  return WheelSpeeds{};
}

}  // namespace morphcheck::sim
