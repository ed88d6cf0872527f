// How fast the Box2D world runs: robots random-walking in the 8 m arena with
// every sensor read at the control rate (16 side sensors each, the beacons of
// one robot in eight, and an IR message from each robot every 10 steps, as a
// recruiting face sends MSG-Recruitment). The figure that matters is
// simulated seconds per wall second (sim_s/s); docs/performance.md records it.
// BM_Experiment runs the paper's experiment (organism 2, 40 protocol
// controllers) without and with the conformance monitor: the ratio of the
// two rates is the monitor's cost.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include "morphcheck/organisms/resolve.hpp"
#include "morphcheck/sim/conformance.hpp"
#include "morphcheck/sim/experiment.hpp"
#include "morphcheck/sim/noise.hpp"
#include "morphcheck/sim/wanderer.hpp"
#include "morphcheck/sim/world.hpp"

namespace {

using namespace morphcheck::sim;

/// n robots at distinct random cells of a 20 cm grid, random headings.
void populate(World& world, int n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<int, int>> cells;
  for (int i = -18; i <= 18; ++i) {
    for (int j = -18; j <= 18; ++j) cells.emplace_back(i, j);
  }
  for (std::size_t i = cells.size() - 1; i > 0; --i) {
    std::swap(cells[i], cells[static_cast<std::size_t>(uniform01(rng) * static_cast<double>(i + 1))]);
  }
  for (int k = 0; k < n; ++k) {
    const auto [i, j] = cells[static_cast<std::size_t>(k)];
    Wanderer::Options options;
    options.beacons = k % 8 == 0 ? bit(Face::back) : FaceMask{0};
    options.message = 1;
    options.message_period = 10;
    world.add_robot(Pose{0.2 * i, 0.2 * j, uniform(rng, -3.14159, 3.14159)}, std::make_unique<Wanderer>(options));
  }
}

void BM_RandomWalk(benchmark::State& state) {
  SimDef def = default_sim_def();
  def.physics_substeps = static_cast<int>(state.range(1));
  World world(def, 1);
  populate(world, static_cast<int>(state.range(0)), 7);
  world.run_for(10.0);  // let the swarm spread out of its starting grid
  for (auto _ : state) world.step();
  state.counters["sim_s/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * def.control_period_s, benchmark::Counter::kIsRate);
}

// Args: the strategy (0 single, 1 multiple entries), the monitor (0 off, 1 on).
// Each iteration is one run of 300 simulated seconds from the start.
void BM_Experiment(benchmark::State& state) {
  ExperimentConfig c;
  c.target = morphcheck::organisms::resolve_shape("organism2").tree;
  c.protocol.strategy = state.range(0) == 0 ? morphcheck::model::Strategy::SingleEntry : morphcheck::model::Strategy::MultipleEntries;
  c.robots = 40;
  c.seed = 2;
  c.time_limit_s = 300.0;
  const bool monitored = state.range(1) != 0;
  std::uint64_t steps = 0;
  for (auto _ : state) {
    Experiment e(c);
    std::unique_ptr<ConformanceMonitor> monitor;
    if (monitored) monitor = std::make_unique<ConformanceMonitor>(e);
    while (e.step()) {
      if (monitor) monitor->observe();
    }
    if (monitor) benchmark::DoNotOptimize(monitor->finish().changes);
    steps += e.world().steps();
  }
  state.counters["sim_s/s"] =
      benchmark::Counter(static_cast<double>(steps) * c.def.control_period_s, benchmark::Counter::kIsRate);
}

}  // namespace

BENCHMARK(BM_Experiment)->Args({0, 0})->Args({0, 1})->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond)->MinTime(3.0);

// Args: robots, physics steps per 100 ms control step (2 is the default,
// 1 the Stage simulator's own 100 ms interval,
// 10 gives 10 ms physics steps).
BENCHMARK(BM_RandomWalk)->Args({40, 2})->Args({400, 2})->Args({40, 10})->Args({400, 10})->Args({40, 1})
    ->Unit(benchmark::kMicrosecond)->MinTime(3.0);
BENCHMARK_MAIN();
