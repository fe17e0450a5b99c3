#include "footfall/experiments/navigation_training.hpp"

#include <gtest/gtest.h>

#include "footfall/terrain/generators.hpp"

namespace footfall::experiments {
namespace {

NavigationOptions small_options(std::uint64_t seed) {
  NavigationOptions o;
  o.trajectories_per_terrain = 1;
  o.step_cap = 15;
  o.seed = seed;
  return o;
}

TEST(NavigationTraining, OneValueThroughTheCurriculumTheSameForTheSameSeed) {
  std::vector<int> done;
  const WeightsFile a = train_navigation(small_options(2), [&](int d, int total) {
    done.push_back(d);
    EXPECT_EQ(total, static_cast<int>(std::size(kNavigationStages) *
                                      terrain::curriculum_kind_names().size()));
  });
  ASSERT_EQ(done.size(), std::size(kNavigationStages) * terrain::curriculum_kind_names().size());
  EXPECT_EQ(done.back(), static_cast<int>(done.size()));
  EXPECT_EQ(a.value.feature_set(), FeatureSet::kTerrain39);
  EXPECT_EQ(a.grid.size(), 144);  // nav144
  EXPECT_EQ(a.training.seed, 2U);
  EXPECT_DOUBLE_EQ(a.reward.fall_reward, NavigationOptions{}.fall_reward);
  EXPECT_GT(a.transitions, 0);
  const WeightsFile b = train_navigation(small_options(2));
  EXPECT_EQ(a.value.weights(), b.value.weights());
  EXPECT_EQ(a.transitions, b.transitions);
}

}  // namespace
}  // namespace footfall::experiments
