#include "footfall/learning/state.hpp"

#include <algorithm>
#include <cmath>

#include "footfall/stability/support_triangle.hpp"

namespace footfall {

Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  return rotation_rpy(roll_rad, pitch_rad, std::cos(yaw_rad), std::sin(yaw_rad));
}

Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double cy, double sy) {
  if (roll_rad == 0.0 && pitch_rad == 0.0) {  // level body: the common case on flat ground
    Eigen::Matrix3d R;
    R << cy, -sy, 0.0, sy, cy, 0.0, 0.0, 0.0, 1.0;
    return R;
  }
  const double cr = std::cos(roll_rad), sr = std::sin(roll_rad);
  const double cp = std::cos(pitch_rad), sp = std::sin(pitch_rad);
  Eigen::Matrix3d R;
  R << cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,  //
      sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,   //
      -sp, cp * sr, cp * cr;
  return R;
}

bool solve_legs(const RobotModel& robot, const Stance& stance, const Eigen::Matrix3d& R_WB,
                std::array<JointAngles, 4>& q) {
  double longest2 = 0.0;
  return solve_legs(robot, stance, R_WB, q, longest2);
}

bool solve_legs(const RobotModel& robot, const Stance& stance, const Eigen::Matrix3d& R_WB,
                std::array<JointAngles, 4>& q, double& longest2) {
  // Distances first: most unreachable poses fail on plain reach, before any trig.
  const double reach2 = robot.leg_length_m() * robot.leg_length_m();
  std::array<Eigen::Vector3d, 4> p_HF;
  longest2 = 0.0;
  for (Leg leg : kLegs) {
    p_HF[index(leg)] = foot_from_hip_B(robot, stance, R_WB, leg);
    const double d2 = p_HF[index(leg)].squaredNorm();
    if (!(d2 <= reach2)) return false;
    longest2 = std::max(longest2, d2);
  }
  for (Leg leg : kLegs) {
    const auto solution = leg_inverse(robot, p_HF[index(leg)]);
    if (!solution) return false;
    q[index(leg)] = *solution;
  }
  return true;
}

double reach_slack(const RobotModel& robot, const State& s) {
  double longest2 = 0.0;
  for (Leg leg : kLegs)
    longest2 = std::max(longest2, foot_from_hip_B(robot, s.stance, s.R_WB, leg).squaredNorm());
  return reach_slack_of(robot, longest2);
}

double reach_slack_of(const RobotModel& robot, double longest2) {
  return 1.0 - std::sqrt(longest2) / robot.leg_length_m();
}

void complete_state(const ReferencePath& path, State& out) {
  const Eigen::Vector2d com = out.stance.body.p_WB.head<2>();
  out.support = swing_support(out.stance.p_WF, out.stance.next_leg, com);
  out.path = path.project(com);
  out.yaw_error_rad = wrap_angle(out.stance.body.yaw_rad - out.path.tangent_yaw_rad);
  out.e1_m = out.path.distance_m;
  out.e2_rad = std::abs(out.yaw_error_rad);
}

bool make_state_into(const RobotModel& robot, const ReferencePath& path, const Stance& stance,
                     State& out) {
  out.stance = stance;
  const BodyPose& body = stance.body;
  out.R_WB = rotation_rpy(body.roll_rad, body.pitch_rad, body.yaw_rad);
  double longest2 = 0.0;
  if (!solve_legs(robot, out.stance, out.R_WB, out.q, longest2)) return false;
  complete_state(path, out);
  out.reach_slack = reach_slack_of(robot, longest2);
  return true;
}

std::optional<State> make_state(const RobotModel& robot, const ReferencePath& path,
                                const Stance& stance) {
  State s;
  if (!make_state_into(robot, path, stance, s)) return std::nullopt;
  return s;
}

}  // namespace footfall
