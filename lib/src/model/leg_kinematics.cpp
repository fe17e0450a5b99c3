#include "footfall/model/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace footfall {

namespace {
// Rounding puts a configuration that sits exactly on a limit a few ulps
// outside it; such a solution is accepted and clamped onto the limit.
constexpr double kLimitTolerance_rad = 1e-9;

bool clamp_into(double lo, double hi, double& q) {
  if (q < lo - kLimitTolerance_rad || q > hi + kLimitTolerance_rad) return false;
  q = std::clamp(q, lo, hi);
  return true;
}
}  // namespace

Eigen::Vector3d leg_forward(const RobotModel& robot, const JointAngles& q) {
  const double l1 = robot.thigh_length_m;
  const double l2 = robot.shank_length_m;
  // Sagittal plane of the leg (after abduction): x forward, z' down the leg.
  const double x = -l1 * std::sin(q[1]) - l2 * std::sin(q[1] + q[2]);
  const double z = -l1 * std::cos(q[1]) - l2 * std::cos(q[1] + q[2]);
  // Abduction rotates that plane about the body x axis.
  return {x, -z * std::sin(q[0]), z * std::cos(q[0])};
}

bool within_limits(const RobotModel& robot, const JointAngles& q) {
  const JointLimits& l = robot.limits;
  return q[0] >= l.abduction_min_rad && q[0] <= l.abduction_max_rad && q[1] >= l.flexion_min_rad &&
         q[1] <= l.flexion_max_rad && q[2] >= l.knee_min_rad && q[2] <= l.knee_max_rad;
}

std::optional<JointAngles> leg_inverse(const RobotModel& robot, const Eigen::Vector3d& p_HF) {
  const double l1 = robot.thigh_length_m;
  const double l2 = robot.shank_length_m;
  const double r2 = p_HF.y() * p_HF.y() + p_HF.z() * p_HF.z();  // squared reach in the y-z plane
  const double d2 = p_HF.x() * p_HF.x() + r2;
  const double reach = l1 + l2;
  if (!(d2 <= reach * reach) || r2 <= 0.0) return std::nullopt;  // also rejects NaN
  const double abduction = std::atan2(p_HF.y(), -p_HF.z());
  const double u = std::sqrt(r2);  // distance down the leg plane
  const double v = -p_HF.x();      // backward component
  const double c = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (c > 1.0 || c < -1.0) return std::nullopt;
  const double knee = -std::acos(c);
  // flexion = atan2(v, u) − atan2(B, A) with B = l2·sin(knee), A = l1 + l2·cos(knee),
  // folded into one atan2 by the angle-difference identity.
  const double B = -l2 * std::sqrt(1.0 - c * c);
  const double A = l1 + l2 * c;
  const double flexion = std::atan2(v * A - u * B, u * A + v * B);
  JointAngles q{abduction, flexion, knee};
  const JointLimits& l = robot.limits;
  if (!clamp_into(l.abduction_min_rad, l.abduction_max_rad, q[0]) ||
      !clamp_into(l.flexion_min_rad, l.flexion_max_rad, q[1]) ||
      !clamp_into(l.knee_min_rad, l.knee_max_rad, q[2]))
    return std::nullopt;
  return q;
}

}  // namespace footfall
