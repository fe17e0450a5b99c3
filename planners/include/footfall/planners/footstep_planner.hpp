#pragma once
/// @file
/// Goal-directed footstep planning: a coarse body path from OMPL over a
/// traversability grid, then the step loop following it with a scorer and a
/// dead-end check. Public headers expose Eigen and footfall types only; OMPL
/// stays in body_path.cpp. This header also brings in the request and result
/// types, plan I/O and drawing, so one include serves a planner's user.

#include "footfall/planners/body_path.hpp"
#include "footfall/planners/plan_drawing.hpp"
#include "footfall/planners/plan_io.hpp"
#include "footfall/planners/plan_request.hpp"
#include "footfall/planners/plan_status.hpp"
#include "footfall/planners/traversability.hpp"

namespace footfall::planners {

/// Plans footsteps from a start pose to a goal. Const and reentrant: many
/// threads may plan on one shared FootholdMap. Never throws for a bad
/// request; it returns kInvalidRequest with a message.
class FootstepPlanner {
 public:
  /// The body path over the body feasibility map, then the footsteps along
  /// it; PlanResult::status says how it ended and PlanResult::message why.
  /// With the default RRT-Connect body path, the same request (seed
  /// included) gives the same plan unless a time budget runs out.
  [[nodiscard]] PlanResult plan(const PlanRequest& request) const;
};

}  // namespace footfall::planners
