#pragma once
/// @file
/// Each robot's foothold thresholds, from its foot and its step.

#include "footfall/model/foothold_map.hpp"
#include "footfall/model/robot_model.hpp"

namespace footfall {

/// The foot radius of a robot [m]: `small` 0.02, `medium` 0.03 (the ≈ 3 cm
/// point feet of ANYmal-class robots), `large` 0.04; any other robot 1/16 of
/// its leg length (which gives `small`'s 0.02).
double foot_radius_m(const RobotModel& robot);

/// The FootholdOptions of a robot, every threshold from its foot radius r and
/// step height h:
/// - plane-fit window radius r (at least 3 × 3 cells);
/// - roughness the foot tolerates: r / 2;
/// - an edge is a jump above max(1.5 r, h / 4): a ledge the foot would rock
///   on, or a step a quarter of what the leg can climb;
/// - footholds keep one foot radius from an edge;
/// - slope at most 0.6 rad (≈ 34°);
/// - height noise estimated from the map (FootholdOptions::estimate_noise),
///   capped at r / 2 (a uniformly rough field must not pass as noise).
/// `small` gets exactly FootholdOptions' defaults.
FootholdOptions foothold_options(const RobotModel& robot);

}  // namespace footfall
