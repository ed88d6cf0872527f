// Exploration speed and memory of the explicit-state engine on fixed
// instances (organism 2, K = 3, IR loss, both strategies; K = 2 without
// faults), in the permissive world (the first checker's instances, state
// for state) and in the exclusive world with bodies (the default). Reported as
// counters: distinct states per second, transitions per second, bytes per
// stored state. Every instance has the fault `jostle` (the knock-out of a
// robot in Docking) and the paper's FSM without the controller's give-up
// (`--docking-give-up off`), so that they stay the instances
// docs/performance.md measured before each left the default. The second argument is the visited set (state_store.hpp):
// store:0 is the default layout (automatic), store:2 the plain table of whole
// states, so the compact set's price in time is measured, not guessed.
// Run a release build:
//   cmake --preset release && cmake --build --preset release
//   build/release/bench/checker_bench --benchmark_repetitions=3 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include "morphcheck/checker/bfs.hpp"
#include "morphcheck/checker/protocol_system.hpp"
#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/resolve.hpp"

namespace {

using namespace morphcheck;

void explore(benchmark::State& state, model::Strategy strategy, const char* shape, int k, const char* faults,
             model::WorldKind world) {
  model::Instance inst;
  inst.world = world;
  inst.target = organisms::resolve_shape(shape).tree;
  inst.protocol.strategy = strategy;
  inst.free_robots = k;
  inst.faults = model::parse_faults(faults);
  inst.docking_give_up = model::DockingGiveUp::Off;
  const model::AbstractModel model(inst);
  const checker::ProtocolSystem system(model);
  checker::CheckDef def;
  def.threads = static_cast<int>(state.range(0));
  def.store = static_cast<checker::StoreKind>(state.range(1));
  def.want_traces = false;
  checker::CheckResult result;
  for (auto _ : state) {
    result = checker::breadth_first_search(system, def);
    benchmark::DoNotOptimize(result.stats.states);
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["states"] = static_cast<double>(result.stats.states);
  state.counters["states_per_s"] =
      benchmark::Counter(static_cast<double>(result.stats.states) * iterations, benchmark::Counter::kIsRate);
  state.counters["transitions_per_s"] =
      benchmark::Counter(static_cast<double>(result.stats.transitions) * iterations, benchmark::Counter::kIsRate);
  state.counters["bytes_per_state"] = result.stats.bytes_per_state;
  state.counters["state_words"] = result.stats.state_words;
}

constexpr auto kSingle = model::Strategy::SingleEntry;
constexpr auto kMultiple = model::Strategy::MultipleEntries;
constexpr auto kPermissive = model::WorldKind::Permissive;
constexpr auto kExclusive = model::WorldKind::Exclusive;

void Organism2SingleK3IrLoss(benchmark::State& s) { explore(s, kSingle, "organism2", 3, "ir-loss,jostle", kPermissive); }
void Organism2MultipleK3IrLoss(benchmark::State& s) { explore(s, kMultiple, "organism2", 3, "ir-loss,jostle", kPermissive); }
void Organism2MultipleK2(benchmark::State& s) { explore(s, kMultiple, "organism2", 2, "jostle", kPermissive); }
void Organism2SingleK3IrLossBodies(benchmark::State& s) { explore(s, kSingle, "organism2", 3, "ir-loss,jostle", kExclusive); }
void Organism2MultipleK2Bodies(benchmark::State& s) { explore(s, kMultiple, "organism2", 2, "jostle", kExclusive); }

// Threads 1 and 2; the default visited set, and the plain one.
void arguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"threads", "store"});
  b->ArgsProduct({{1, 2}, {static_cast<long>(checker::StoreKind::automatic), static_cast<long>(checker::StoreKind::plain)}});
  b->Unit(benchmark::kSecond)->UseRealTime();
}

BENCHMARK(Organism2SingleK3IrLoss)->Apply(arguments);
BENCHMARK(Organism2MultipleK3IrLoss)->Apply(arguments)->Iterations(1);
BENCHMARK(Organism2MultipleK2)->Apply(arguments);
BENCHMARK(Organism2SingleK3IrLossBodies)->Apply(arguments);
BENCHMARK(Organism2MultipleK2Bodies)->Apply(arguments)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
