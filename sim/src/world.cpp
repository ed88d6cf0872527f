#include "morphcheck/sim/world.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "body_geometry.hpp"
#include "docking.hpp"
#include "drive.hpp"
#include "ir_channel.hpp"
#include "morphcheck/sim/noise.hpp"
#include "morphcheck/sim/units.hpp"
#include "robot_shape.hpp"
#include "sensors.hpp"
#include "trajectory_hash.hpp"

namespace morphcheck::sim {

BodyId body_of(const b2Fixture* fixture) {
  const std::uintptr_t tag = const_cast<b2Fixture*>(fixture)->GetBody()->GetUserData().pointer;  // Box2D 2.4 has no const GetUserData
  return tag == 0 ? kNoBody : static_cast<BodyId>(tag - 1);
}

void index_bodies(WorldState& w) {
  w.centres.resize(w.bodies.size());
  for (std::size_t i = 0; i < w.bodies.size(); ++i) w.centres[i] = w.bodies[i].body->GetPosition();
  w.grid.rebuild(w.centres);
}

namespace {

// Grid cells of 25 cm: more than a proximity sensor's reach from a robot's
// centre, so a proximity read looks at 3 x 3 cells.
constexpr double kGridCellM = 0.25;

void build_walls(WorldState& w) {
  b2BodyDef def;
  w.ground = w.world.CreateBody(&def);
  // Walls stand back by the skin compensation, as robots shrink by it
  // (robot_shape.cpp): a robot pressed against a wall sits flush with it.
  const float half = to_units(w.def.arena_side_m) * 0.5f + skin_compensation();
  const float t = to_units(w.def.wall_thickness_m) * 0.5f;
  b2PolygonShape wall;
  wall.SetAsBox(half + 2 * t, t, b2Vec2(0.0f, half + t), 0.0f);
  w.ground->CreateFixture(&wall, 0.0f);
  wall.SetAsBox(half + 2 * t, t, b2Vec2(0.0f, -half - t), 0.0f);
  w.ground->CreateFixture(&wall, 0.0f);
  wall.SetAsBox(t, half, b2Vec2(half + t, 0.0f), 0.0f);
  w.ground->CreateFixture(&wall, 0.0f);
  wall.SetAsBox(t, half, b2Vec2(-half - t, 0.0f), 0.0f);
  w.ground->CreateFixture(&wall, 0.0f);
}

BodyId add_body(WorldState& w, const Pose& pose, bool socket) {
  const BodyId id = static_cast<BodyId>(w.bodies.size());
  b2BodyDef def;
  def.type = socket ? b2_staticBody : b2_dynamicBody;
  def.position = b2Vec2(to_units(pose.x), to_units(pose.y));
  def.angle = static_cast<float>(pose.heading);
  def.userData.pointer = static_cast<std::uintptr_t>(id) + 1;
  BodyRecord r;
  r.body = w.world.CreateBody(&def);
  r.socket = socket;
  const double side = socket ? w.def.socket_side_m : w.def.robot_side_m;
  r.half_side = to_units(side) * 0.5f;
  w.max_body_radius = std::max(w.max_body_radius, bounding_radius(r));
  attach_box(r.body, to_units(side), socket ? 0.0f : static_cast<float>(w.def.robot_mass_kg));
  r.rng.seed(splitmix64(w.seed ^ splitmix64(id)));
  r.state = socket ? "Socket" : "";
  w.bodies.push_back(std::move(r));
  return id;
}

ControlOutput dead_output() { return ControlOutput{{}, 0, {}, {}, "Dead"}; }

}  // namespace

World::World(const SimDef& def, std::uint64_t seed) : state_(std::make_unique<WorldState>()) {
  state_->def = def;
  state_->seed = seed;
  state_->hash = XXH3_createState();
  XXH3_64bits_reset_withSeed(state_->hash, seed);
  build_walls(*state_);
  state_->grid.reset(to_units(kGridCellM), to_units(def.arena_side_m) * 0.5f);
  state_->cos_beacon_detector = cos_half_angle(def.beacon.field_deg);
  state_->cos_beacon_emitter = cos_half_angle(def.beacon_emission_deg);
  state_->cos_ir_emitter = cos_half_angle(def.ir_emission_deg);
  state_->proximity_edge = b2Rot(static_cast<float>(def.proximity.field_deg * 0.5 * 3.14159265358979323846 / 180.0));
}

World::~World() { XXH3_freeState(state_->hash); }

BodyId World::add_robot(const Pose& pose, std::unique_ptr<RobotController> controller) {
  const BodyId id = add_body(*state_, pose, false);
  state_->bodies[id].controller = std::move(controller);
  return id;
}

void World::set_controller(BodyId robot, std::unique_ptr<RobotController> controller) {
  state_->bodies.at(robot).controller = std::move(controller);
}

BodyId World::add_socket(const Pose& pose) {
  if (state_->socket != kNoBody) throw std::logic_error("World::add_socket: the world has a socket already");
  state_->socket = add_body(*state_, pose, true);
  return state_->socket;
}

void World::set_socket_beacons(FaceMask faces) { state_->bodies.at(state_->socket).beacons = faces; }
void World::set_fault_injector(FaultInjector* faults) { state_->faults = faults; }

void World::step() {
  WorldState& w = *state_;
  const std::uint64_t step = w.steps;
  index_bodies(w);
  // What was sent during the last step (or by send() since) is heard now.
  deliver_messages(w);
  const std::vector<BeaconEmitter> emitters = active_beacons(w);
  for (BodyId id = 0; id < w.bodies.size(); ++id) {
    BodyRecord& r = w.bodies[id];
    if (r.socket) continue;
    if (!r.dead && w.fault().dead(id, step)) r.dead = true;
    r.stalled = w.fault().stalled(id, step);
    // Sense. Beacons are those switched on at the previous step.
    SensorReadings& s = r.readings;
    read_proximity(w, id, s);
    read_beacons(w, id, emitters, s);
    s.messages.swap(r.inbox);
    r.inbox.clear();
    s.links = r.links;
    const b2Vec2 v = r.body->GetLinearVelocity();
    s.speed_mps = to_metres(b2Dot(v, r.body->GetWorldVector(b2Vec2(1.0f, 0.0f))));
    s.turn_rate = static_cast<double>(r.body->GetAngularVelocity());
    if (!r.controller && !r.dead) continue;  // driven from outside (set_wheels, send)
    // Control.
    ControlOutput out = r.dead ? dead_output()
                               : r.controller->control(ControlInput{id, step, time_s(), s, w.def, r.rng});
    r.wheels = out.wheels;
    r.beacons = out.beacons;
    r.state = std::move(out.state);
    for (const OutgoingMessage& m : out.messages) send(id, m.kind, m.faces, m.to);
    for (const LatchRequest& l : out.latches) request_latch(w, id, l);
  }
  // Physics.
  const float dt = static_cast<float>(w.def.control_period_s / w.def.physics_substeps);
  for (int i = 0; i < w.def.physics_substeps; ++i) {
    apply_drive(w, dt);
    w.world.Step(dt, w.def.velocity_iterations, w.def.position_iterations);
  }
  advance_latches(w);
  ++w.steps;
  hash_step(w);
}

void World::run_for(double seconds) {
  const auto n = static_cast<std::uint64_t>(std::llround(seconds / state_->def.control_period_s));
  for (std::uint64_t i = 0; i < n; ++i) step();
}

const SimDef& World::def() const { return state_->def; }
double World::time_s() const { return static_cast<double>(state_->steps) * state_->def.control_period_s; }
std::uint64_t World::steps() const { return state_->steps; }
std::size_t World::body_count() const { return state_->bodies.size(); }
bool World::is_socket(BodyId body) const { return state_->bodies.at(body).socket; }
BodyId World::socket() const { return state_->socket; }

Pose World::pose(BodyId body) const {
  const b2Body* b = state_->bodies.at(body).body;
  return Pose{to_metres(b->GetPosition().x), to_metres(b->GetPosition().y),
              wrap_angle(static_cast<double>(b->GetAngle()))};
}

const std::string& World::state(BodyId body) const { return state_->bodies.at(body).state; }
FaceMask World::beacons(BodyId body) const { return state_->bodies.at(body).beacons; }
bool World::dead(BodyId body) const { return state_->bodies.at(body).dead; }
const FaceLink& World::link(BodyId body, Face face) const { return state_->bodies.at(body).links[index(face)]; }

std::vector<DockedPair> World::docked_pairs() const {
  std::vector<DockedPair> pairs;
  for (BodyId id = 0; id < state_->bodies.size(); ++id) {
    const BodyRecord& r = state_->bodies[id];
    for (Face f : kFaces) {
      if (r.joints[index(f)] != nullptr) pairs.push_back({id, f, r.links[index(f)].partner});
    }
  }
  return pairs;
}

const SensorReadings& World::last_readings(BodyId robot) const { return state_->bodies.at(robot).readings; }

SensorReadings World::sense(BodyId robot) {
  SensorReadings s;
  index_bodies(*state_);
  read_proximity(*state_, robot, s);
  read_beacons(*state_, robot, active_beacons(*state_), s);
  s.links = state_->bodies.at(robot).links;
  return s;
}

std::uint64_t World::trajectory_hash() const { return XXH3_64bits_digest(state_->hash); }

Alignment World::alignment(BodyId newcomer, BodyId body, Face face) const {
  return measure_alignment(*state_, newcomer, body, face);
}

void World::set_wheels(BodyId robot, WheelSpeeds wheels) { state_->bodies.at(robot).wheels = wheels; }
void World::set_beacons(BodyId robot, FaceMask faces) { state_->bodies.at(robot).beacons = faces; }

void World::send(BodyId sender, MessageKind kind, FaceMask faces, BodyId to) {
  if (state_->bodies.at(sender).dead) return;
  for (Face f : kFaces) {
    if (has(faces, f)) state_->outbox.push_back(IrMessage{kind, sender, f, to});
  }
}

bool World::weld(BodyId body, Face face, BodyId newcomer) { return weld_now(*state_, body, face, newcomer); }
void World::unweld(BodyId body, Face face) { unweld_now(*state_, body, face); }

}  // namespace morphcheck::sim
