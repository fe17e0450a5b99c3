#include "footfall/experiments/terrain_walks.hpp"

#include <gtest/gtest.h>

#include "footfall/error.hpp"

namespace footfall::experiments {
namespace {

TerrainWalkOptions small_options(int threads) {
  TerrainWalkOptions o;
  o.difficulties = {0.6};
  o.seeds = 2;
  o.train.trajectories = 2;
  o.step_cap = 25;
  o.threads = threads;
  return o;
}

WalkResult ended(int steps, WalkEnd end) {
  WalkResult w;
  w.steps = steps;
  w.end = end;
  return w;
}

TEST(TerrainWalks, PassingIsTheGoalOrFiftyStepsBeforeTheEnd) {
  EXPECT_TRUE(passes_terrain_walk(ended(3, WalkEnd::kGoal)));
  EXPECT_TRUE(passes_terrain_walk(ended(kTerrainWalkMinSteps, WalkEnd::kFall)));
  EXPECT_FALSE(passes_terrain_walk(ended(kTerrainWalkMinSteps - 1, WalkEnd::kFall)));
  EXPECT_FALSE(passes_terrain_walk(ended(10, WalkEnd::kStuck)));
}

TEST(TerrainWalks, EveryKindAndSeedInOrderForAnyThreadCount) {
  int calls = 0, last_done = 0;
  const auto cases = run_terrain_walks(small_options(2), [&](int done, int total) {
    ++calls;
    last_done = done;
    EXPECT_EQ(total, static_cast<int>(terrain::curriculum_kind_names().size()) * 2);
  });
  ASSERT_EQ(cases.size(), terrain::curriculum_kind_names().size() * 2);
  EXPECT_EQ(calls, static_cast<int>(cases.size()));
  EXPECT_EQ(last_done, calls);
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(to_string(cases[i].kind), terrain::curriculum_kind_names()[i / 2]);
    EXPECT_DOUBLE_EQ(cases[i].difficulty, 0.6);
    EXPECT_EQ(cases[i].seed, 1 + i % 2);
    for (const WalkResult* w : {&cases[i].learned, &cases[i].zero, &cases[i].hand}) {
      EXPECT_GE(w->steps, 0);
      EXPECT_LE(w->steps, 25);
    }
  }
  const auto serial = run_terrain_walks(small_options(1));
  ASSERT_EQ(serial.size(), cases.size());
  for (std::size_t i = 0; i < cases.size(); ++i) {
    EXPECT_EQ(serial[i].learned.steps, cases[i].learned.steps) << i;
    EXPECT_EQ(serial[i].learned.end, cases[i].learned.end) << i;
    EXPECT_EQ(serial[i].hand.steps, cases[i].hand.steps) << i;
    EXPECT_DOUBLE_EQ(serial[i].zero.progress_m, cases[i].zero.progress_m) << i;
  }
}

TEST(TerrainWalks, RefusesOptionsItCannotRun) {
  TerrainWalkOptions o = small_options(1);
  o.difficulties = {0.6, 1.5};
  EXPECT_THROW((void)run_terrain_walks(o), Error);
  o.difficulties.clear();
  EXPECT_THROW((void)run_terrain_walks(o), Error);
  o = small_options(1);
  o.seeds = 0;
  EXPECT_THROW((void)run_terrain_walks(o), Error);
  o = small_options(0);
  EXPECT_THROW((void)run_terrain_walks(o), Error);
}

}  // namespace
}  // namespace footfall::experiments
