#include "footfall/learning/scorer.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>

#include "footfall/error.hpp"
#include "footfall/learning/policy.hpp"
#include "footfall/learning/weights_io.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using testing::flat_model;

// The contract every scorer passes: finite, deterministic scores for every
// feasible action, and a greedy choice that is feasible and reproducible.
template <typename T>
class ScorerContract : public ::testing::Test {
 protected:
  ScorerContract()
      : model_(flat_model(ComRule::kIncentre)),
        value_(ValueFunction::zero(FeatureSet::kSeed35, Scaling::kScaled, model_.config().robot)) {
    if constexpr (std::is_same_v<T, LearnedScorer>) {
      value_.weights().setLinSpaced(35, -1.0, 1.0);  // any non-trivial weights
      scorer_ = std::make_unique<LearnedScorer>(value_, 0.95, PolicyTarget::kAfterstate);
    } else if constexpr (std::is_same_v<T, HandTunedScorer>) {
      scorer_ = std::make_unique<HandTunedScorer>(model_.config().robot);
    } else {
      scorer_ = std::make_unique<T>();
    }
  }
  StepModel model_;
  ValueFunction value_;
  std::unique_ptr<Scorer> scorer_;
};

using ScorerTypes = ::testing::Types<LearnedScorer, ZeroScorer, HandTunedScorer, RandomScorer>;
TYPED_TEST_SUITE(ScorerContract, ScorerTypes);

TYPED_TEST(ScorerContract, ScoresAreFiniteAndDeterministic) {
  const State s = this->model_.start().next;
  Transition t;
  int feasible = 0;
  for (int a = 0; a < this->model_.action_count(); ++a) {
    if (this->model_.step(s, a, t) == StepOutcome::kInfeasible) continue;
    ++feasible;
    const double score = this->scorer_->score(s, t);
    EXPECT_TRUE(std::isfinite(score)) << a;
    EXPECT_EQ(score, this->scorer_->score(s, t)) << a;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_FALSE(this->scorer_->name().empty());
}

TYPED_TEST(ScorerContract, GreedyChoiceIsFeasibleAndReproducible) {
  const State s = this->model_.start().next;
  Transition chosen, scratch, again;
  Rng rng1(7), rng2(7);
  const Choice c1 = choose_action(this->model_, s, *this->scorer_, {}, rng1, chosen, scratch);
  const Choice c2 = choose_action(this->model_, s, *this->scorer_, {}, rng2, again, scratch);
  ASSERT_GE(c1.action, 0);
  EXPECT_EQ(c1.action, c2.action);
  Transition check;
  EXPECT_NE(this->model_.step(s, c1.action, check), StepOutcome::kInfeasible);
  EXPECT_EQ(check.next.stance.body.p_WB, chosen.next.stance.body.p_WB);
  // The chosen action has the best score of all feasible actions.
  for (int a = 0; a < this->model_.action_count(); ++a) {
    if (this->model_.step(s, a, check) != StepOutcome::kInfeasible) {
      EXPECT_LE(this->scorer_->score(s, check), c1.score + 1e-12) << a;
    }
  }
}

TEST(Scorers, ZeroScorerIsTheRewardAndEqualsLearnedWithZeroWeights) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const auto zero_value =
      ValueFunction::zero(FeatureSet::kSeed35, Scaling::kScaled, model.config().robot);
  const LearnedScorer learned(zero_value, 0.95, PolicyTarget::kAfterstate);
  const ZeroScorer zero;
  const State s = model.start().next;
  Transition t;
  for (int a = 0; a < model.action_count(); ++a) {
    if (model.step(s, a, t) == StepOutcome::kInfeasible) continue;
    EXPECT_EQ(zero.score(s, t), t.reward);
    EXPECT_EQ(learned.score(s, t), t.reward);
  }
}

TEST(Scorers, HandTunedPrefersTheWiderMargin) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const HandTunedScorer hand(model.config().robot,
                             {.margin = 10.0, .progress = 0.0, .direction = 0.0, .stance = 0.0});
  const State s = model.start().next;
  Transition t1, t2;
  ASSERT_EQ(model.step(s, 2, t1), StepOutcome::kStable);
  ASSERT_EQ(model.step(s, 12, t2), StepOutcome::kStable);
  ASSERT_NE(t1.next.support.margin_m, t2.next.support.margin_m);
  EXPECT_EQ(hand.score(s, t1) > hand.score(s, t2),
            t1.next.support.margin_m > t2.next.support.margin_m);
}

// hand-simple is the hand-tuned cost as it was before its terrain terms:
// margin, progress, direction errors, stance, fall, and nothing else.
TEST(Scorers, HandSimpleIsTheCostWithoutTerrainTerms) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const RobotModel& robot = model.config().robot;
  const auto simple = make_scorer(ScorerKind::kHandSimple, nullptr, robot);
  EXPECT_EQ(simple->name(), "hand-simple");
  const State s = model.start().next;
  Transition t;
  int compared = 0;
  for (int a = 0; a < model.action_count(); ++a) {
    if (model.step(s, a, t) == StepOutcome::kInfeasible) continue;
    const State& n = t.next;
    double stance = 0.0;
    for (Leg leg : kLegs)
      stance += 0.25 * (foot_B(n.stance, n.R_WB, leg).head<2>() - robot.hip_B(leg)).norm();
    double expected = 10.0 * n.support.margin_m + 2.0 * (n.path.arclength_m - s.path.arclength_m) -
                      10.0 * (n.e1_m + n.e2_rad) - 3.0 * stance;
    if (t.outcome == StepOutcome::kFall) expected -= 100.0;
    EXPECT_EQ(simple->score(s, t), expected) << a;
    // Terrain under the placed foot does not move it.
    Transition rough = t;
    rough.next.ground[index(s.stance.next_leg)] = {0.4F, 0.02F, 0.01F};
    rough.next.step_dz_m = 0.05;
    EXPECT_EQ(simple->score(s, rough), expected) << a;
    ++compared;
  }
  EXPECT_GT(compared, 0);
}

// Each terrain term moves the score by its weight, in the direction an
// engineer expects: a level, smooth foothold far from an edge, a low step
// and a slack stance score higher. Terrain under a foot that stayed down
// does not count.
TEST(Scorers, EachTerrainTermPrefersTheFlatFootholdByItsWeight) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const RobotModel& robot = model.config().robot;
  HandTunedWeights w;
  w.slope = 1.0;
  w.roughness = 20.0;
  w.edge = 5.0;
  w.edge_cap_m = 0.08;
  w.step_height = 0.5;
  w.reach_slack = 1.0;
  const HandTunedScorer hand(robot, w, ScorerKind::kHand);
  const State s = model.start().next;
  Transition flat;
  ASSERT_EQ(model.step(s, 12, flat), StepOutcome::kStable);
  const int placed = index(s.stance.next_leg);
  const double base = hand.score(s, flat);
  auto with = [&](auto change) {
    Transition t = flat;
    change(t);
    return hand.score(s, t);
  };
  const double edge = with([&](Transition& t) { t.next.ground[placed].edge_distance_m = 0.02F; });
  const double steep = with([&](Transition& t) { t.next.ground[placed].slope_rad = 0.3F; });
  const double rough = with([&](Transition& t) { t.next.ground[placed].roughness_m = 0.01F; });
  const double high = with([&](Transition& t) { t.next.step_dz_m = -0.04; });
  const double stretched = with([&](Transition& t) { t.next.reach_slack -= 0.1; });
  EXPECT_NEAR(base - edge, w.edge * (w.edge_cap_m - 0.02), 1e-6);
  EXPECT_NEAR(base - steep, w.slope * 0.3, 1e-6);
  EXPECT_NEAR(base - rough, w.roughness * 0.01, 1e-6);
  EXPECT_NEAR(base - high, w.step_height * 0.04 / robot.max_step_height_m, 1e-9);
  EXPECT_NEAR(base - stretched, w.reach_slack * 0.1, 1e-9);
  // Beyond the cap an edge is far: 0.1 m and 0.25 m score alike.
  EXPECT_EQ(with([&](Transition& t) { t.next.ground[placed].edge_distance_m = 0.1F; }), base);
  // An edge under a foot that did not move changes nothing.
  const int other = (placed + 1) % 4;
  EXPECT_EQ(with([&](Transition& t) { t.next.ground[other].edge_distance_m = 0.0F; }), base);
}

// The shipped `hand` prefers the foothold far from an edge, the smooth one
// and the slacker stance; hand-simple sees no difference.
TEST(Scorers, HandPrefersTheFlatFootholdOverTheEdgeOrRoughOne) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const RobotModel& robot = model.config().robot;
  const auto hand = make_scorer(ScorerKind::kHand, nullptr, robot);
  const auto simple = make_scorer(ScorerKind::kHandSimple, nullptr, robot);
  const State s = model.start().next;
  Transition flat;
  ASSERT_EQ(model.step(s, 12, flat), StepOutcome::kStable);
  const int placed = index(s.stance.next_leg);
  Transition edge = flat, rough = flat, stretched = flat;
  edge.next.ground[placed].edge_distance_m = 0.01F;
  rough.next.ground[placed].roughness_m = 0.015F;
  stretched.next.reach_slack -= 0.2;
  for (const Transition* worse : {&edge, &rough, &stretched}) {
    EXPECT_GT(hand->score(s, flat), hand->score(s, *worse));
    EXPECT_EQ(simple->score(s, flat), simple->score(s, *worse));
  }
}

TEST(Scorers, HandTunedWeightsOutOfRangeAreErrorsNamingTheField) {
  const RobotModel robot;
  auto bad = [&](auto change, const char* field) {
    HandTunedWeights w = terrain_hand_weights();
    change(w);
    testing::expect_error([&] { (void)HandTunedScorer(robot, w, ScorerKind::kHand); },
                          {"hand weights", field});
  };
  bad([](HandTunedWeights& w) { w.slope = -1.0; }, "slope");
  bad([](HandTunedWeights& w) { w.edge_cap_m = -0.1; }, "edge_cap_m");
  bad([](HandTunedWeights& w) { w.reach_slack = std::nan(""); }, "reach_slack");
  bad([](HandTunedWeights& w) { w.margin = HUGE_VAL; }, "margin");
  EXPECT_NO_THROW(terrain_hand_weights().validate());
  EXPECT_NO_THROW(HandTunedWeights{}.validate());
  EXPECT_THROW((void)HandTunedScorer(robot, {}, ScorerKind::kZero), Error);
}

TEST(ScorerKinds, EveryKindRoundTripsThroughItsName) {
  const auto names = scorer_kind_names();
  ASSERT_EQ(names.size(), 5U);
  for (std::size_t k = 0; k < names.size(); ++k) {
    const auto kind = static_cast<ScorerKind>(k);
    EXPECT_EQ(to_string(kind), names[k]);
    EXPECT_EQ(scorer_kind_from_string(names[k]), kind) << names[k];
  }
}

TEST(ScorerKinds, AnUnknownNameListsEveryName) {
  std::string message;
  try {
    (void)scorer_kind_from_string("oracle");
  } catch (const Error& e) {
    message = e.what();
  }
  EXPECT_NE(message.find("unknown scorer 'oracle'"), std::string::npos) << message;
  const std::size_t expected = message.find("(expected ");
  ASSERT_NE(expected, std::string::npos) << message;
  for (std::string_view name : scorer_kind_names())
    EXPECT_NE(message.find(std::string(name), expected), std::string::npos) << name;
}

TEST(ScorerKinds, TheFactoryMakesTheScorerOfEachKind) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const RobotModel& robot = model.config().robot;
  ValueFunction value = ValueFunction::zero(FeatureSet::kSeed35, Scaling::kScaled, robot);
  value.weights().setLinSpaced(35, -1.0, 1.0);
  TrainOptions training;
  training.gamma = 0.9;
  const auto weights = std::make_shared<const WeightsFile>(WeightsFile{
      value, robot, model.config().grid, ComRule::kIncentre, training, 0, false, RewardOptions{}});
  for (std::string_view name : scorer_kind_names()) {
    const ScorerKind kind = scorer_kind_from_string(name);
    const auto scorer = make_scorer(kind, weights, robot);
    ASSERT_NE(scorer, nullptr) << name;
    EXPECT_EQ(scorer->name(), name);
  }
  for (ScorerKind hand_kind : {ScorerKind::kHand, ScorerKind::kHandSimple})
    EXPECT_NE(dynamic_cast<const HandTunedScorer*>(make_scorer(hand_kind, nullptr, robot).get()),
              nullptr);
  EXPECT_NE(dynamic_cast<const ZeroScorer*>(make_scorer(ScorerKind::kZero, nullptr, robot).get()),
            nullptr);
  EXPECT_NE(
      dynamic_cast<const RandomScorer*>(make_scorer(ScorerKind::kRandom, nullptr, robot).get()),
      nullptr);
  // The learned one scores as the weights' own learned scorer, and needs them.
  const auto learned = make_scorer(ScorerKind::kLearned, weights, robot);
  const LearnedScorer reference = learned_scorer(*weights);
  const HandTunedScorer hand(robot, terrain_hand_weights(), ScorerKind::kHand);
  const auto made_hand = make_scorer(ScorerKind::kHand, nullptr, robot);
  const HandTunedScorer simple(robot);
  const auto made_simple = make_scorer(ScorerKind::kHandSimple, nullptr, robot);
  const State s = model.start().next;
  Transition t;
  int compared = 0;
  for (int a = 0; a < model.action_count(); ++a) {
    if (model.step(s, a, t) == StepOutcome::kInfeasible) continue;
    EXPECT_EQ(learned->score(s, t), reference.score(s, t)) << a;
    EXPECT_EQ(made_hand->score(s, t), hand.score(s, t)) << a;
    EXPECT_EQ(made_simple->score(s, t), simple.score(s, t)) << a;
    ++compared;
  }
  EXPECT_GT(compared, 0);
  EXPECT_THROW((void)make_scorer(ScorerKind::kLearned, nullptr, robot), Error);
}

}  // namespace
}  // namespace footfall
