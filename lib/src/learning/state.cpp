#include "footfall/learning/state.hpp"

#include <cmath>

#include "footfall/stability/support_triangle.hpp"

namespace footfall {

Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  const double cy = std::cos(yaw_rad), sy = std::sin(yaw_rad);
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

bool make_state_into(const RobotModel& robot, const ReferencePath& path, const Stance& stance,
                     State& out) {
  out.stance = stance;
  const BodyPose& body = stance.body;
  out.R_WB = rotation_rpy(body.roll_rad, body.pitch_rad, body.yaw_rad);
  for (Leg leg : kLegs) {
    const Eigen::Vector2d h = robot.hip_B(leg);
    const Eigen::Vector3d p_BF = out.R_WB.transpose() * (stance.foot(leg) - body.p_WB);
    const auto q = leg_inverse(robot, p_BF - Eigen::Vector3d(h.x(), h.y(), 0.0));
    if (!q) return false;
    out.q[index(leg)] = *q;
  }
  const Eigen::Vector2d com = body.p_WB.head<2>();
  out.support = swing_support(stance.p_WF, stance.next_leg, com);
  out.path = path.project(com);
  out.yaw_error_rad = wrap_angle(body.yaw_rad - out.path.tangent_yaw_rad);
  out.e1_m = out.path.distance_m;
  out.e2_rad = std::abs(out.yaw_error_rad);
  return true;
}

std::optional<State> make_state(const RobotModel& robot, const ReferencePath& path,
                                const Stance& stance) {
  State s;
  if (!make_state_into(robot, path, stance, s)) return std::nullopt;
  return s;
}

}  // namespace footfall
