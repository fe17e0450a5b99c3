// FootstepPlanner::plan's body path: the turning arc and OMPL over the
// feasibility grid, a prior for the direction error rather than a gate.
#include "plan_steps.hpp"
#include "turning_arc.hpp"

namespace footfall::planners {

std::vector<Eigen::Vector2d> body_path_for(const PlanRequest& q, const BodyFeasibilityMap& map,
                                           const Eigen::Vector3d& start, PlanResult& r) {
  const TraversabilityGrid grid = TraversabilityGrid::from_feasibility(map);
  const Eigen::Vector2d start_xy = start.head<2>();
  const std::vector<Eigen::Vector2d> arc =
      turning_arc(grid, start, q.goal, 2.5 * q.robot.body_length_m);
  const BodyPathPrior prior(q.body_path);
  BodyPath path = prior.plan(grid, arc.empty() ? start_xy : arc.back(), q.goal, q.seed);
  r.timings.body_path_s = path.seconds;
  if (!path.found) {
    // Connected, but OMPL over the coarse grid is unsure (a narrow passage,
    // a goal cell standable only within the tolerance): the footstep level decides.
    r.body_path_fallback = true;
    path.points = {arc.empty() ? start_xy : arc.back(), q.goal};
  }
  if (!arc.empty()) path.points.insert(path.points.begin(), arc.begin(), arc.end() - 1);
  return path.points;
}

}  // namespace footfall::planners
