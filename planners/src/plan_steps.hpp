#pragma once
// Internal to footfall::planners: the parts of FootstepPlanner::plan, in the
// order it calls them, sharing the result being filled in.

#include <chrono>
#include <optional>
#include <vector>

#include "footfall/learning/step_model.hpp"
#include "footfall/planners/plan_request.hpp"

namespace footfall::planners {

/// Ends the plan with a status, a cause and a message.
void fail(PlanResult& r, PlanStatus status, FailureCause cause, std::string message);

/// Records the state's COM, margin and support triangle.
void record_state(const State& s, PlanResult& r);
/// Records the footstep of `leg` in `s` (its position and the surface normal).
void record_footstep(const FootholdMap& map, const State& s, Leg leg, int step, PlanResult& r);

/// The body feasibility map over the start–goal region (with a margin), or
/// over the whole foothold map.
BodyFeasibilityMap feasibility_for(const PlanRequest& q, bool whole_map);
/// True when the start–goal region of feasibility_for covers the whole map.
bool region_is_whole_map(const PlanRequest& q);

/// How far a start whose feet cannot stand may be moved (the request's
/// start_replace_radius_m; < 0: a quarter of the body length) [m].
double start_replace_radius(const PlanRequest& q);

/// Refuses a request the body cannot do: start_blocked, goal_blocked or
/// goal_unreachable with the connectivity check's message. Returns the start
/// pose to search from (moved when the check re-placed it), or nothing when refused.
std::optional<Eigen::Vector3d> refuse_or_start(const PlanRequest& q, const BodyFeasibilityMap& map,
                                               PlanResult& r);
/// The same, first over the start–goal region and, when that finds no
/// connection and the region is not the whole map, over the whole map (a way
/// round may leave the region). `map` is the feasibility map that decided.
std::optional<Eigen::Vector3d> refuse_or_start(const PlanRequest& q, BodyFeasibilityMap& map,
                                               PlanResult& r, bool widen);

/// The body path: a turning arc when the goal is off the start heading, then
/// OMPL over the feasibility grid; a straight line when OMPL finds none (the
/// path is a prior for the direction error, not a gate: the connectivity
/// check already joined start and goal).
std::vector<Eigen::Vector2d> body_path_for(const PlanRequest& q, const BodyFeasibilityMap& map,
                                           const Eigen::Vector3d& start, PlanResult& r);

/// The step model the footstep level plans with, along `path`.
StepModel step_model_for(const PlanRequest& q, const std::vector<Eigen::Vector2d>& path);

/// The start transition at `start` or, when the feet cannot stand there, at
/// the nearest pose within the request's re-place radius where they can
/// (same yaw; positions tried in order of distance on the foothold grid).
/// Nothing when no pose will do (start_blocked is then in `r`).
std::optional<Transition> start_transition(const PlanRequest& q, const StepModel& model,
                                           Eigen::Vector3d start, PlanResult& r);

/// The greedy step loop (lookahead 0) or with the dead-end check, from `s`.
void walk_step_loop(const PlanRequest& q, const StepModel& model, const Scorer& scorer,
                    int lookahead, State s, std::chrono::steady_clock::time_point t0,
                    PlanResult& r);

/// The receding-horizon A* search from `s`.
void walk_astar(const PlanRequest& q, const StepModel& model, const Scorer& scorer, const State& s,
                std::chrono::steady_clock::time_point t0, PlanResult& r);

}  // namespace footfall::planners
