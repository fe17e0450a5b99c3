#pragma once
/// @file
/// Where the four feet are, where the body is, and which leg lifts next.

#include <Eigen/Core>
#include <array>

#include "footfall/model/leg.hpp"
#include "footfall/model/robot_model.hpp"

namespace footfall {

/// The body pose X_WB: position of the body origin (the COM) in world frame W
/// and fixed-axis roll/pitch/yaw about X/Y/Z (REP-103) [m, rad].
struct BodyPose {
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};  ///< body origin (the COM) in W [m]
  double roll_rad{0.0};                           ///< about the world x axis, applied first [rad]
  double pitch_rad{0.0};                          ///< about the world y axis [rad]
  double yaw_rad{0.0};  ///< about the world z axis, applied last: the heading [rad]

  /// R_WB = Rz(yaw) · Ry(pitch) · Rx(roll).
  Eigen::Matrix3d R_WB() const;
};

/// Four feet on the ground in world frame, the body, and the next leg to lift.
struct Stance {
  std::array<Eigen::Vector3d, 4> p_WF{};  ///< feet in W, indexed by index(Leg)
  BodyPose body{};                        ///< the body over these feet
  Leg next_leg{Leg::kLH};                 ///< the leg that lifts in the next step

  /// The foot of `leg` in W [m].
  const Eigen::Vector3d& foot(Leg leg) const { return p_WF[index(leg)]; }
  /// Hip of `leg` in W [m].
  Eigen::Vector3d hip_W(const RobotModel& robot, Leg leg) const;
};

/// Orientation and height of a body that follows its feet: yaw = heading from
/// the hind-feet midpoint to the front-feet midpoint; roll and pitch = the
/// least-squares plane through the four feet; height = nominal height above the
/// mean foot height. The horizontal position is `p_W_com_xy`.
BodyPose body_following_feet(const RobotModel& robot, const std::array<Eigen::Vector3d, 4>& p_WF,
                             const Eigen::Vector2d& p_W_com_xy);

/// The same, also giving `heading` = (cos yaw, sin yaw) of the pose, so that a
/// caller need not evaluate them again.
BodyPose body_following_feet(const RobotModel& robot, const std::array<Eigen::Vector3d, 4>& p_WF,
                             const Eigen::Vector2d& p_W_com_xy, Eigen::Vector2d& heading);

/// Feet under the hips of a body at (x, y, yaw) on ground height `ground_z`,
/// COM at the stance centre, `first_leg` to lift next.
Stance nominal_stance(const RobotModel& robot, const Eigen::Vector2d& p_W_xy, double yaw_rad,
                      double ground_z, Leg first_leg);

/// Angle wrapped to (−π, π].
double wrap_angle(double angle_rad);

}  // namespace footfall
