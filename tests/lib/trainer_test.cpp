#include "footfall/learning/trainer.hpp"

#include <gtest/gtest.h>

#include "footfall/error.hpp"
#include "footfall/learning/walker.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using testing::flat_model;

TrainOptions quick(std::uint64_t seed) {
  TrainOptions t;
  t.seed = seed;
  t.trajectories = 30;
  t.step_cap = 200;
  return t;
}

TEST(Trainer, SameSeedGivesIdenticalWeightsAndWalks) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const TrainResult a = train_td0(model, quick(11));
  const TrainResult b = train_td0(model, quick(11));
  EXPECT_EQ(a.value.weights(), b.value.weights());  // bit for bit
  EXPECT_EQ(a.episode_steps, b.episode_steps);
  EXPECT_EQ(a.transitions, b.transitions);
  const WalkOptions w{.max_steps = 300, .seed = 5, .record = true};
  const WalkResult wa = walk(model, LearnedScorer(a.value, 0.95, PolicyTarget::kAfterstate), w);
  const WalkResult wb = walk(model, LearnedScorer(b.value, 0.95, PolicyTarget::kAfterstate), w);
  ASSERT_EQ(wa.track.size(), wb.track.size());
  for (std::size_t i = 0; i < wa.track.size(); ++i)
    EXPECT_EQ(wa.track[i].stance.body.p_WB, wb.track[i].stance.body.p_WB) << i;
  EXPECT_EQ(wa.min_margin_m, wb.min_margin_m);
  const TrainResult c = train_td0(model, quick(12));
  EXPECT_NE(a.value.weights(), c.value.weights());
}

TEST(Trainer, ScaledFeaturesKeepTheStepSizeStableAndWeightsBounded) {
  const StepModel model = flat_model(ComRule::kIncentre);
  TrainOptions t = quick(3);
  t.trajectories = 100;
  t.step_cap = 1000;
  const TrainResult r = train_td0(model, t);
  EXPECT_FALSE(r.diverged);
  EXPECT_TRUE(r.value.weights().allFinite());
  EXPECT_LT(r.value.weights().cwiseAbs().maxCoeff(), 1e4);
  // α · max ‖φ‖² < 2 over the states a walk visits: the TD step cannot overshoot.
  const WalkResult w = walk(model, LearnedScorer(r.value, t.gamma, t.target),
                            {.max_steps = 400, .seed = 3, .record = true});
  double max_norm2 = 0.0;
  FeatureVector phi;
  for (const State& s : w.track) {
    r.value.features(s, phi);
    max_norm2 = std::max(max_norm2, phi.squaredNorm());
  }
  EXPECT_LT(t.alpha * max_norm2, 2.0) << max_norm2;
}

TEST(Trainer, BudgetsEndTraining) {
  const StepModel model = flat_model(ComRule::kIncentre);
  TrainOptions t = quick(1);
  t.max_transitions = 57;
  const TrainResult r = train_td0(model, t);
  EXPECT_EQ(r.transitions, 57);
  t.max_transitions = 0;
  t.trajectories = 0;
  const TrainResult none = train_td0(model, t);
  EXPECT_EQ(none.transitions, 0);
  EXPECT_EQ(none.value.weights(), Eigen::VectorXd::Zero(35));
}

TEST(Trainer, StuckIsTerminalWithTheStuckReward) {
  StepModelConfig c;
  c.grid = ActionGrid{.columns = 1, .rows = 1, .first_row = 20, .cell_m = 0.05};  // unreachable
  const StepModel model = flat_model(ComRule::kIncentre, c);
  TrainOptions t = quick(1);
  t.trajectories = 1;
  const TrainResult r = train_td0(model, t);
  ASSERT_EQ(r.transitions, 1);
  // One update from W = 0: W = α · (−100 − 0) · φ(start).
  FeatureVector phi;
  r.value.features(model.start().next, phi);
  EXPECT_NEAR((r.value.weights() - Eigen::VectorXd(t.alpha * -100.0 * phi)).norm(), 0.0, 1e-12);
}

TEST(Trainer, RejectsBadOptions) {
  const StepModel model = flat_model(ComRule::kIncentre);
  for (auto bad :
       {TrainOptions{.alpha = 0.0}, TrainOptions{.gamma = 1.5}, TrainOptions{.epsilon = -0.1},
        TrainOptions{.trajectories = -1}, TrainOptions{.step_cap = 0}}) {
    EXPECT_THROW(train_td0(model, bad), Error);
  }
}

}  // namespace
}  // namespace footfall
