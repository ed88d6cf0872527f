#include "morphcheck/sim/experiment.hpp"

#include <cmath>
#include <random>

#include "morphcheck/sim/noise.hpp"

namespace morphcheck::sim {

const char* event_name(ExperimentEvent::Kind k) {
  switch (k) {
    case ExperimentEvent::Kind::SeedChosen: return "seed-chosen";
    case ExperimentEvent::Kind::RobotDocked: return "robot-docked";
    case ExperimentEvent::Kind::ShapeFinished: return "shape-finished";
    case ExperimentEvent::Kind::DisassemblyStarted: return "disassembly-started";
    case ExperimentEvent::Kind::RobotUndocked: return "robot-undocked";
    case ExperimentEvent::Kind::DisassemblyDone: return "disassembly-done";
    case ExperimentEvent::Kind::RobotDied: return "robot-died";
  }
  return "?";
}

namespace {
// Robots start scattered over the arena, at least this far from the socket
// and from each other, so the first seconds are not a pile-up.
constexpr double kSocketClearanceM = 0.5;
constexpr double kRobotClearanceM = 0.2;
constexpr double kWallClearanceM = 0.15;

// The checker's `death` strikes a free robot (faults.hpp); a robot in the
// organism is spared. Everything else goes to the random faults unchanged.
class FreeRobotDeath final : public FaultInjector {
 public:
  FreeRobotDeath(FaultInjector& inner, const std::vector<bool>& in_organism) : inner_(inner), in_organism_(in_organism) {}
  bool drop(const IrMessage& m, BodyId r, std::uint64_t o) override { return inner_.drop(m, r, o); }
  FaceMask crosstalk(const IrMessage& m, BodyId r, FaceMask c) override { return inner_.crosstalk(m, r, c); }
  bool lock_fails(BodyId b, Face f, BodyId p) override { return inner_.lock_fails(b, f, p); }
  bool stalled(BodyId r, std::uint64_t s) override { return inner_.stalled(r, s); }
  bool dead(BodyId r, std::uint64_t s) override {
    if (r < in_organism_.size() && in_organism_[r]) return false;
    return inner_.dead(r, s);
  }

 private:
  FaultInjector& inner_;
  const std::vector<bool>& in_organism_;
};
}  // namespace

Experiment::Experiment(ExperimentConfig config)
    : config_(std::move(config)),
      shapes_(config_.shapes.empty() ? std::vector<organisms::Tree>{config_.target} : config_.shapes),
      shape_rng_(config_.seed ^ 0x54a9e5ull) {
  world_ = std::make_unique<World>(config_.def, config_.seed);
  model::FaceTimerSteps timers;
  timers.inrange_silence = config_.def.inrange_silence_steps;
  shared_.knowledge = model::Knowledge::of(config_.protocol, shapes_, timers);
  shared_.bus = &bus_;
  // The placement has its own stream, so the world's seeded draws are untouched.
  std::mt19937_64 rng(config_.seed ^ 0x5eed5eed5eedull);
  const double half = config_.def.arena_side_m / 2 - kWallClearanceM;
  std::vector<Pose> placed;
  for (int i = 0; i < config_.robots; ++i) {
    Pose p;
    for (int attempt = 0;; ++attempt) {
      p = Pose{uniform(rng, -half, half), uniform(rng, -half, half), uniform(rng, -3.14159, 3.14159)};
      bool ok = std::hypot(p.x, p.y) >= kSocketClearanceM;
      for (const Pose& q : placed) ok = ok && std::hypot(p.x - q.x, p.y - q.y) >= kRobotClearanceM;
      if (ok || attempt > 1000) break;
    }
    placed.push_back(p);
    auto controller = std::make_unique<ProtocolController>(&shared_);
    controllers_.push_back(controller.get());
    world_->add_robot(p, std::move(controller));
  }
  shared_.socket = world_->add_socket(Pose{0.0, 0.0, 0.0});
  bus_.resize(world_->body_count());
  in_organism_.assign(controllers_.size(), false);
  dead_.assign(controllers_.size(), false);
  const FaultRates rates = fault_rates(config_.faults);
  if (rates.any_world) {
    faults_ = std::make_unique<RandomFaults>(rates.world, config_.seed ^ 0xfa017ull);
    free_only_ = std::make_unique<FreeRobotDeath>(*faults_, in_organism_);
    world_->set_fault_injector(free_only_.get());
  }
  bus_.set_loss(rates.bus_loss, config_.seed ^ 0xb05ull);
  start_cycle();
}

Experiment::~Experiment() = default;

// The seed chooses its shape at random (paper s. 5); the draw is the
// environment's, from a stream of its own, so a set of one shape draws
// nothing and the same seed gives the same shapes.
void Experiment::start_cycle() {
  ++cycle_;
  CycleResult c;
  c.cycle = cycle_;
  if (shapes_.size() > 1) {
    c.shape = static_cast<int>(uniform01(shape_rng_) * static_cast<double>(shapes_.size()));
    if (c.shape >= static_cast<int>(shapes_.size())) c.shape = static_cast<int>(shapes_.size()) - 1;
  }
  cycles_.push_back(c);
  shared_.socket_taken = false;
  shared_.seed = kNoBody;
  shared_.shape = c.shape;
  docked_ = 0;
  disassembling_ = false;
  world_->set_socket_beacons(0x0f);
}

int Experiment::shape_size() const {
  return static_cast<int>(shapes_[static_cast<std::size_t>(cycles_.back().shape)].size());
}

void Experiment::emit(ExperimentEvent::Kind k, BodyId robot) {
  ExperimentEvent e{k, world_->time_s(), cycle_, robot, docked_};
  if (k == ExperimentEvent::Kind::SeedChosen || k == ExperimentEvent::Kind::ShapeFinished) e.shape = cycles_.back().shape;
  events_.push_back(e);
  if (on_event_) on_event_(events_.back());
}

ExperimentTotals Experiment::totals() const {
  ExperimentTotals t;
  for (const ProtocolController* c : controllers_) {
    t.dockings += c->counters().dockings;
    t.expellings += c->counters().expellings;
    t.recoveries += c->counters().recoveries;
    t.undockings += c->counters().undockings;
    t.undocked_heard += c->counters().undocked_heard;
    t.children_lost += c->counters().children_lost;
  }
  return t;
}

bool Experiment::step() {
  if (done_) return false;
  // The socket's own signal, while it waits for a seed (not a protocol message).
  const auto period = static_cast<std::uint64_t>(config_.def.recruitment_period_steps);
  if (!shared_.socket_taken && world_->steps() % period == 0) world_->send(shared_.socket, kSocketSignal, 0x0f);
  world_->step();
  bus_.advance();
  observe();
  if (world_->time_s() >= config_.time_limit_s) done_ = true;
  return !done_;
}

void Experiment::observe() {
  CycleResult& c = cycles_.back();
  if (!shared_.socket_taken) {
    for (Face f : kFaces) {
      const FaceLink& l = world_->link(shared_.socket, f);
      if (l.latch == LatchState::closed) {
        shared_.socket_taken = true;
        shared_.seed = l.partner;
        world_->set_socket_beacons(0);
        c.seed_s = world_->time_s();
        break;
      }
    }
  }
  for (BodyId id = 0; id < controllers_.size(); ++id) {
    const bool now = controllers_[id]->robot().in_organism();
    if (now && !in_organism_[id]) {
      ++docked_;
      if (controllers_[id]->is_seed()) {
        emit(ExperimentEvent::Kind::SeedChosen, id);
      } else {
        ++c.dockings;
        if (!c.first_dock_s) c.first_dock_s = world_->time_s();
        emit(ExperimentEvent::Kind::RobotDocked, id);
      }
    }
    if (!now && in_organism_[id]) {
      // The core took it back to the swarm (table 2, #6).
      --docked_;
      ++c.undockings;
      for (Face f : {Face::left, Face::back, Face::right}) {
        if (world_->link(id, f).latch == LatchState::closed) {
          ++c.premature_undockings;
          break;
        }
      }
      emit(ExperimentEvent::Kind::RobotUndocked, id);
    }
    in_organism_[id] = now;
    if (!dead_[id] && world_->dead(id)) {
      dead_[id] = true;
      emit(ExperimentEvent::Kind::RobotDied, id);
    }
  }
  if (!c.finished_s && docked_ >= shape_size()) {
    bool informed = true;
    for (const ProtocolController* p : controllers_) {
      if (p->robot().in_organism() && !p->robot().organism().informed) informed = false;
    }
    if (informed) {
      c.finished_s = world_->time_s();
      emit(ExperimentEvent::Kind::ShapeFinished);
      disassembly_step_ = world_->steps() + static_cast<std::uint64_t>(config_.hold_s / config_.def.control_period_s);
    }
  }
  // Disassembly (section 5): once the shape has been held, "all robots in
  // the organism are switched to state Disassembly" (the environment's
  // decision, as the seed's is). What happens then is the protocol core's:
  // each robot waits for its children's MSG-UnDocked, undocks, backs off
  // and tells its parent, so the organism comes apart leaves first and the
  // seed leaves the socket last. The cycle ends when no robot is left in
  // organism mode; the socket then lights up for the next one.
  if (disassembly_step_ && world_->steps() == *disassembly_step_) {
    emit(ExperimentEvent::Kind::DisassemblyStarted);
    for (BodyId id = 0; id < controllers_.size(); ++id) {
      if (in_organism_[id]) controllers_[id]->order_disassembly();
    }
    disassembly_step_.reset();
    disassembling_ = true;
  }
  if (disassembling_ && docked_ <= 0) {
    docked_ = 0;
    disassembling_ = false;
    c.disassembled_s = world_->time_s();
    emit(ExperimentEvent::Kind::DisassemblyDone);
    if (cycle_ >= config_.cycles) {
      done_ = true;
    } else {
      start_cycle();
    }
  }
}

void Experiment::run(const std::function<void(const ExperimentEvent&)>& on_event,
                     const std::function<void(const Experiment&)>& on_second) {
  on_event_ = on_event;
  const auto per_second = static_cast<std::uint64_t>(std::lround(1.0 / config_.def.control_period_s));
  while (step()) {
    if (on_second && world_->steps() % per_second == 0) on_second(*this);
  }
  on_event_ = nullptr;
}

}  // namespace morphcheck::sim
