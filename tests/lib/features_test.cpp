#include "footfall/learning/features.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "footfall/error.hpp"
#include "footfall/learning/feature_scaling.hpp"

namespace footfall {
namespace {

/// Feet under the hips of the small robot, the body shifted by (0.01, −0.02)
/// and yawed by 0.1 rad against a path along +x; LF lifts next.
State hand_built_state() {
  const RobotModel robot;
  Stance s = nominal_stance(robot, {0.0, 0.0}, 0.0, 0.0, Leg::kLF);
  s.body.p_WB = {0.01, -0.02, 0.22};
  s.body.yaw_rad = 0.1;
  const auto state = make_state(robot, ReferencePath::straight({-1.0, 0.0}, 0.0, 10.0), s);
  EXPECT_TRUE(state.has_value());
  return *state;
}

TEST(Features, Seed35ValuesForAHandBuiltStance) {
  const RobotModel robot;
  const State s = hand_built_state();
  FeatureVector phi;
  compute_features(FeatureSet::kSeed35, s, phi);
  ASSERT_EQ(phi.size(), 35);
  EXPECT_EQ(phi[0], 0.0);                           // 1 − cos(roll)
  EXPECT_EQ(phi[1], 0.0);                           // 1 − cos(pitch)
  EXPECT_NEAR(phi[2], 1.0 - std::cos(0.1), 1e-15);  // 1 − cos(yaw error)
  EXPECT_NEAR(phi[3], 0.02, 1e-15);                 // e1
  EXPECT_NEAR(phi[4], 0.1, 1e-15);                  // e2
  const double c = std::cos(0.1), sn = std::sin(0.1);
  for (Leg leg : kLegs) {
    const Eigen::Vector2d h = robot.hip_B(leg);
    const double dx = h.x() - 0.01, dy = h.y() + 0.02;  // foot − body, world axes
    const int k = 5 + 3 * index(leg);
    EXPECT_NEAR(phi[k], c * dx + sn * dy, 1e-15) << to_string(leg);
    EXPECT_NEAR(phi[k + 1], -sn * dx + c * dy, 1e-15) << to_string(leg);
    EXPECT_NEAR(phi[k + 2], -0.22, 1e-15) << to_string(leg);
    for (int j = 0; j < 3; ++j) EXPECT_EQ(phi[17 + 3 * index(leg) + j], s.q[index(leg)][j]);
  }
  // Support triangle when LF lifts: RF, LH, RH — half the 0.36 × 0.20 rectangle.
  EXPECT_NEAR(phi[29], 0.036, 1e-15);
  EXPECT_NEAR(phi[30], 0.22, 1e-15);
  EXPECT_EQ(phi[31], 1.0);  // LF lifts next
  EXPECT_EQ(phi[32], 0.0);
  EXPECT_EQ(phi[33], 0.0);
  EXPECT_EQ(phi[34], 0.0);
}

TEST(Features, JointAnglesOfFeetUnderHips) {
  const RobotModel robot;
  const Stance s = nominal_stance(robot, {0.0, 0.0}, 0.0, 0.0, Leg::kRH);
  const auto state = make_state(robot, ReferencePath::straight({0, 0}, 0.0, 1.0), s);
  ASSERT_TRUE(state);
  FeatureVector phi;
  compute_features(FeatureSet::kSeed35, *state, phi);
  const double l = robot.thigh_length_m, h = robot.nominal_height_m;
  const double knee = -std::acos((h * h - 2 * l * l) / (2 * l * l));
  for (Leg leg : kLegs) {
    const int k = 17 + 3 * index(leg);
    EXPECT_NEAR(phi[k], 0.0, 1e-15);
    EXPECT_NEAR(phi[k + 1], -knee / 2, 1e-12);
    EXPECT_NEAR(phi[k + 2], knee, 1e-12);
  }
  EXPECT_EQ(phi[34], 1.0);  // RH lifts next
}

TEST(Features, Seed23DropsTheJointAngles) {
  const State s = hand_built_state();
  FeatureVector full, small;
  compute_features(FeatureSet::kSeed35, s, full);
  compute_features(FeatureSet::kSeed23, s, small);
  ASSERT_EQ(small.size(), 23);
  EXPECT_EQ(small.head<17>(), full.head<17>());
  EXPECT_EQ(small.tail<6>(), full.tail<6>());
  EXPECT_EQ(feature_name(FeatureSet::kSeed23, 17), "support_area");
  EXPECT_EQ(feature_name(FeatureSet::kSeed35, 17), "joint_LF_abduction");
  EXPECT_EQ(feature_name(FeatureSet::kSeed35, 34), "next_RH");
  EXPECT_THROW(feature_set_from_string("seed99"), Error);
}

TEST(FeatureScaling, NominalStanceMapsToZeroOutsideTheOneHot) {
  const RobotModel robot;
  const FeatureScaling scaling = make_scaling(Scaling::kScaled, FeatureSet::kSeed35, robot);
  const Stance s = nominal_stance(robot, {3.0, 0.0}, 0.0, 0.0, Leg::kLF);
  const auto state = make_state(robot, ReferencePath::straight({0, 0}, 0.0, 10.0), s);
  ASSERT_TRUE(state);
  FeatureVector phi;
  compute_features(FeatureSet::kSeed35, *state, phi);
  scaling.apply(phi);
  EXPECT_LT(phi.head<31>().cwiseAbs().maxCoeff(), 1e-12);
  EXPECT_EQ(phi[31], 1.0);
  // Units: a 0.3 m foot offset is one unit for the small robot.
  EXPECT_NEAR(scaling.scale[5], 0.3, 1e-15);
  EXPECT_NEAR(scaling.scale[17], 1.5, 1e-15);
  EXPECT_NEAR(scaling.scale[29], 0.03, 1e-15);
  const FeatureScaling raw = make_scaling(Scaling::kRaw, FeatureSet::kSeed35, robot);
  EXPECT_EQ(raw.centre, Eigen::VectorXd::Zero(35));
  EXPECT_EQ(raw.scale, Eigen::VectorXd::Ones(35));
}

}  // namespace
}  // namespace footfall
