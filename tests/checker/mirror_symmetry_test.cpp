// The symmetry a sweep relies on (cli/sweep_mirror.hpp): under multiple
// entries a shape and its mirror image have isomorphic state spaces, so the
// same state and transition counts, the same verdicts and the same shortest
// counterexample lengths, in both worlds, both variants and under faults.
// Single entry has no such symmetry, which the sweep must not assume.

#include <gtest/gtest.h>

#include "check_fixture.hpp"
#include "morphcheck/organisms/enumerate.hpp"
#include "morphcheck/organisms/mirror.hpp"
#include "morphcheck/organisms/shape_analysis.hpp"

namespace morphcheck::testing {
namespace {

struct Config {
  model::Variant variant;
  model::WorldKind world;
  int k;
  const char* faults;
  std::size_t max_robots;
};

/// Shapes of 2..max robots that multiple entries can grow and that are not
/// their own mirror image, each with its image, once per pair.
std::vector<std::pair<std::string, std::string>> mirror_pairs(std::size_t max_robots) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (std::size_t n = 2; n <= max_robots; ++n) {
    organisms::for_each_tree(n, [&](const organisms::Tree& t, std::string_view seq) {
      const std::string image = organisms::mirror_image(t).sequence();
      if (image <= seq) return true;  // its own image, or met already from the other side
      organisms::AnalysisOptions quick;
      quick.explain = false;
      const organisms::ShapeAnalysis a = organisms::analyse_shape(t, quick);
      if (a.embeddable && a.multiple_entries_open) pairs.emplace_back(seq, image);
      return true;
    });
  }
  return pairs;
}

TEST(MirrorSymmetry, MultipleEntriesGrowsAShapeAndItsMirrorImageAlike) {
  const Config configs[] = {
      {model::Variant::Paper, kExclusive, 2, "ir-loss", 5},
      {model::Variant::Hardened, kExclusive, 2, "ir-loss,stall", 4},
      {model::Variant::Paper, kPermissive, 2, "none", 4},
      {model::Variant::Paper, kExclusive, 1, "crosstalk", 4},
      {model::Variant::Paper, kExclusive, 1, "bus-loss,dock-fail,death", 4},
  };
  int compared = 0;
  for (const Config& c : configs) {
    for (const auto& [shape, image] : mirror_pairs(c.max_robots)) {
      SCOPED_TRACE(shape + " / " + image + " " + std::string(model::to_string(c.variant)) + " " + c.faults);
      RunSpec spec{.shape = shape, .strategy = kMultiple, .variant = c.variant, .free_robots = c.k, .faults = c.faults,
                   .world = c.world};
      const CheckRun a = run_check(spec);
      spec.shape = image;
      const CheckRun b = run_check(spec);
      ASSERT_TRUE(a.result.exhausted && b.result.exhausted);
      EXPECT_EQ(a.result.stats.states, b.result.stats.states);
      EXPECT_EQ(a.result.stats.transitions, b.result.stats.transitions);
      ASSERT_EQ(a.result.outcomes.size(), b.result.outcomes.size());
      for (std::size_t i = 0; i < a.result.outcomes.size(); ++i) {
        EXPECT_EQ(a.result.outcomes[i].verdict, b.result.outcomes[i].verdict) << a.result.outcomes[i].property;
        EXPECT_EQ(a.result.outcomes[i].depth, b.result.outcomes[i].depth) << a.result.outcomes[i].property;
      }
      ++compared;
    }
  }
  EXPECT_GE(compared, 150);
}

TEST(MirrorSymmetry, SingleEntryIsNotSymmetric) {
  // Its recruitment order takes the left branch before the right one.
  const CheckRun a = run_check({.shape = "LB00R0", .strategy = kSingle, .free_robots = 2, .faults = "ir-loss"});
  const CheckRun b = run_check({.shape = "L0RB00", .strategy = kSingle, .free_robots = 2, .faults = "ir-loss"});
  EXPECT_EQ(a.result.stats.states, 651u);  // 395 and 542 without the stuck-docking give-up
  EXPECT_EQ(b.result.stats.states, 904u);
}

}  // namespace
}  // namespace morphcheck::testing
