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

}  // namespace footfall
