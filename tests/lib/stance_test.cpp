#include "footfall/model/stance.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "footfall/error.hpp"
#include "footfall/model/leg.hpp"

namespace footfall {
namespace {

TEST(Legs, ReportSequenceIsOneFourTwoThree) {
  // 1 = LF, 4 = RH, 2 = RF, 3 = LH.
  EXPECT_EQ(next_in_sequence(Leg::kLF), Leg::kRH);
  EXPECT_EQ(next_in_sequence(Leg::kRH), Leg::kRF);
  EXPECT_EQ(next_in_sequence(Leg::kRF), Leg::kLH);
  EXPECT_EQ(next_in_sequence(Leg::kLH), Leg::kLF);
  EXPECT_EQ(report_number(Leg::kRH), 4);
  EXPECT_EQ(leg_from_string("3"), Leg::kLH);
  EXPECT_EQ(leg_from_string("RF"), Leg::kRF);
  EXPECT_THROW(leg_from_string("XX"), Error);
}

TEST(Stance, NominalStanceHasFeetUnderHips) {
  const RobotModel robot;
  const Stance s = nominal_stance(robot, {1.0, 2.0}, 0.3, 0.5, Leg::kLH);
  for (Leg leg : kLegs) {
    const Eigen::Vector3d hip = s.hip_W(robot, leg);
    EXPECT_NEAR((hip.head<2>() - s.foot(leg).head<2>()).norm(), 0.0, 1e-12);
    EXPECT_NEAR(hip.z() - s.foot(leg).z(), robot.nominal_height_m, 1e-12);
  }
  EXPECT_NEAR(s.body.yaw_rad, 0.3, 1e-12);
  EXPECT_NEAR(s.body.p_WB.z(), 0.5 + robot.nominal_height_m, 1e-12);
  EXPECT_EQ(s.body.roll_rad, 0.0);
  EXPECT_EQ(s.body.pitch_rad, 0.0);
}

TEST(Stance, BodyFollowsFeetOnASlope) {
  const RobotModel robot;
  // Feet on the plane z = 0.2 x + 0.1 y: ground rises ahead and to the left.
  std::array<Eigen::Vector3d, 4> feet;
  for (Leg leg : kLegs) {
    const Eigen::Vector2d h = robot.hip_B(leg);
    feet[index(leg)] = {h.x(), h.y(), 0.2 * h.x() + 0.1 * h.y()};
  }
  const BodyPose pose = body_following_feet(robot, feet, {0.0, 0.0});
  EXPECT_NEAR(pose.yaw_rad, 0.0, 1e-12);
  EXPECT_NEAR(pose.pitch_rad, -std::atan(0.2), 1e-12);  // nose up
  EXPECT_NEAR(pose.roll_rad, std::atan(0.1), 1e-12);    // left side up
  EXPECT_NEAR(pose.p_WB.z(), robot.nominal_height_m, 1e-12);
}

TEST(Stance, WrapAngle) {
  constexpr double kPi = std::numbers::pi;
  EXPECT_NEAR(wrap_angle(3 * kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(-kPi), kPi, 1e-12);
  EXPECT_NEAR(wrap_angle(0.5), 0.5, 1e-15);
  EXPECT_NEAR(wrap_angle(-2 * kPi + 0.1), 0.1, 1e-12);
}

TEST(RobotModel, PresetsAndValidation) {
  EXPECT_NO_THROW(robot_preset("small").validate());
  EXPECT_NO_THROW(robot_preset("medium").validate());
  EXPECT_GT(robot_preset("medium").leg_length_m(), robot_preset("small").leg_length_m());
  EXPECT_THROW(robot_preset("huge"), Error);
  RobotModel zero_leg;
  zero_leg.thigh_length_m = 0.0;
  EXPECT_THROW(zero_leg.validate(), Error);
  RobotModel nan_body;
  nan_body.body_width_m = std::nan("");
  EXPECT_THROW(nan_body.validate(), Error);
  RobotModel too_tall;
  too_tall.nominal_height_m = 0.5;
  EXPECT_THROW(too_tall.validate(), Error);
  RobotModel empty_limits;
  empty_limits.limits.knee_min_rad = 0.0;
  empty_limits.limits.knee_max_rad = -1.0;
  EXPECT_THROW(empty_limits.validate(), Error);
}

}  // namespace
}  // namespace footfall
