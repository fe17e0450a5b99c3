#pragma once
/// @file
/// The quadruped: a rectangular body with 3-DOF legs at its corners.

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>

#include "footfall/model/leg.hpp"

namespace footfall {

/// Joint limits of one leg [rad]; the same for all four legs.
struct JointLimits {
  double abduction_min_rad{-0.6};  ///< hip abduction (about x, + = foot left), lower bound
  double abduction_max_rad{0.6};   ///< hip abduction, upper bound
  double flexion_min_rad{-1.7};    ///< hip flexion (about y, + = foot back), lower bound
  double flexion_max_rad{1.7};     ///< hip flexion, upper bound
  double knee_min_rad{-2.7};       ///< knee about y, most bent (negative: the knee stays bent)
  double knee_max_rad{-0.05};      ///< the knee never straightens fully
};

/// Every number of the robot. Defaults are the `small` preset (DESIGN.md §2).
struct RobotModel {
  std::string name{"small"};       ///< the preset's name, as written in plans and reports
  double body_length_m{0.36};      ///< hip to hip, along x
  double body_width_m{0.20};       ///< hip to hip, along y
  double thigh_length_m{0.16};     ///< hip to knee
  double shank_length_m{0.16};     ///< knee to foot
  double nominal_height_m{0.22};   ///< body above the mean foot height
  double max_step_height_m{0.08};  ///< largest height change of one foot in one step
  double grid_cell_m{0.02};        ///< default action-grid cell for this robot
  JointLimits limits{};            ///< shared by all four legs

  /// Hip of `leg` in the body frame B (x forward, y left) [m].
  Eigen::Vector2d hip_B(Leg leg) const {
    const double sx = (leg == Leg::kLF || leg == Leg::kRF) ? 0.5 : -0.5;
    const double sy = (leg == Leg::kLF || leg == Leg::kLH) ? 0.5 : -0.5;
    return {sx * body_length_m, sy * body_width_m};
  }
  /// Thigh plus shank [m].
  double leg_length_m() const { return thigh_length_m + shank_length_m; }
  /// @throws Error naming the field when a length is not positive and finite,
  /// a limit range is empty, or the nominal height is out of the legs' reach.
  void validate() const;
};

/// A preset by name: "small", "medium" or "large". @throws Error for an unknown name.
RobotModel robot_preset(std::string_view name);
/// The preset names, for help texts.
std::span<const std::string_view> robot_preset_names();

}  // namespace footfall
