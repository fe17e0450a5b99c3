#pragma once
// Edge costs and the heuristic of the footstep search (private); the header
// footfall/planners/footstep_search.hpp explains both.

#include <Eigen/Core>
#include <array>
#include <span>

#include "footfall/learning/state.hpp"
#include "footfall/learning/step_model.hpp"

namespace footfall::planners::detail {

/// h = step_cost · Σ_feet max(0, |foot − goal| − R) / r: admissible and consistent.
struct StepHeuristic {
  Eigen::Vector2d goal_W{Eigen::Vector2d::Zero()};
  double goal_tolerance_m{0.0};
  double reach_radius_m{0.0};   ///< R: no foot of a goal state is farther from the goal
  double max_foot_move_m{1.0};  ///< r: the longest foot move of one step
  double body_advance_m{1.0};   ///< the COM's assumed longest advance per step
  double step_cost{1.0};

  StepHeuristic(const StepModel& model, const Eigen::Vector2d& goal_W, double goal_tolerance_m,
                double step_cost, double body_advance_scale);
  double operator()(const State& s) const;
};

/// Per sibling: step_cost + rank_penalty · (siblings scoring strictly higher) / n.
/// `scores` are the n stable siblings' scores (NaN ranks last); `order` is
/// working space of the same size; the costs are written into `cost`.
void sibling_costs(std::span<const double> scores, double step_cost, double rank_penalty,
                   std::span<int> order, std::span<double> cost);

}  // namespace footfall::planners::detail
