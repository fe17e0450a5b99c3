// FootstepPlanner::plan's body path: OMPL in SE(2) over the body feasibility
// map, a prior for the direction error rather than a gate.
#include "plan_steps.hpp"

namespace footfall::planners {

std::vector<Eigen::Vector2d> body_path_for(const PlanRequest& q, const BodyFeasibilityMap& map,
                                           const Eigen::Vector3d& start, PlanResult& r) {
  BodyPathOptions options = q.body_path;
  if (options.turning_radius_m == 0.0) options.turning_radius_m = 2.5 * q.robot.body_length_m;
  const BodyPathPrior prior(options);
  BodyPath path = prior.plan(map, start, q.goal, q.seed);
  double seconds = path.seconds;
  if (!path.found) {
    // No forward SE(2) path (a passage too tight to turn in, a start or goal
    // standable only at other yaws): the plane seen from above, turning left
    // to the walk.
    path = prior.plan(TraversabilityGrid::from_feasibility(map), start.head<2>(), q.goal, q.seed);
    seconds += path.seconds;
  }
  r.timings.body_path_s = seconds;
  if (!path.found) {
    // Connected, but OMPL over the coarse map is unsure (a narrow passage,
    // a goal cell standable only within the tolerance): the footstep level decides.
    r.body_path_fallback = true;
    path.points = {start.head<2>(), q.goal};
  }
  return path.points;
}

}  // namespace footfall::planners
