#include "footfall/planners/footstep_planner.hpp"

#include <cmath>
#include <string>

#include "dead_end_check.hpp"
#include "footfall/error.hpp"
#include "footfall/stability/support_triangle.hpp"
#include "turning_arc.hpp"

namespace footfall::planners {

namespace {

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
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

Eigen::Vector3d normal_at(const FootholdMap& map, const Eigen::Vector3d& p) {
  const FootholdCell* c = map.at(p.x(), p.y());
  return c != nullptr ? c->normal() : Eigen::Vector3d::UnitZ();
}

void record_state(const State& s, PlanResult& r) {
  r.com_track.push_back(s.stance.body.p_WB);
  r.margins.push_back(s.support.margin_m);
  r.support_triangles.push_back(support_triangle(s.stance.p_WF, s.stance.next_leg));
}

}  // namespace

PlanResult FootstepPlanner::plan(const PlanRequest& q) const {
  const auto t0 = Clock::now();
  if (std::string why = check_request(q); !why.empty()) return invalid(why);
  PlanResult r;
  try {
    const auto t_trav = Clock::now();
    const TraversabilityGrid grid =
        TraversabilityGrid::from_footholds(*q.map, q.robot, q.body_path.traversability);
    r.timings.traversability_s = since(t_trav);
    const BodyPathPrior prior(q.body_path);
    const Eigen::Vector2d start_xy = q.start.head<2>();
    if (!grid.traversable(q.goal)) {
      r.status = PlanStatus::kInvalidRequest;
      r.cause = FailureCause::kGoalBlocked;
      r.message = "the goal lies in an obstacle or on ground the body cannot stand on";
      r.timings.total_s = since(t0);
      return r;
    }
    const std::vector<Eigen::Vector2d> arc =
        turning_arc(grid, q.start, q.goal, 2.5 * q.robot.body_length_m);
    BodyPath path = prior.plan(grid, arc.empty() ? start_xy : arc.back(), q.goal, q.seed);
    if (path.found && !arc.empty())
      path.points.insert(path.points.begin(), arc.begin(), arc.end() - 1);
    r.timings.body_path_s = path.seconds;
    if (!path.found) {
      r.status = PlanStatus::kNoBodyPath;
      r.cause = FailureCause::kNoBodyPath;
      r.message = path.message;
      r.timings.total_s = since(t0);
      return r;
    }
    r.body_path = path.points;

    const auto t_steps = Clock::now();
    StepModelConfig config;
    config.robot = q.robot;
    config.grid = action_grid_preset(q.grid, q.robot.grid_cell_m);
    config.com_rule = q.com_rule;
    config.terrain = q.map;
    config.goal_tolerance_m = 0.0;
    config.keep_feet_on_their_side = true;  // the planner turns
    config.reward = q.reward;
    const StepModel model(config, ReferencePath(path.points));
    r.path_length_m = model.path().length_m();
    const HandTunedScorer hand(q.robot);
    const Scorer& scorer = q.scorer ? *q.scorer : hand;
    Transition chosen, scratch;
    Transition start;
    try {
      start = model.start(start_xy, q.start.z());
    } catch (const Error& e) {
      r.status = PlanStatus::kInvalidRequest;
      r.cause = FailureCause::kStartBlocked;
      r.message = e.what();
      r.timings.total_s = since(t0);
      return r;
    }
    State s = start.next;
    for (Leg leg : kLegs)
      r.footsteps.push_back({leg, s.stance.foot(leg), normal_at(*q.map, s.stance.foot(leg)), 0});
    record_state(s, r);
    if (start.outcome == StepOutcome::kFall) {
      r.status = PlanStatus::kFell;
      r.cause = FailureCause::kUnstableStart;
      r.message = "the start stance is not stable";
      r.timings.total_s = since(t0);
      return r;
    }
    Rng rng(q.seed);
    DeadEndSearch dead_end;
    dead_end.work.resize(static_cast<std::size_t>(q.lookahead_steps));
    r.status = PlanStatus::kBudgetExhausted;
    r.cause = FailureCause::kStepBudget;
    r.message = "the step budget ran out";
    // Progress is the arclength along the body path: a U-turn moves away
    // from the goal while it follows its arc.
    double best_progress = s.path.arclength_m;
    int best_step = 0;
    while (true) {
      if ((s.stance.body.p_WB.head<2>() - q.goal).norm() <= q.goal_tolerance_m) {
        r.status = PlanStatus::kSuccess;
        r.cause = FailureCause::kNone;
        r.message = "reached the goal";
        break;
      }
      if (r.steps >= q.max_steps) break;
      if (since(t0) > q.max_time_s) {
        r.cause = FailureCause::kTimeBudget;
        r.message = "the time budget ran out";
        break;
      }
      if (q.max_steps_without_progress > 0 && r.steps - best_step >= q.max_steps_without_progress) {
        r.status = PlanStatus::kStuck;
        r.cause = FailureCause::kNoProgress;
        r.message = "no progress along the body path in " +
                    std::to_string(q.max_steps_without_progress) + " steps (step " +
                    std::to_string(r.steps) + ")";
        break;
      }
      const Leg leg = s.stance.next_leg;
      const Choice c = choose_leaving_a_way_on(model, s, scorer, rng, q.lookahead_steps, t0,
                                               q.max_time_s, chosen, scratch, dead_end);
      r.dead_ends_avoided += dead_end.avoided ? 1 : 0;
      if (c.action < 0) {
        r.status = PlanStatus::kStuck;
        r.cause = FailureCause::kNoReachableFoothold;
        r.message = "no reachable foothold for " + std::string(to_string(leg)) + " at step " +
                    std::to_string(r.steps + 1) + " (" + mask_summary(model, s, scratch) + ")";
        break;
      }
      if (chosen.outcome == StepOutcome::kFall) {
        r.status = PlanStatus::kFell;
        r.cause = FailureCause::kMarginBelowZero;
        r.message = "margin below zero at step " + std::to_string(r.steps + 1);
        break;
      }
      s = chosen.next;
      ++r.steps;
      r.scores.push_back(c.score);
      r.footsteps.push_back(
          {leg, s.stance.foot(leg), normal_at(*q.map, s.stance.foot(leg)), r.steps});
      record_state(s, r);
      if (s.path.arclength_m > best_progress + 0.01) {
        best_progress = s.path.arclength_m;
        best_step = r.steps;
      }
    }
    r.distance_to_goal_m = (s.stance.body.p_WB.head<2>() - q.goal).norm();
    r.timings.footsteps_s = since(t_steps);
  } catch (const Error& e) {
    return invalid(e.what());
  }
  r.timings.total_s = since(t0);
  return r;
}

}  // namespace footfall::planners
