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
  /// Precomputes the robot's reach and the joint limits' tangents and
  /// directions; keeps a copy of `robot` for the cases it hands to leg_inverse.
  explicit LegReach(const RobotModel& robot);
  /// Whether `p_HF` (foot from hip, body axes [m]) is within the leg's length
  /// and its angles within the limits, by tangents and dot products only; the
  /// fast test, exact except within ~1e-9 of a limit (see solvable()).
  bool reachable(const Eigen::Vector3d& p_HF) const;
  /// Exactly `leg_inverse(robot, p_HF).has_value()`, without trigonometry
  /// except within 1e-10 rad of a limit (there, and for joint limits whose
  /// bounds it cannot test, it asks leg_inverse): for a step that needs to
  /// know that the legs reach but not their angles.
  bool solvable(const Eigen::Vector3d& p_HF) const;

 private:
  /// One side of a limit, in the test's own terms, with a band either side.
  struct Band {
    double in;   ///< beyond this (toward the inside): surely within the limit
    double out;  ///< beyond this (toward the outside): surely not
  };
  bool exact_fast_{false};    ///< solvable's trig-free tests apply to these limits
  Band abd_lo_{}, abd_hi_{};  ///< tan of the abduction limits ± the band
  bool knee_lo_free_{false}, knee_hi_free_{false};  ///< the bound can never bind
  Band knee_lo_{}, knee_hi_{};  ///< cos of the knee's bounds on acos(c) ± the band
  /// (cos, sin) of the flexion limits moved inward (in) and outward (out) by the band.
  Eigen::Vector2d flex_lo_in_, flex_hi_in_, flex_lo_out_, flex_hi_out_;
  bool flex_in_ge_pi_{false}, flex_out_ge_pi_{false};

  double l1_, l2_, reach2_;
  bool fast_abduction_;  ///< both abduction limits inside (−π/2, π/2)
  double tan_abd_min_, tan_abd_max_;
  double cos_knee_lo_, cos_knee_hi_;             ///< c = cos(knee) must lie in [lo, hi]
  Eigen::Vector2d flex_min_dir_, flex_max_dir_;  ///< (cos, sin) of the flexion limits
  bool flex_span_ge_pi_;
  RobotModel robot_;  ///< for the slow path
};

}  // namespace footfall
