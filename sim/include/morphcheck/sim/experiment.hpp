#pragma once
// The paper's experiment (section 5) on Box2D: a swarm of protocol
// controllers in the arena, the power socket at its centre whose signal makes
// the first robot to dock onto it the seed, assembly of the target shape by
// either strategy, then disassembly and the socket's next cycle. It owns the
// world, the controllers and the bus between welded robots; it watches the
// robots' facades to report events, and decides no protocol step itself.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "morphcheck/model/faults.hpp"
#include "morphcheck/model/protocol.hpp"
#include "morphcheck/organisms/tree.hpp"
#include "morphcheck/sim/fault_rates.hpp"
#include "morphcheck/sim/protocol_controller.hpp"
#include "morphcheck/sim/world.hpp"

namespace morphcheck::sim {

struct ExperimentConfig {
  organisms::Tree target;               // the shape, every cycle, when `shapes` is empty
  /// The set of pre-defined shapes each cycle's seed chooses one of at
  /// random (paper s. 5), drawn from the run's seeded stream; empty: target.
  std::vector<organisms::Tree> shapes;
  model::ProtocolDef protocol;
  int robots = 40;
  std::uint64_t seed = 1;
  int cycles = 1;
  double time_limit_s = 3.0 * 3600.0;   // simulated, over all cycles
  model::FaultSet faults;
  SimDef def = default_sim_def();
  double hold_s = 10.0;                 // the finished shape is held this long before disassembly
};

struct ExperimentEvent {
  enum class Kind : std::uint8_t {
    SeedChosen, RobotDocked, ShapeFinished, DisassemblyStarted, RobotUndocked, DisassemblyDone, RobotDied
  };
  Kind kind = Kind::SeedChosen;
  double time_s = 0.0;
  int cycle = 0;
  BodyId robot = kNoBody;
  int docked = 0;   // robots in the organism after the event
  int shape = -1;   // SeedChosen, ShapeFinished: the cycle's shape (index into the experiment's shapes)
};
const char* event_name(ExperimentEvent::Kind k);

struct CycleResult {
  int cycle = 0;
  int shape = 0;                         // index into the experiment's shapes()
  std::optional<double> seed_s;          // the seed docked onto the socket
  std::optional<double> first_dock_s;    // the first robot docked onto the seed
  std::optional<double> finished_s;      // every robot of the shape docked and informed
  std::optional<double> disassembled_s;
  int dockings = 0;
  int undockings = 0;                    // robots the core took back to the swarm in this cycle's disassembly
  /// ... of which with a robot still welded to their back, left or right:
  /// the core let a robot go before its children (a fact of the world the
  /// experiment observes, not a rule it applies).
  int premature_undockings = 0;
  /// Completion time as the paper measures it: from the seed's docking to the end.
  std::optional<double> completion_s() const {
    if (!seed_s || !finished_s) return std::nullopt;
    return *finished_s - *seed_s;
  }
};

struct ExperimentTotals {
  int dockings = 0;
  int expellings = 0;
  int recoveries = 0;
  int undockings = 0;
  int undocked_heard = 0;   // faces freed by a child's MSG-UnDocked
  int children_lost = 0;    // hardened: faces freed by T_u
};

class Experiment {
 public:
  explicit Experiment(ExperimentConfig config);
  ~Experiment();

  /// One control step. False once every cycle has finished or time is up.
  bool step();
  /// Runs to the end; on_event is called as events happen.
  void run(const std::function<void(const ExperimentEvent&)>& on_event = {},
           const std::function<void(const Experiment&)>& on_second = {});

  World& world() { return *world_; }
  const World& world() const { return *world_; }
  const ExperimentConfig& config() const { return config_; }
  /// The shapes cycles choose from: config().shapes, or config().target alone.
  const std::vector<organisms::Tree>& shapes() const { return shapes_; }
  const std::vector<ExperimentEvent>& events() const { return events_; }
  const std::vector<CycleResult>& cycles() const { return cycles_; }
  ExperimentTotals totals() const;
  bool done() const { return done_; }
  int cycle() const { return cycle_; }
  int docked() const { return docked_; }
  const ProtocolController& controller(BodyId robot) const { return *controllers_.at(robot); }

 private:
  void emit(ExperimentEvent::Kind k, BodyId robot = kNoBody);
  void start_cycle();
  void observe();

  int shape_size() const;

  ExperimentConfig config_;
  std::vector<organisms::Tree> shapes_;
  std::mt19937_64 shape_rng_;                       // the cycles' shape choices: their own stream
  std::unique_ptr<World> world_;
  std::unique_ptr<RandomFaults> faults_;
  std::unique_ptr<FaultInjector> free_only_;   // death strikes free robots only, as in the checker
  Bus bus_;
  ProtocolController::Shared shared_;
  std::vector<ProtocolController*> controllers_;   // owned by the world
  std::vector<bool> in_organism_;
  std::vector<bool> dead_;
  std::vector<ExperimentEvent> events_;
  std::vector<CycleResult> cycles_;
  std::size_t reported_ = 0;
  int cycle_ = 0;
  int docked_ = 0;
  bool done_ = false;
  std::optional<std::uint64_t> disassembly_step_;   // step at which the organism is switched to Disassembly
  bool disassembling_ = false;
  std::function<void(const ExperimentEvent&)> on_event_;
};

}  // namespace morphcheck::sim
