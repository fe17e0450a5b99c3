// The step transition on a foothold map: heights from the map, masking of
// invalid cells and over-high steps, the body following the feet.

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "footfall/learning/feature_scaling.hpp"
#include "footfall/learning/features.hpp"
#include "footfall/learning/step_model.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using footfall::testing::expect_error;

/// A 3 m × 1 m map, flat at z = 0 up to x = `step_x`, then at `rise`.
std::shared_ptr<FootholdMap> step_map(double step_x, float rise, double gap_x = -1.0) {
  HeightGrid g = HeightGrid::flat({0.0, -0.5}, 150, 50, 0.02);
  for (int j = 0; j < g.geometry.ny; ++j) {
    for (int i = 0; i < g.geometry.nx; ++i) {
      const double x = g.geometry.centre_W(i, j).x();
      if (x >= step_x) g.at(i, j) = rise;
      if (gap_x > 0.0 && x >= gap_x && x < gap_x + 0.5) g.at(i, j) = std::nanf("");
    }
  }
  return std::make_shared<FootholdMap>(FootholdMap::from_heights(g));
}

StepModel terrain_model(std::shared_ptr<FootholdMap> map) {
  StepModelConfig c;
  c.terrain = std::move(map);
  return StepModel(c, ReferencePath({{0.5, 0.0}, {2.6, 0.0}}));
}

TEST(StepModelTerrain, FeetTakeTheirHeightFromTheMap) {
  const StepModel model = terrain_model(step_map(0.5, 0.04F));  // hind feet low, front feet high
  const Transition start = model.start();
  ASSERT_EQ(start.outcome, StepOutcome::kStable);
  const Stance& st = start.next.stance;
  EXPECT_FLOAT_EQ(st.foot(Leg::kLH).z(), 0.0F);
  EXPECT_FLOAT_EQ(st.foot(Leg::kLF).z(), 0.04F);
  // The body follows the feet: 2 cm above-average height, nose up (negative pitch).
  EXPECT_NEAR(st.body.p_WB.z(), 0.02 + model.config().robot.nominal_height_m, 1e-6);
  EXPECT_LT(st.body.pitch_rad, -0.05);
  EXPECT_NEAR(st.body.roll_rad, 0.0, 1e-9);
}

TEST(StepModelTerrain, EveryFeasibleStepLandsOnAValidCell) {
  const auto map = step_map(0.9, 0.05F, 1.3);
  const StepModel model = terrain_model(map);
  State s = model.start().next;
  Transition t;
  int feasible = 0, masked = 0;
  for (int k = 0; k < 30; ++k) {
    int chosen = -1;
    for (int a = 0; a < model.action_count(); ++a) {
      if (model.step(s, a, t) == StepOutcome::kInfeasible) {
        ++masked;
        EXPECT_NE(t.masked_by, MaskReason::kNone);
        continue;
      }
      ++feasible;
      EXPECT_EQ(t.masked_by, MaskReason::kNone);
      const Leg leg = s.stance.next_leg;
      const Eigen::Vector3d f = t.next.stance.foot(leg);
      const FootholdCell* c = map->at(f.x(), f.y());
      ASSERT_NE(c, nullptr);
      EXPECT_TRUE(c->valid());
      EXPECT_FLOAT_EQ(static_cast<float>(f.z()), c->height_m);
      EXPECT_LE(std::abs(t.next.step_dz_m), model.config().robot.max_step_height_m);
      EXPECT_FLOAT_EQ(t.next.ground[index(leg)].edge_distance_m, c->edge_distance_m);
      if (t.outcome == StepOutcome::kStable) chosen = a;  // the last stable action: the longest
    }
    if (chosen < 0) break;
    ASSERT_EQ(model.step(s, chosen, t), StepOutcome::kStable);
    s = t.next;
  }
  EXPECT_GT(feasible, 0);
  EXPECT_GT(masked, 0);  // the step edge and the gap mask some targets
}

TEST(StepModelTerrain, StepsHigherThanTheRobotCanTakeAreMasked) {
  const RobotModel robot;
  // A wall of twice the largest step, just ahead of the front feet.
  const StepModel model = terrain_model(step_map(0.78, 2.0F * robot.max_step_height_m));
  const State s = model.start().next;
  Transition t;
  for (int a = 0; a < model.action_count(); ++a) {
    if (model.step(s, a, t) == StepOutcome::kInfeasible) continue;
    EXPECT_LT(t.next.stance.foot(s.stance.next_leg).z(), 0.01);
  }
  {
    // LH lifts first; after it, LF's targets on the wall say why they are masked.
    int a = 0;
    while (model.step(s, a, t) != StepOutcome::kStable) ++a;
    const State lf = t.next;
    ASSERT_EQ(lf.stance.next_leg, Leg::kLF);
    int too_high = 0;
    for (int b = 0; b < model.action_count(); ++b)
      too_high += model.step(lf, b, t) == StepOutcome::kInfeasible &&
                  t.masked_by == MaskReason::kStepTooHigh;
    EXPECT_GT(too_high, 0);
  }
  // The same map with a small step is climbable.
  const StepModel low = terrain_model(step_map(0.78, 0.5F * robot.max_step_height_m));
  State f = low.start().next;
  bool climbed = false;
  for (int k = 0; k < 8 && !climbed; ++k) {
    int best = -1;
    for (int a = 0; a < low.action_count(); ++a)
      if (low.step(f, a, t) == StepOutcome::kStable) best = a;
    ASSERT_GE(best, 0);
    low.step(f, best, t);
    f = t.next;
    for (Leg leg : kLegs) climbed = climbed || f.stance.foot(leg).z() > 0.01;
  }
  EXPECT_TRUE(climbed);
}

/// How many of LF's actions (after LH's first stable step) land on the riser
/// ahead, and how many are masked as too high.
std::array<int, 2> lf_onto_riser(float rise) {
  const StepModel model = terrain_model(step_map(0.78, rise));
  const State s = model.start().next;
  Transition t;
  int a = 0;
  while (model.step(s, a, t) != StepOutcome::kStable) ++a;
  const State lf = t.next;
  std::array<int, 2> count{0, 0};
  for (int b = 0; b < model.action_count(); ++b) {
    const StepOutcome o = model.step(lf, b, t);
    count[0] += o != StepOutcome::kInfeasible && t.next.stance.foot(Leg::kLF).z() > 0.5 * rise;
    count[1] += o == StepOutcome::kInfeasible && t.masked_by == MaskReason::kStepTooHigh;
  }
  return count;
}

TEST(StepModelTerrain, AStepOfExactlyTheMaxStepHeightIsAllowedAndOneMillimetreMoreIsNot) {
  const float limit = static_cast<float>(RobotModel{}.max_step_height_m);  // 0.08F > 0.08
  const std::array<int, 2> at_limit = lf_onto_riser(limit);
  EXPECT_GT(at_limit[0], 0) << "no foot lands on a riser of exactly the limit";
  EXPECT_EQ(at_limit[1], 0);
  const std::array<int, 2> above = lf_onto_riser(limit + 0.001F);
  EXPECT_EQ(above[0], 0);
  EXPECT_GT(above[1], 0);
}

/// The medium robot on a 3 m × 1 m map at `top` up to x = 0.9, at 0 beyond:
/// a step down just ahead of its front feet.
StepModel medium_above_a_step_down(float top) {
  HeightGrid g = HeightGrid::flat({0.0, -0.5}, 150, 50, 0.02);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i)
      if (g.geometry.centre_W(i, j).x() < 0.9) g.at(i, j) = top;
  StepModelConfig c;
  c.robot = robot_preset("medium");
  c.grid = action_grid_preset("nav144", c.robot.grid_cell_m);
  c.terrain = std::make_shared<FootholdMap>(FootholdMap::from_heights(g));
  return StepModel(c, ReferencePath({{0.5, 0.0}, {2.6, 0.0}}));
}

TEST(StepModelTerrain, AStepDownOfTheMaxStepHeightIsReachedByCrouching) {
  // From level feet 0.20 m up, a foot 0.20 m lower is 0.65 m below its hip at
  // the nominal 0.45 m height: beyond the 0.6 m leg unless the body crouches.
  const RobotModel robot = robot_preset("medium");
  const StepModel model = medium_above_a_step_down(static_cast<float>(robot.max_step_height_m));
  Transition t;
  // A hind leg lifts first, as far forward as it can (it stays on top); then
  // a front leg's targets below.
  const State start = model.start().next;
  int forward = -1;
  double farthest_m = -std::numeric_limits<double>::infinity();
  for (int a = 0; a < model.action_count(); ++a)
    if (model.step(start, a, t) == StepOutcome::kStable &&
        t.next.stance.body.p_WB.x() > farthest_m) {
      farthest_m = t.next.stance.body.p_WB.x();
      forward = a;
    }
  ASSERT_GE(forward, 0);
  model.step(start, forward, t);
  const State s = t.next;
  ASSERT_TRUE(s.stance.next_leg == Leg::kLF || s.stance.next_leg == Leg::kRF);
  int down = 0;
  double lowest_m = std::numeric_limits<double>::infinity();  // body over the feet's mean
  for (int b = 0; b < model.action_count(); ++b) {
    if (model.step(s, b, t) == StepOutcome::kInfeasible) continue;
    if (t.next.stance.foot(s.stance.next_leg).z() > 0.01) continue;
    ++down;
    double mean_z = 0.0;
    for (Leg leg : kLegs) mean_z += 0.25 * t.next.stance.foot(leg).z();
    lowest_m = std::min(lowest_m, t.next.stance.body.p_WB.z() - mean_z);
  }
  EXPECT_GT(down, 0) << "no foot steps down a riser of the robot's step height";
  EXPECT_LT(lowest_m, robot.nominal_height_m - 1e-6) << "the body never crouched";
  EXPECT_GE(lowest_m, robot.nominal_height_m - robot.max_step_height_m - 1e-9);
}

TEST(StepModelTerrain, OnLevelGroundTheBodyNeverCrouches) {
  // Crouching buys reach only where the feet's heights differ: on a level
  // floor every stable step keeps the nominal height over the feet.
  const StepModel model = medium_above_a_step_down(0.0F);
  const double nominal = robot_preset("medium").nominal_height_m;
  State s = model.start().next;
  Transition t;
  int stable = 0;
  for (int k = 0; k < 6; ++k) {
    int last = -1;
    for (int a = 0; a < model.action_count(); ++a) {
      if (model.step(s, a, t) != StepOutcome::kStable) continue;
      ++stable;
      last = a;
      EXPECT_NEAR(t.next.stance.body.p_WB.z(), nominal, 1e-9);
    }
    ASSERT_GE(last, 0);
    model.step(s, last, t);
    s = t.next;
  }
  EXPECT_GT(stable, 100);
}

TEST(StepModelTerrain, AStartOnInvalidGroundIsAnError) {
  const StepModel model = terrain_model(step_map(0.3, 0.04F, 0.2));  // a gap under the hind feet
  expect_error([&] { (void)model.start(); }, {"start pose", "no valid foothold", "no_support"});
  expect_error([&] { (void)model.start({-5.0, 0.0}, 0.0); }, {"off the terrain"});
}

TEST(StepModelTerrain, Terrain39HasTheGroundUnderTheFeet) {
  const StepModel model = terrain_model(step_map(0.9, 0.05F));
  const State s = model.start().next;
  FeatureVector phi;
  compute_features(FeatureSet::kTerrain39, s, phi);
  ASSERT_EQ(phi.size(), 39);
  EXPECT_EQ(feature_name(FeatureSet::kTerrain39, 23), "bias");
  EXPECT_EQ(phi[23], 1.0);
  EXPECT_EQ(feature_name(FeatureSet::kTerrain39, 24), "margin");
  EXPECT_DOUBLE_EQ(phi[24], s.support.margin_m);
  EXPECT_EQ(feature_name(FeatureSet::kTerrain39, 25), "reach_slack");
  EXPECT_GT(phi[25], 0.0);
  EXPECT_LT(phi[25], 1.0);
  EXPECT_EQ(feature_name(FeatureSet::kTerrain39, 26), "slope_LF");
  EXPECT_EQ(feature_name(FeatureSet::kTerrain39, 28), "edge_distance_LF");
  EXPECT_EQ(feature_name(FeatureSet::kTerrain39, 37), "edge_distance_RH");
  EXPECT_EQ(feature_name(FeatureSet::kTerrain39, 38), "step_dz");
  for (int i = 0; i < 4; ++i) EXPECT_LE(phi[28 + 3 * i], kEdgeFeatureCap_m);
  // The first 23 are seed23's.
  FeatureVector seed;
  compute_features(FeatureSet::kSeed23, s, seed);
  EXPECT_EQ(phi.head(23), seed);
  // Scaling: the bias is neither centred nor scaled.
  const FeatureScaling sc = make_scaling(Scaling::kScaled, FeatureSet::kTerrain39, RobotModel{});
  EXPECT_EQ(sc.centre[23], 0.0);
  EXPECT_EQ(sc.scale[23], 1.0);
}

/// Every field of two transitions but the joint angles, bit for bit.
void expect_same_but_joint_angles(const Transition& a, const Transition& b, const std::string& at) {
  ASSERT_EQ(a.outcome, b.outcome) << at;
  EXPECT_EQ(a.masked_by, b.masked_by) << at;
  if (a.outcome == StepOutcome::kInfeasible) return;
  EXPECT_EQ(a.reward, b.reward) << at;
  EXPECT_EQ(a.com_fell_back, b.com_fell_back) << at;
  const State& x = a.next;
  const State& y = b.next;
  for (Leg leg : kLegs) {
    EXPECT_EQ(x.stance.foot(leg), y.stance.foot(leg)) << at;
    EXPECT_EQ(y.q[index(leg)], Eigen::Vector3d::Zero()) << at;
    EXPECT_EQ(x.ground[index(leg)].edge_distance_m, y.ground[index(leg)].edge_distance_m) << at;
  }
  EXPECT_EQ(x.stance.next_leg, y.stance.next_leg) << at;
  EXPECT_EQ(x.stance.body.p_WB, y.stance.body.p_WB) << at;
  EXPECT_EQ(x.stance.body.roll_rad, y.stance.body.roll_rad) << at;
  EXPECT_EQ(x.stance.body.pitch_rad, y.stance.body.pitch_rad) << at;
  EXPECT_EQ(x.stance.body.yaw_rad, y.stance.body.yaw_rad) << at;
  EXPECT_EQ(x.R_WB, y.R_WB) << at;
  EXPECT_EQ(x.support.margin_m, y.support.margin_m) << at;
  EXPECT_EQ(x.support.area_m2, y.support.area_m2) << at;
  EXPECT_EQ(x.path.arclength_m, y.path.arclength_m) << at;
  EXPECT_EQ(x.yaw_error_rad, y.yaw_error_rad) << at;
  EXPECT_EQ(x.reach_slack, y.reach_slack) << at;
  EXPECT_EQ(x.step_dz_m, y.step_dz_m) << at;
  FeatureVector fx, fy;
  compute_features(FeatureSet::kTerrain39, x, fx);
  compute_features(FeatureSet::kTerrain39, y, fy);
  EXPECT_EQ(fx, fy) << at;
}

// A step model without joint angles takes the same steps as one with them:
// every action from every state of a walk over a rise and a gap (the stance
// and the masks changing as it goes), and the same start. The walk
// takes the first stable action of the full model.
TEST(StepModelTerrain, WithoutJointAnglesEveryTransitionIsTheSameButTheAngles) {
  const auto map = step_map(0.9, 0.05F, 1.3);
  for (ComRule rule : {ComRule::kIncentre, ComRule::kFixed}) {
    StepModelConfig c;
    c.terrain = map;
    c.com_rule = rule;
    c.keep_feet_on_their_side = true;
    const StepModel full(c, ReferencePath({{0.5, 0.0}, {2.6, 0.0}}));
    c.joint_angles = false;
    const StepModel bare(c, ReferencePath({{0.5, 0.0}, {2.6, 0.0}}));
    const Transition s0 = full.start();
    expect_same_but_joint_angles(s0, bare.start(), "start");
    State s = s0.next;
    Transition a, b;
    int feasible = 0, masked = 0;
    for (int k = 0; k < 40; ++k) {
      int chosen = -1;
      for (int act = 0; act < full.action_count(); ++act) {
        full.step(s, act, a);
        bare.step(s, act, b);
        expect_same_but_joint_angles(
            a, b, "step " + std::to_string(k) + " action " + std::to_string(act));
        (a.outcome == StepOutcome::kInfeasible ? masked : feasible) += 1;
        if (chosen < 0 && a.outcome == StepOutcome::kStable && act % 7 >= 4) chosen = act;
      }
      if (chosen < 0) break;
      full.step(s, chosen, a);
      s = a.next;
    }
    EXPECT_GT(feasible, 100);
    EXPECT_GT(masked, 20);
  }
}

}  // namespace
}  // namespace footfall
