#include "footfall/learning/policy.hpp"

#include <gtest/gtest.h>

#include <set>

#include "test_support.hpp"

namespace footfall {
namespace {

using testing::flat_model;

TEST(Policy, TiesAreBrokenBySeedAndReproducibly) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const State s = model.start().next;
  const RandomScorer scorer;  // every feasible action ties
  Transition chosen, scratch;
  std::set<int> picks;
  for (std::uint64_t seed = 0; seed < 40; ++seed) {
    Rng a(seed), b(seed);
    const int first = choose_action(model, s, scorer, {}, a, chosen, scratch).action;
    EXPECT_EQ(first, choose_action(model, s, scorer, {}, b, chosen, scratch).action);
    picks.insert(first);
  }
  EXPECT_GT(picks.size(), 10u);  // uniform over ~70 actions: many different picks
}

TEST(Policy, EpsilonOneExploresAndEpsilonZeroNever) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const State s = model.start().next;
  const ZeroScorer scorer;
  Transition chosen, scratch;
  Rng rng(3);
  EXPECT_TRUE(choose_action(model, s, scorer, {.epsilon = 1.0}, rng, chosen, scratch).explored);
  EXPECT_FALSE(choose_action(model, s, scorer, {.epsilon = 0.0}, rng, chosen, scratch).explored);
}

TEST(Policy, NoFeasibleActionMeansStuck) {
  StepModelConfig c;
  c.grid = ActionGrid{.columns = 1, .rows = 1, .first_row = 20, .cell_m = 0.05};  // 1 m step
  const StepModel model = flat_model(ComRule::kIncentre, c);
  const State s = model.start().next;
  const ZeroScorer scorer;
  Transition chosen, scratch;
  Rng rng(1);
  const Choice choice = choose_action(model, s, scorer, {}, rng, chosen, scratch);
  EXPECT_EQ(choice.action, -1);
  EXPECT_EQ(choice.feasible, 0);
}

}  // namespace
}  // namespace footfall
