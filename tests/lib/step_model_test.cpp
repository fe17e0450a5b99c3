#include "footfall/learning/step_model.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "footfall/error.hpp"
#include "footfall/stability/support_triangle.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using testing::flat_model;

TEST(StepModel, StartIsStableForEveryRuleAndBeginsAtAHindLeg) {
  for (std::string_view name : com_rule_names()) {
    const StepModel model = flat_model(com_rule_from_string(name));
    const Transition start = model.start();
    EXPECT_EQ(start.outcome, StepOutcome::kStable) << name;
    EXPECT_GT(start.next.support.margin_m, 0.0) << name;
    EXPECT_EQ(start.next.stance.next_leg, Leg::kLH) << name;
  }
  const Transition fixed = flat_model(ComRule::kFixed).start();
  EXPECT_NEAR(fixed.next.stance.body.p_WB.x(), 0.01, 1e-15);  // rule applied once
  EXPECT_NEAR(fixed.next.stance.body.p_WB.y(), 0.0, 1e-15);
}

TEST(StepModel, StartingAtLFWithTheFixedRuleFallsAtOnce) {
  // Why the crawl starts at LH: a forward COM is outside the triangle LF swings over.
  StepModelConfig c;
  c.first_leg = Leg::kLF;
  EXPECT_EQ(flat_model(ComRule::kFixed, c).start().outcome, StepOutcome::kFall);
}

TEST(StepModel, ActionMovesTheSwingFootInTheBodyFrame) {
  StepModelConfig c;
  c.com_rule = ComRule::kIncentre;
  const double yaw = 0.5;
  const StepModel model(c, ReferencePath::straight({1.0, -2.0}, yaw, 100.0));
  const State s = model.start().next;
  EXPECT_NEAR(s.stance.body.yaw_rad, yaw, 1e-12);
  Transition t;
  const int a = 7;  // dx = 2 cells, dy = 0
  ASSERT_NE(model.step(s, a, t), StepOutcome::kInfeasible);
  const Eigen::Vector3d moved = t.next.stance.foot(Leg::kLH) - s.stance.foot(Leg::kLH);
  EXPECT_NEAR(moved.x(), 0.04 * std::cos(yaw), 1e-12);
  EXPECT_NEAR(moved.y(), 0.04 * std::sin(yaw), 1e-12);
  EXPECT_NEAR(moved.z(), 0.0, 1e-15);
  for (Leg leg : {Leg::kLF, Leg::kRF, Leg::kRH})
    EXPECT_EQ(t.next.stance.foot(leg), s.stance.foot(leg));
  EXPECT_EQ(t.next.stance.next_leg, Leg::kLF);
  EXPECT_EQ(t.action, a);
}

TEST(StepModel, IncentreRuleCentresTheComInTheNextTriangle) {
  const StepModel model = flat_model(ComRule::kIncentre);
  const State s = model.start().next;
  Transition t;
  ASSERT_EQ(model.step(s, 12, t), StepOutcome::kStable);
  EXPECT_FALSE(t.com_fell_back);
  const auto tri = support_triangle(t.next.stance.p_WF, t.next.stance.next_leg);
  const Eigen::Vector2d in = triangle_incentre(tri[0], tri[1], tri[2]);
  EXPECT_NEAR((t.next.stance.body.p_WB.head<2>() - in).norm(), 0.0, 1e-12);
  EXPECT_NEAR(t.reward, t.next.support.margin_m - (t.next.e1_m + t.next.e2_rad), 1e-15);
}

TEST(StepModel, UnreachableComTargetFallsBackAlongTheShift) {
  StepModelConfig c;
  c.com.fixed_step_m = 0.5;  // far beyond the legs' reach
  const StepModel model = flat_model(ComRule::kFixed, c);
  const Transition start = model.start();
  EXPECT_TRUE(start.com_fell_back);
  const double x = start.next.stance.body.p_WB.x();
  EXPECT_GT(x, 0.0);
  EXPECT_LT(x, 0.5);
  EXPECT_NEAR(start.next.stance.body.p_WB.y(), 0.0, 1e-15);  // along the shift
  // The fallback point is reachable for every leg (the state has IK for all four).
  for (Leg leg : kLegs) EXPECT_TRUE(within_limits(c.robot, start.next.q[index(leg)]));
}

TEST(StepModel, TargetsOutOfReachAreMasked) {
  StepModelConfig c;
  c.grid.cell_m = 0.1;  // row 14 is 1.4 m ahead
  const StepModel model = flat_model(ComRule::kIncentre, c);
  const State s = model.start().next;
  Transition t;
  EXPECT_EQ(model.step(s, 69, t), StepOutcome::kInfeasible);
  EXPECT_EQ(t.action, 69);
  EXPECT_EQ(t.masked_by, MaskReason::kSwingOutOfReach);
  EXPECT_EQ(to_string(t.masked_by), "swing_out_of_reach");
  ASSERT_EQ(model.step(s, 2, t), StepOutcome::kStable);  // 10 cm straight ahead
  EXPECT_EQ(t.masked_by, MaskReason::kNone);
}

TEST(StepModel, AFootCrossingToTheOtherSideIsMaskedOnlyWhenAskedTo) {
  // A wide grid (±12 cm aside): LH, which lifts first, can reach toward the
  // body's centre line.
  StepModelConfig c;
  c.grid = ActionGrid{.columns = 9, .rows = 16, .first_row = -3, .cell_m = 0.03};
  const StepModel free = flat_model(ComRule::kIncentre, c);
  c.keep_feet_on_their_side = true;
  const StepModel sided = flat_model(ComRule::kIncentre, c);
  const State s = free.start().next;
  ASSERT_EQ(s.stance.next_leg, Leg::kLH);
  Transition t, u;
  int crossing = 0, kept = 0;
  for (int a = 0; a < free.action_count(); ++a) {
    const bool was_feasible = free.step(s, a, t) != StepOutcome::kInfeasible;
    const bool is_feasible = sided.step(s, a, u) != StepOutcome::kInfeasible;
    if (was_feasible && !is_feasible) {
      ++crossing;
      EXPECT_EQ(u.masked_by, MaskReason::kFeetCrossSides) << a;
      // A foot did cross (the moved one, or another as the body turned):
      // it lies less than the side margin on its own side of the body.
      const double margin = c.min_side_fraction * 0.5 * c.robot.body_width_m;
      bool crossed = false;
      for (Leg leg : kLegs) {
        const double y = foot_B(t.next.stance, t.next.R_WB, leg).y();
        crossed = crossed || (is_left(leg) ? y < margin : y > -margin);
      }
      EXPECT_TRUE(crossed) << a;
    }
    EXPECT_FALSE(is_feasible && !was_feasible) << a;  // the check only removes
    kept += is_feasible;
  }
  EXPECT_GT(crossing, 0);
  EXPECT_GT(kept, 0);
}

TEST(StepModel, AFallIsTerminalWithTheFallReward) {
  const StepModel model = flat_model(ComRule::kFixed);
  const State s = model.start().next;
  Transition t;
  int falls = 0;
  for (int a = 0; a < model.action_count(); ++a) {
    if (model.step(s, a, t) != StepOutcome::kFall) continue;
    ++falls;
    EXPECT_LT(t.next.support.margin_m, 0.0);
    EXPECT_NEAR(t.reward, -100.0 - (t.next.e1_m + t.next.e2_rad), 1e-12);
  }
  EXPECT_GT(falls, 0);  // under the fixed rule most placements leave the COM outside
}

TEST(StepModel, RejectsBadConfig) {
  StepModelConfig c;
  c.grid.cell_m = -1.0;
  EXPECT_THROW(flat_model(ComRule::kFixed, c), Error);
  StepModelConfig r;
  r.robot.shank_length_m = 0.0;
  EXPECT_THROW(flat_model(ComRule::kFixed, r), Error);
  StepModelConfig e;
  e.reward.fall_epsilon_m = -0.1;
  EXPECT_THROW(flat_model(ComRule::kFixed, e), Error);
}

}  // namespace
}  // namespace footfall
