#include "footfall/learning/policy.hpp"

#include <gtest/gtest.h>

#include <set>

#include "footfall/learning/walker.hpp"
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

TEST(Policy, ExcludedActionsAreNeverChosen) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const State s = model.start().next;
  const ZeroScorer scorer;
  Transition chosen, scratch;
  Rng rng(1);
  const int best = choose_action(model, s, scorer, {}, rng, chosen, scratch).action;
  ASSERT_GE(best, 0);
  std::bitset<kMaxActions> excluded;
  excluded.set(static_cast<std::size_t>(best));
  const Choice other =
      choose_action(model, s, scorer, {.excluded = &excluded}, rng, chosen, scratch);
  ASSERT_GE(other.action, 0);
  EXPECT_NE(other.action, best);
  EXPECT_EQ(chosen.action, other.action);
  excluded.set();
  EXPECT_EQ(choose_action(model, s, scorer, {.excluded = &excluded}, rng, chosen, scratch).action,
            -1);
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

namespace footfall {
namespace {

TEST(Policy, RefineScreensThenReturnsARefinedTransition) {
  const StepModel model = testing::flat_model(ComRule::kRefine);
  const State s = model.start().next;
  const ZeroScorer scorer;
  Transition chosen, scratch, check;
  Rng rng(1);
  const Choice c = choose_action(model, s, scorer, {}, rng, chosen, scratch);
  ASSERT_GE(c.action, 0);
  EXPECT_GT(c.feasible, 4);  // the screening pass saw the whole grid
  // The returned transition is the full (refined) step, not the screening one.
  ASSERT_NE(model.step(s, c.action, check, StepPass::kFull), StepOutcome::kInfeasible);
  EXPECT_EQ(check.next.stance.body.p_WB, chosen.next.stance.body.p_WB);
  EXPECT_GT(chosen.next.support.margin_m, 0.0);
}

TEST(Policy, RefineWalksWithoutLearning) {
  // Like incentre, refine needs no learning on flat ground: W = 0 walks.
  const StepModel model = testing::flat_model(ComRule::kRefine);
  const WalkResult w = walk(model, ZeroScorer{}, {.max_steps = 200, .seed = 2});
  EXPECT_EQ(w.end, WalkEnd::kStepCap);
  EXPECT_GT(w.min_margin_m, 0.0);
}

}  // namespace
}  // namespace footfall
