// The side sensors against the geometry the paper and the calibration table
// give: beacon detectors reach 25 cm, proximity 11.5 cm, and bodies occlude.
#include <gtest/gtest.h>

#include <algorithm>

#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kSide = 0.08;

std::size_t front(int side) { return static_cast<std::size_t>(sensor_index(Face::front, side)); }

// A recruiter at the origin facing +x with its beacon on its back face
// (pointing -x), and a robot facing it whose front is `gap` metres away.
struct BeaconScene {
  explicit BeaconScene(double gap) : world(default_sim_def(), 1) {
    recruiter = world.add_robot(Pose{0.0, 0.0, 0.0});
    world.set_beacons(recruiter, bit(Face::back));
    newcomer = world.add_robot(Pose{-(kSide + gap), 0.0, 0.0});
  }
  World world;
  BodyId recruiter;
  BodyId newcomer;
};

TEST(BeaconDetectors, SeeABeaconAt20cm) {
  BeaconScene scene(0.20);
  const SensorReadings s = scene.world.sense(scene.newcomer);
  EXPECT_GT(s.beacon[front(0)], 0.05);
  EXPECT_GT(s.beacon[front(1)], 0.05);
  // Head on, the two front detectors read alike (noise only).
  EXPECT_NEAR(s.beacon[front(0)], s.beacon[front(1)], 0.1);
  // The detectors on the other faces look away from it.
  for (Face f : {Face::back}) {
    EXPECT_EQ(s.beacon[static_cast<std::size_t>(sensor_index(f, 0))], 0.0);
    EXPECT_EQ(s.beacon[static_cast<std::size_t>(sensor_index(f, 1))], 0.0);
  }
}

TEST(BeaconDetectors, DoNotSeeABeaconAt30cm) {
  BeaconScene scene(0.30);
  const SensorReadings s = scene.world.sense(scene.newcomer);
  EXPECT_EQ(*std::max_element(s.beacon.begin(), s.beacon.end()), 0.0);
}

TEST(BeaconDetectors, ABeaconOffToTheLeftIsStrongerOnTheLeftDetector) {
  World world(default_sim_def(), 1);
  const BodyId recruiter = world.add_robot(Pose{0.0, 0.0, 0.0});
  world.set_beacons(recruiter, bit(Face::back));
  // Facing the beacon but turned 20 degrees clockwise: the beacon is to the left.
  const BodyId newcomer = world.add_robot(Pose{-0.2, 0.0, -20.0 * kPi / 180.0});
  const SensorReadings s = world.sense(newcomer);
  EXPECT_GT(s.beacon[front(1)], s.beacon[front(0)]);
}

TEST(BeaconDetectors, ARobotInBetweenOccludesTheBeacon) {
  BeaconScene scene(0.20);
  scene.world.add_robot(Pose{-0.04 - 0.10, 0.0, kPi / 2});  // halfway, in the line of sight
  const SensorReadings s = scene.world.sense(scene.newcomer);
  EXPECT_EQ(*std::max_element(s.beacon.begin(), s.beacon.end()), 0.0);
}

TEST(BeaconDetectors, TheSocketEmitsABeacon) {
  World world(default_sim_def(), 1);
  world.add_socket(Pose{0.0, 0.0, 0.0});
  world.set_socket_beacons(bit(Face::left));  // faces +y
  const BodyId robot = world.add_robot(Pose{0.0, 0.2, -kPi / 2});  // facing the socket
  const SensorReadings s = world.sense(robot);
  EXPECT_GT(s.beacon[front(0)], 0.05);
}

TEST(ProximitySensors, MeasureTheDistanceToARobotAhead) {
  World world(default_sim_def(), 1);
  const BodyId a = world.add_robot(Pose{0.0, 0.0, 0.0});
  world.add_robot(Pose{0.08 + 0.05, 0.0, 0.0});  // 5 cm ahead, face to face
  const SensorReadings s = world.sense(a);
  EXPECT_NEAR(s.proximity[front(0)], 0.05, 0.012);  // noise sd 3 mm
  EXPECT_NEAR(s.proximity[front(1)], 0.05, 0.012);
  const std::size_t back0 = static_cast<std::size_t>(sensor_index(Face::back, 0));
  EXPECT_EQ(s.proximity[back0], default_sim_def().proximity.range_m);
}

TEST(ProximitySensors, SeeNothingBeyondTheirRange) {
  World world(default_sim_def(), 1);
  const BodyId a = world.add_robot(Pose{0.0, 0.0, 0.0});
  world.add_robot(Pose{0.08 + 0.13, 0.0, 0.0});  // 13 cm: beyond 11.5 cm
  const SensorReadings s = world.sense(a);
  EXPECT_EQ(*std::min_element(s.proximity.begin(), s.proximity.end()), default_sim_def().proximity.range_m);
}

TEST(ProximitySensors, SeeTheArenaWall) {
  World world(default_sim_def(), 1);
  const BodyId a = world.add_robot(Pose{4.0 - 0.04 - 0.06, 0.0, 0.0});  // front 6 cm from the east wall
  const SensorReadings s = world.sense(a);
  EXPECT_NEAR(s.proximity[front(0)], 0.06, 0.012);
}

}  // namespace
}  // namespace morphcheck::sim
