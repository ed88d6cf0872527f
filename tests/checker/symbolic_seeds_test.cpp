// The Z3 engine's seeds, packed (checker/src/symbolic_seeds.hpp): a seed
// is its sites' codes and its robots' codes; equal states are kept once,
// and the dense form read back counts the robots per code.

#include <gtest/gtest.h>

#include "morphcheck/model/abstract_model.hpp"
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

}  // namespace
}  // namespace morphcheck::checker
