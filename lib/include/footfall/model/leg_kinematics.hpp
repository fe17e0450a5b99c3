#pragma once
/// @file
/// Analytic kinematics of one 3-DOF leg (hip abduction about x, hip flexion
/// about y, knee about y), with the foot expressed from the hip in body axes.
///
/// Sign conventions (right-handed, REP-103 body axes x forward, y left, z up):
/// all angles zero = leg straight down. Positive abduction rotates the foot
/// toward +y (left); positive flexion and knee rotate the foot toward −x
/// (backward). The knee limits keep the knee bent (knee < 0: the shank points
/// forward of the thigh's line), which picks one of the two IK branches.

#include <Eigen/Core>
#include <optional>

#include "footfall/model/robot_model.hpp"

namespace footfall {

/// Joint angles of one leg [rad]: (abduction, flexion, knee).
using JointAngles = Eigen::Vector3d;

/// Forward kinematics: foot position relative to the hip, in body axes [m].
Eigen::Vector3d leg_forward(const RobotModel& robot, const JointAngles& q);

/// True when every angle is inside the robot's joint limits.
bool within_limits(const RobotModel& robot, const JointAngles& q);

/// Inverse kinematics of `p_HF` (foot from hip, body axes [m]). Returns the
/// solution on the knee-bent branch, or nothing when the point is out of reach
/// or the solution leaves the joint limits (by more than 1e-9 rad; a solution
/// that rounding puts just outside a limit is clamped onto it).
std::optional<JointAngles> leg_inverse(const RobotModel& robot, const Eigen::Vector3d& p_HF);

/// Answers "would leg_inverse find a solution?" without trigonometry, for the
/// step loop's many feasibility probes. Built once per robot. Agrees with
/// leg_inverse except within ~1e-9 of a limit.
class LegReach {
 public:
  explicit LegReach(const RobotModel& robot);
  bool reachable(const Eigen::Vector3d& p_HF) const;

 private:
  double l1_, l2_, reach2_;
  bool fast_abduction_;  ///< both abduction limits inside (−π/2, π/2)
  double tan_abd_min_, tan_abd_max_;
  double cos_knee_lo_, cos_knee_hi_;             ///< c = cos(knee) must lie in [lo, hi]
  Eigen::Vector2d flex_min_dir_, flex_max_dir_;  ///< (cos, sin) of the flexion limits
  bool flex_span_ge_pi_;
  RobotModel robot_;  ///< for the slow path
};

}  // namespace footfall
