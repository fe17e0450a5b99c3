#include "footfall/model/foothold_presets.hpp"

#include <algorithm>

namespace footfall {

double foot_radius_m(const RobotModel& robot) {
  if (robot.name == "small") return 0.02;
  if (robot.name == "medium") return 0.03;
  if (robot.name == "large") return 0.04;
  return robot.leg_length_m() / 16.0;
}

FootholdOptions foothold_options(const RobotModel& robot) {
  const double r = foot_radius_m(robot);
  FootholdOptions o;
  o.foot_radius_m = r;
  o.max_roughness_m = 0.5 * r;
  o.edge_height_m = std::max(1.5 * r, 0.25 * robot.max_step_height_m);
  o.min_edge_distance_m = r;
  o.max_noise_estimate_m = 0.5 * r;
  return o;
}

}  // namespace footfall
