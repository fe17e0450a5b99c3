#include "footfall/stability/com_rule.hpp"

#include <gtest/gtest.h>

#include "footfall/error.hpp"
#include "footfall/model/stance.hpp"
#include "footfall/stability/support_triangle.hpp"

namespace footfall {
namespace {

TEST(ComRule, NameTableRoundTrips) {
  for (std::string_view name : com_rule_names())
    EXPECT_EQ(to_string(com_rule_from_string(name)), name);
  EXPECT_THROW(com_rule_from_string("teleport"), Error);
}

TEST(ComRule, TargetsOfEachRule) {
  const RobotModel robot;
  const Stance s = nominal_stance(robot, {0.0, 0.0}, 0.0, 0.0, Leg::kLH);
  const ComRuleOptions o;
  const Eigen::Vector2d fixed =
      com_target(ComRule::kFixed, s.p_WF, Leg::kLF, {0.1, 0.2}, {1.0, 0.0}, o);
  EXPECT_NEAR((fixed - Eigen::Vector2d(0.11, 0.2)).norm(), 0.0, 1e-15);
  const Eigen::Vector2d turned =
      com_target(ComRule::kFixed, s.p_WF, Leg::kLF, {0.0, 0.0}, {0.0, 1.0}, o);
  EXPECT_NEAR((turned - Eigen::Vector2d(0.0, 0.01)).norm(), 0.0, 1e-15);

  // Lifting LF leaves RF (0.18, −0.1), LH (−0.18, 0.1), RH (−0.18, −0.1).
  const Eigen::Vector2d c = com_target(ComRule::kCentroid, s.p_WF, Leg::kLF, {0, 0}, {1.0, 0.0}, o);
  EXPECT_NEAR((c - Eigen::Vector2d(-0.06, -0.1 / 3)).norm(), 0.0, 1e-15);
  const Eigen::Vector2d i = com_target(ComRule::kIncentre, s.p_WF, Leg::kLF, {0, 0}, {1.0, 0.0}, o);
  const double r = (0.36 + 0.2 - std::hypot(0.36, 0.2)) / 2.0;  // inradius of a right triangle
  EXPECT_NEAR((i - Eigen::Vector2d(-0.18 + r, -0.1 + r)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(swing_support(s.p_WF, Leg::kLF, i).margin_m, r, 1e-15);
}

}  // namespace
}  // namespace footfall
