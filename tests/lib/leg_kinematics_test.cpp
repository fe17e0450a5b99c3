#include "footfall/model/leg_kinematics.hpp"

#include "footfall/model/rng.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

namespace footfall {
namespace {

TEST(LegKinematics, StraightLegPointsDown) {
  const RobotModel robot;
  const Eigen::Vector3d p = leg_forward(robot, JointAngles::Zero());
  EXPECT_NEAR(p.x(), 0.0, 1e-15);
  EXPECT_NEAR(p.y(), 0.0, 1e-15);
  EXPECT_NEAR(p.z(), -robot.leg_length_m(), 1e-15);
}

TEST(LegKinematics, SignConventions) {
  const RobotModel robot;
  // Positive abduction moves the foot left (+y); positive flexion moves it back (−x).
  EXPECT_GT(leg_forward(robot, {0.3, 0.0, -0.5}).y(), 0.0);
  EXPECT_LT(leg_forward(robot, {0.0, 0.3, -0.5}).x(), leg_forward(robot, {0.0, 0.0, -0.5}).x());
}

TEST(LegKinematics, InverseOfForwardOverTheJointRange) {
  const RobotModel robot;
  const JointLimits& l = robot.limits;
  int checked = 0;
  constexpr int kSteps = 12;
  for (int i = 0; i <= kSteps; ++i) {
    for (int j = 0; j <= kSteps; ++j) {
      for (int k = 0; k <= kSteps; ++k) {
        const JointAngles q{
            l.abduction_min_rad + (l.abduction_max_rad - l.abduction_min_rad) * i / kSteps,
            l.flexion_min_rad + (l.flexion_max_rad - l.flexion_min_rad) * j / kSteps,
            l.knee_min_rad + (l.knee_max_rad - l.knee_min_rad) * k / kSteps};
        // The leg's workspace is below the hip in the leg plane; above it the
        // abduction angle is ambiguous by π and IK keeps the lower branch.
        const double z_leg =
            -robot.thigh_length_m * std::cos(q[1]) - robot.shank_length_m * std::cos(q[1] + q[2]);
        if (z_leg > -1e-3) continue;
        const Eigen::Vector3d p = leg_forward(robot, q);
        const auto back = leg_inverse(robot, p);
        ASSERT_TRUE(back.has_value()) << q.transpose();
        EXPECT_NEAR((*back - q).cwiseAbs().maxCoeff(), 0.0, 1e-9) << q.transpose();
        EXPECT_NEAR((leg_forward(robot, *back) - p).norm(), 0.0, 1e-12);
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 1000);
}

TEST(LegKinematics, FailsOutsideReach) {
  const RobotModel robot;
  const double reach = robot.leg_length_m();
  EXPECT_FALSE(leg_inverse(robot, {0.0, 0.0, -(reach + 1e-6)}));
  EXPECT_FALSE(leg_inverse(robot, {0.25, 0.0, -0.25}));  // 0.354 m away
  EXPECT_FALSE(leg_inverse(robot, {0.0, 0.0, 0.0}));     // at the hip
  EXPECT_FALSE(leg_inverse(robot, {std::nan(""), 0.0, -0.2}));
}

TEST(LegKinematics, FailsOutsideJointLimits) {
  const RobotModel robot;
  // Within reach, but the abduction would be atan2(0.2, 0.1) = 1.1 rad > 0.6.
  EXPECT_FALSE(leg_inverse(robot, {0.0, 0.2, -0.1}));
  // Fully stretched: the knee would be 0, above its −0.05 rad limit.
  EXPECT_FALSE(leg_inverse(robot, {0.0, 0.0, -(robot.leg_length_m() - 1e-9)}));
}

TEST(LegKinematics, FootUnderHipClosedForm) {
  const RobotModel robot;  // equal thigh and shank
  const double h = 0.22;
  const auto q = leg_inverse(robot, {0.0, 0.0, -h});
  ASSERT_TRUE(q);
  const double l = robot.thigh_length_m;
  const double knee = -std::acos((h * h - 2 * l * l) / (2 * l * l));
  EXPECT_NEAR((*q)[0], 0.0, 1e-15);
  EXPECT_NEAR((*q)[2], knee, 1e-12);
  EXPECT_NEAR((*q)[1], -knee / 2.0, 1e-12);
}

}  // namespace
}  // namespace footfall

namespace footfall {
namespace {

// LegReach must give leg_inverse's answer, without trigonometry, for points
// all over (and beyond) the workspace. Disagreement is allowed only within a
// hair of a joint limit, where the two sides round differently.
TEST(LegReach, AgreesWithInverseKinematics) {
  for (const RobotModel& robot : {robot_preset("small"), robot_preset("medium")}) {
    const LegReach reach(robot);
    Rng rng(42);
    const double L = robot.leg_length_m();
    int feasible = 0;
    for (int i = 0; i < 200000; ++i) {
      const Eigen::Vector3d p{(rng.uniform01() * 2 - 1) * L, (rng.uniform01() * 2 - 1) * L,
                              (rng.uniform01() * 2 - 1) * L};
      const bool ik = leg_inverse(robot, p).has_value();
      feasible += ik ? 1 : 0;
      EXPECT_EQ(reach.reachable(p), ik) << robot.name << " " << p.transpose();
    }
    EXPECT_GT(feasible, 10000) << robot.name;  // the sample covers the workspace
  }
}

TEST(LegReach, RejectsWhatIkRejects) {
  const RobotModel robot;
  const LegReach reach(robot);
  EXPECT_FALSE(reach.reachable({0.0, 0.0, -(robot.leg_length_m() + 1e-6)}));
  EXPECT_FALSE(reach.reachable({0.0, 0.2, -0.1}));  // abduction beyond 0.6 rad
  EXPECT_FALSE(reach.reachable({0.0, 0.0, 0.1}));   // above the hip
  EXPECT_FALSE(reach.reachable({std::nan(""), 0.0, -0.2}));
  EXPECT_TRUE(reach.reachable({0.0, 0.0, -0.22}));
  EXPECT_TRUE(reach.reachable({0.1, 0.03, -0.2}));
}

// solvable() must be leg_inverse's answer exactly, everywhere: at random
// points and at points a hair either side of every joint limit, where the
// trig-free tests hand over to leg_inverse.
TEST(LegReach, SolvableIsExactlyInverseKinematics) {
  for (const RobotModel& robot : {robot_preset("small"), robot_preset("medium")}) {
    const LegReach reach(robot);
    Rng rng(7);
    const double L = robot.leg_length_m();
    int feasible = 0;
    for (int i = 0; i < 200000; ++i) {
      const Eigen::Vector3d p{(rng.uniform01() * 2 - 1) * L, (rng.uniform01() * 2 - 1) * L,
                              (rng.uniform01() * 2 - 1) * L};
      const bool ik = leg_inverse(robot, p).has_value();
      feasible += ik ? 1 : 0;
      ASSERT_EQ(reach.solvable(p), ik) << robot.name << " " << p.transpose();
    }
    EXPECT_GT(feasible, 10000) << robot.name;
    // Feet whose angles sit on, just inside and just outside each limit
    // (the other two joints mid-range), at offsets around the 1e-9 rad
    // tolerance and the 1e-10 rad band.
    const JointLimits& l = robot.limits;
    const std::array<std::array<double, 2>, 3> limits{{{l.abduction_min_rad, l.abduction_max_rad},
                                                       {l.flexion_min_rad, l.flexion_max_rad},
                                                       {l.knee_min_rad, l.knee_max_rad}}};
    const std::array<double, 13> offsets{0.0,  1e-12, -1e-12, 1e-10,   -1e-10, 9e-10, -9e-10,
                                         1e-9, -1e-9, 1.1e-9, -1.1e-9, 1e-6,   -1e-6};
    int near_accepted = 0, near_rejected = 0;
    for (int j = 0; j < 3; ++j) {
      for (int side = 0; side < 2; ++side) {
        for (double off : offsets) {
          JointAngles q;
          for (int k = 0; k < 3; ++k) q[k] = 0.5 * (limits[k][0] + limits[k][1]);
          q[j] = limits[j][side] + off;
          const Eigen::Vector3d p = leg_forward(robot, q);
          const bool ik = leg_inverse(robot, p).has_value();
          (ik ? near_accepted : near_rejected) += 1;
          EXPECT_EQ(reach.solvable(p), ik)
              << robot.name << " joint " << j << " side " << side << " offset " << off;
        }
      }
    }
    EXPECT_GT(near_accepted, 0);
    EXPECT_GT(near_rejected, 0);
  }
}

}  // namespace
}  // namespace footfall
