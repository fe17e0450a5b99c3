#pragma once
/// @file
/// A top view of a plan over its terrain.

#include "footfall/io/image.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/planners/plan_request.hpp"

namespace footfall::planners {

/// A top view of a plan over its terrain: height colour, the body path
/// (white), footsteps per leg (LF red, RF blue, LH orange, RH cyan), the COM
/// track (black) and every tenth support triangle.
[[nodiscard]] io::Image draw_plan(const FootholdMap& map, const PlanResult& plan,
                                  int target_pixels = 900);

}  // namespace footfall::planners
