// The Z3 engine's seeds, packed (checker/src/symbolic_seeds.hpp): a seed
// is its sites' codes and its robots' codes; equal states are kept once,
// and the dense form read back counts the robots per code. And how a stop
// ends the seeds and Houdini.

#include <gtest/gtest.h>

#include <atomic>

#include "morphcheck/model/abstract_model.hpp"
#include "morphcheck/organisms/resolve.hpp"
#include "symbolic_encoding.hpp"
#include "symbolic_seeds.hpp"

namespace morphcheck::checker {
namespace {

model::Decoded decoded(std::initializer_list<int> sites, std::initializer_list<int> codes) {
  model::Decoded d;
  std::size_t i = 0;
  for (int s : sites) d.site_code[i++] = static_cast<std::uint8_t>(s);
  i = 0;
  for (int c : codes) d.free_code[i++] = static_cast<std::uint16_t>(c);
  return d;
}

TEST(SeedStates, KeepsEachStateOnceInOrderAndCountsRobotsPerCode) {
  SeedStates seeds(2, 5, 3);  // 2 sites, codes 1..5, at most 3 robots
  seeds.add(decoded({1, 0}, {4, 2}), 2);
  seeds.add(decoded({0, 0}, {1}), 1);
  seeds.add(decoded({1, 0}, {4, 2}), 2);     // the first again
  seeds.add(decoded({1, 0}, {4, 2, 0}), 3);  // the same robots with a free slot more
  seeds.add(decoded({1, 0}, {5, 5, 3}), 3);
  seeds.finish();
  ASSERT_EQ(seeds.size(), 3u);
  SymbolicState s;
  seeds.get(0, s);
  EXPECT_EQ(s.site, (std::vector<int>{0, 0}));
  EXPECT_EQ(s.count, (std::vector<int>{1, 0, 0, 0, 0}));
  seeds.get(1, s);
  EXPECT_EQ(s.site, (std::vector<int>{1, 0}));
  EXPECT_EQ(s.count, (std::vector<int>{0, 1, 0, 1, 0}));
  seeds.get(2, s);
  EXPECT_EQ(s.count, (std::vector<int>{0, 0, 1, 0, 2}));
  int visited = 0;
  seeds.for_each([&](const SymbolicState&) { ++visited; });
  EXPECT_EQ(visited, 3);
}

TEST(SeedStates, RefusesMoreRobotsThanItsWidth) {
  SeedStates seeds(1, 3, 1);
  EXPECT_THROW(seeds.add(decoded({0}, {1, 1}), 2), std::logic_error);
  EXPECT_TRUE(SeedStates().empty());
}

// A stop set before the seeds are explored, or before Houdini asks Z3,
// ends them at once (the combined engine stops Z3 so when the search has
// decided everything; Ctrl-C too): at most one stride of states, no query.
/// The paper's protocol, multiple entries, one free robot, on `shape`.
model::AbstractModel one_robot_model(const char* shape) {
  model::Instance inst;
  inst.target = organisms::resolve_shape(shape).tree;
  inst.protocol = {model::Strategy::MultipleEntries, model::Variant::Paper, model::Mutation::None};
  inst.free_robots = 1;
  return model::AbstractModel(std::move(inst));
}

TEST(SeedStates, AStopEndsTheSeedsAndHoudiniAtOnce) {
  const model::AbstractModel m = one_robot_model("organism2");
  const SeedStates all = explicit_seeds(m, 2, 100000);
  const std::atomic<bool> stop{true};
  const SeedStates few = explicit_seeds(m, 2, 100000, &stop);
  EXPECT_GT(all.size(), 20000u);
  EXPECT_LE(few.size(), 4096u);  // the stop is read every 4096 states

  SymbolicEncoding enc(m);
  const DomainInvariant stopped = find_domain_invariant(enc, 0, all, &stop);
  EXPECT_FALSE(stopped.inductive);
  EXPECT_EQ(stopped.queries, 0);
}

// The seeds keep the run's memory limit (issue 27, item 5): with a limit
// the process has already passed, nothing may be allocated, so the
// exploration ends before its first seed, and without one it collects them
// all. (What a real limit gives depends on the process's memory, not on the
// model: docs/reliability.md has the figures.)
TEST(SeedStates, TheSeedsKeepTheMemoryLimit) {
  const model::AbstractModel m = one_robot_model("B0");
  EXPECT_GT(explicit_seeds(m, 2, 100000, nullptr, 0).size(), 10u);
  EXPECT_EQ(explicit_seeds(m, 2, 100000, nullptr, 1).size(), 0u);
}

}  // namespace
}  // namespace morphcheck::checker
