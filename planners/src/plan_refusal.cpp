// FootstepPlanner::plan's first steps: the feasibility map and the refusals.
#include <Eigen/Geometry>
#include <algorithm>

#include "footfall/planners/connectivity.hpp"
#include "footfall/stability/support_triangle.hpp"
#include "plan_steps.hpp"

namespace footfall::planners {

void fail(PlanResult& r, PlanStatus status, FailureCause cause, std::string message) {
  r.status = status;
  r.cause = cause;
  r.message = std::move(message);
}

void record_state(const State& s, PlanResult& r) {
  r.com_track.push_back(s.stance.body.p_WB);
  r.margins.push_back(s.support.margin_m);
  r.support_triangles.push_back(support_triangle(s.stance.p_WF, s.stance.next_leg));
}

void record_footstep(const FootholdMap& map, const State& s, Leg leg, int step, PlanResult& r) {
  const Eigen::Vector3d p = s.stance.foot(leg);
  const FootholdCell* c = map.at(p.x(), p.y());
  r.footsteps.push_back({leg, p, c != nullptr ? c->normal() : Eigen::Vector3d::UnitZ(), step});
}

namespace {

Eigen::AlignedBox2d start_goal_region(const PlanRequest& q) {
  // The turning arc may swing 2.5 body lengths to the side of the start.
  const double margin = 3.5 * q.robot.body_length_m;
  Eigen::AlignedBox2d roi(q.start.head<2>());
  roi.extend(q.goal);
  roi.min() -= Eigen::Vector2d::Constant(margin);
  roi.max() += Eigen::Vector2d::Constant(margin);
  return roi;
}

}  // namespace

bool region_is_whole_map(const PlanRequest& q) {
  const Eigen::AlignedBox2d roi = start_goal_region(q);
  const GridGeometry& g = q.map->geometry();
  return roi.contains(Eigen::AlignedBox2d(g.origin_W, g.max_W()));
}

BodyFeasibilityMap feasibility_for(const PlanRequest& q, bool whole_map) {
  if (whole_map) return BodyFeasibilityMap::build(*q.map, q.robot, q.feasibility);
  return BodyFeasibilityMap::build(*q.map, q.robot, q.feasibility, start_goal_region(q));
}

double start_replace_radius(const PlanRequest& q) {
  return q.start_replace_radius_m < 0.0 ? 0.25 * q.robot.body_length_m : q.start_replace_radius_m;
}

std::optional<Eigen::Vector3d> refuse_or_start(const PlanRequest& q, const BodyFeasibilityMap& map,
                                               PlanResult& r) {
  const ConnectivityResult c = check_connectivity(
      map, q.start, q.goal, q.goal_tolerance_m, {.start_search_radius_m = start_replace_radius(q)});
  switch (c.status) {
    case ConnectivityStatus::kConnected:
      return c.start_W;
    case ConnectivityStatus::kStartBlocked:
      fail(r, PlanStatus::kInvalidRequest, FailureCause::kStartBlocked, c.message);
      return std::nullopt;
    case ConnectivityStatus::kGoalBlocked:
      fail(r, PlanStatus::kInvalidRequest, FailureCause::kGoalBlocked, c.message);
      return std::nullopt;
    case ConnectivityStatus::kNotConnected:
      fail(r, PlanStatus::kNoBodyPath, FailureCause::kGoalUnreachable, c.message);
      return std::nullopt;
  }
  return std::nullopt;
}

std::optional<Eigen::Vector3d> refuse_or_start(const PlanRequest& q, BodyFeasibilityMap& map,
                                               PlanResult& r, bool widen) {
  std::optional<Eigen::Vector3d> start = refuse_or_start(q, map, r);
  if (start || !widen || r.cause != FailureCause::kGoalUnreachable || region_is_whole_map(q))
    return start;
  map = feasibility_for(q, true);
  return refuse_or_start(q, map, r);
}

}  // namespace footfall::planners
