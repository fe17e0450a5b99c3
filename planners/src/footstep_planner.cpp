#include "footfall/planners/footstep_planner.hpp"

#include <cmath>
#include <string>

#include "dead_end_check.hpp"
#include "footfall/error.hpp"
#include "footfall/name_table.hpp"
#include "plan_steps.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<FootstepSearchKind, 3> kSearches{"footstep search",
                                                     {"greedy", "lookahead", "astar"}};

PlanResult invalid(std::string message) {
  PlanResult r;
  r.status = PlanStatus::kInvalidRequest;
  r.message = std::move(message);
  return r;
}

/// What is wrong with a request, or empty.
std::string check_request(const PlanRequest& q) {
  if (!q.map || q.map->empty()) return "no foothold map";
  if (!q.start.allFinite()) return "the start pose is not finite";
  if (!q.goal.allFinite()) return "the goal is not finite";
  if (!(q.goal_tolerance_m > 0.0) || !std::isfinite(q.goal_tolerance_m))
    return "the goal tolerance must be positive and finite";
  if (q.max_steps <= 0) return "the step budget must be positive";
  if (!(q.max_time_s > 0.0) || std::isnan(q.max_time_s)) return "the time budget must be positive";
  if (q.max_steps_without_progress < 0) return "max_steps_without_progress must be ≥ 0";
  if (!(q.start_replace_radius_m < 10.0) || std::isnan(q.start_replace_radius_m))
    return "start_replace_radius_m must be below 10 m, got " +
           std::to_string(q.start_replace_radius_m);
  if (q.lookahead_steps < 0 || q.lookahead_steps > kMaxLookaheadSteps)
    return "lookahead_steps must be in 0.." + std::to_string(kMaxLookaheadSteps) + ", got " +
           std::to_string(q.lookahead_steps);
  const GridGeometry& g = q.map->geometry();
  const auto on_map = [&](double x, double y) {
    return x >= g.origin_W.x() && y >= g.origin_W.y() && x < g.max_W().x() && y < g.max_W().y();
  };
  if (!on_map(q.start.x(), q.start.y())) return "the start is off the map";
  if (!on_map(q.goal.x(), q.goal.y())) return "the goal is off the map";
  try {
    q.robot.validate();
    q.feasibility.validate();
    q.body_path.validate();
    q.astar.validate();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

/// The footsteps from the start pose along `path`, by the request's search.
void plan_footsteps(const PlanRequest& q, const std::vector<Eigen::Vector2d>& path,
                    const Eigen::Vector3d& start_pose, Clock::time_point t0, PlanResult& r) {
  const StepModel model = step_model_for(q, path);
  r.path_length_m = model.path().length_m();
  const std::optional<Transition> start = start_transition(q, model, start_pose, r);
  if (!start) return;
  const State& s = start->next;
  for (Leg leg : kLegs) record_footstep(*q.map, s, leg, 0, r);
  record_state(s, r);
  if (start->outcome == StepOutcome::kFall) {
    fail(r, PlanStatus::kFell, FailureCause::kUnstableStart, "the start stance is not stable");
    return;
  }
  const HandTunedScorer hand(q.robot);  // hand-simple, as plan_to_json names it
  const Scorer& scorer = q.scorer ? *q.scorer : hand;
  switch (q.search) {
    case FootstepSearchKind::kGreedy:
      walk_step_loop(q, model, scorer, 0, s, t0, r);
      return;
    case FootstepSearchKind::kLookahead:
      walk_step_loop(q, model, scorer, q.lookahead_steps, s, t0, r);
      return;
    case FootstepSearchKind::kAstar:
      walk_astar(q, model, scorer, s, t0, r);
      return;
  }
}

}  // namespace

std::string_view to_string(FootstepSearchKind kind) { return kSearches.name(kind); }
FootstepSearchKind footstep_search_from_string(std::string_view name) {
  return kSearches.parse(name);
}
std::span<const std::string_view> footstep_search_names() { return kSearches.all(); }

PlanResult FootstepPlanner::plan(const PlanRequest& q) const {
  const auto t0 = Clock::now();
  if (std::string why = check_request(q); !why.empty()) return invalid(why);
  PlanResult r;
  r.start = q.start;
  try {
    BodyFeasibilityMap feasibility = feasibility_for(q, false);
    const std::optional<Eigen::Vector3d> start = refuse_or_start(q, feasibility, r, true);
    r.timings.traversability_s = since(t0);
    if (start) {
      r.start_replaced = (*start - q.start).norm() > 0.0;
      r.body_path = body_path_for(q, feasibility, *start, r);
      const auto t_steps = Clock::now();
      plan_footsteps(q, r.body_path, *start, t0, r);
      r.timings.footsteps_s = since(t_steps);
    }
  } catch (const Error& e) {
    return invalid(e.what());
  }
  r.timings.total_s = since(t0);
  return r;
}

}  // namespace footfall::planners
