#pragma once
/// @file
/// A state of the walk with everything the features, reward and scorers read,
/// computed once when the state is made.

#include <Eigen/Core>
#include <array>
#include <optional>

#include "footfall/model/leg_kinematics.hpp"
#include "footfall/model/reference_path.hpp"
#include "footfall/model/stance.hpp"
#include "footfall/stability/support_polygon.hpp"

namespace footfall {

/// The terrain under one foot, as the foothold map gave it when the foot was
/// placed. On flat ground without a map: level, smooth, no edge near.
struct FootGround {
  float slope_rad{0.0F};                  ///< angle of the ground normal from +z [rad]
  float roughness_m{0.0F};                ///< RMS plane-fit residual of the ground [m]
  float edge_distance_m{kFarFromEdge_m};  ///< to the nearest edge or step, capped [m]

  static constexpr float kFarFromEdge_m = 0.25F;  ///< FootholdOptions' default distance cap
};

/// A stance after the COM shift, with its derived quantities.
struct State {
  Stance stance{};                                    ///< stance.next_leg lifts next
  Eigen::Matrix3d R_WB{Eigen::Matrix3d::Identity()};  ///< body orientation
  std::array<JointAngles, 4> q{};                     ///< joint angles of each leg at this pose
  Support support{};                                  ///< triangle of next_leg, seen from the COM
  PathProjection path{};                              ///< the COM against the reference path
  double yaw_error_rad{0.0};           ///< body yaw − path tangent, wrapped to (−π, π]
  double e1_m{0.0};                    ///< |distance of the COM from the path| (report e1)
  double e2_rad{0.0};                  ///< |yaw error| (report e2)
  double reach_slack{0.0};             ///< min over legs of 1 − |hip→foot| / leg length
  std::array<FootGround, 4> ground{};  ///< terrain under each foot, by index(Leg)
  double step_dz_m{0.0};               ///< height change of the foot placed last
};

/// Foot of `leg` from the body origin, in body axes B [m].
inline Eigen::Vector3d foot_B(const Stance& stance, const Eigen::Matrix3d& R_WB, Leg leg) {
  return R_WB.transpose() * (stance.foot(leg) - stance.body.p_WB);
}

/// Foot of `leg` from its hip, in body axes B [m]: what leg IK takes.
inline Eigen::Vector3d foot_from_hip_B(const RobotModel& robot, const Stance& stance,
                                       const Eigen::Matrix3d& R_WB, Leg leg) {
  const Eigen::Vector2d h = robot.hip_B(leg);
  return foot_B(stance, R_WB, leg) - Eigen::Vector3d(h.x(), h.y(), 0.0);
}

/// Builds the state of `stance` against `path`; nothing when a leg is out of reach.
std::optional<State> make_state(const RobotModel& robot, const ReferencePath& path,
                                const Stance& stance);

/// Same, writing into `out` (no allocation); false when a leg is out of reach.
bool make_state_into(const RobotModel& robot, const ReferencePath& path, const Stance& stance,
                     State& out);

/// Min over the legs of `s` of 1 − |hip→foot| / leg length: how far the most
/// stretched leg is from full extension (1 = foot at the hip, 0 = straight).
double reach_slack(const RobotModel& robot, const State& s);

/// reach_slack from the largest squared hip→foot distance of the legs [m²].
double reach_slack_of(const RobotModel& robot, double longest_reach2);

/// Joint angles of every leg of `stance` with body orientation `R_WB`; false
/// when a leg is out of reach (then `q` is partly written).
bool solve_legs(const RobotModel& robot, const Stance& stance, const Eigen::Matrix3d& R_WB,
                std::array<JointAngles, 4>& q);

/// The same, also giving the largest squared hip→foot distance of the four
/// legs [m²] (what reach_slack_of takes), written once every leg is in reach.
bool solve_legs(const RobotModel& robot, const Stance& stance, const Eigen::Matrix3d& R_WB,
                std::array<JointAngles, 4>& q, double& longest_reach2);

/// Fills the support, path projection and direction errors of `out` from its
/// stance (the rest of the state must already be set).
void complete_state(const ReferencePath& path, State& out);

/// R = Rz(yaw)·Ry(pitch)·Rx(roll), built from sines and cosines.
Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double yaw_rad);

/// The same, with cos yaw and sin yaw already known.
Eigen::Matrix3d rotation_rpy(double roll_rad, double pitch_rad, double cos_yaw, double sin_yaw);

}  // namespace footfall
