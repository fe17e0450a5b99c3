#include "search_cost.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace footfall::planners::detail {

StepHeuristic::StepHeuristic(const StepModel& model, const Eigen::Vector2d& goal,
                             double goal_tolerance, double cost, double body_advance_scale)
    : goal_W(goal), goal_tolerance_m(goal_tolerance), step_cost(cost) {
  const RobotModel& robot = model.config().robot;
  double hip_m = 0.0;
  for (Leg leg : kLegs) hip_m = std::max(hip_m, robot.hip_B(leg).norm());
  reach_radius_m = goal_tolerance + robot.leg_length_m() + hip_m;
  double longest = 0.0;
  for (int a = 0; a < model.action_count(); ++a)
    longest = std::max(longest, model.config().grid.offset_B_unchecked(a).norm());
  // A grid whose every offset is zero never moves a foot: no bound from it.
  max_foot_move_m = longest > 0.0 ? longest : 1.0;
  body_advance_m = body_advance_scale * max_foot_move_m;
}

double StepHeuristic::operator()(const State& s) const {
  double deficit_m = 0.0;
  for (const Eigen::Vector3d& foot : s.stance.p_WF)
    deficit_m += std::max(0.0, (foot.head<2>() - goal_W).norm() - reach_radius_m);
  // The COM's own distance, at one foot move per step: what guides the last
  // steps, where every foot is already within R of the goal.
  const double com_m =
      std::max(0.0, (s.stance.body.p_WB.head<2>() - goal_W).norm() - goal_tolerance_m);
  return step_cost * std::max(deficit_m / max_foot_move_m, com_m / body_advance_m);
}

void sibling_costs(std::span<const double> scores, double step_cost, double rank_penalty,
                   std::span<int> order, std::span<double> cost) {
  const std::size_t n = scores.size();
  for (std::size_t k = 0; k < n; ++k) order[k] = static_cast<int>(k);
  const auto key = [&](int k) {
    const double s = scores[static_cast<std::size_t>(k)];
    return std::isnan(s) ? -std::numeric_limits<double>::infinity() : s;
  };
  std::sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n),
            [&](int a, int b) { return key(a) > key(b) || (key(a) == key(b) && a < b); });
  std::size_t better = 0;  // siblings strictly above the current score
  for (std::size_t r = 0; r < n; ++r) {
    if (r > 0 && key(order[r]) < key(order[r - 1])) better = r;
    cost[static_cast<std::size_t>(order[r])] =
        step_cost + rank_penalty * static_cast<double>(better) / static_cast<double>(n);
  }
}

}  // namespace footfall::planners::detail
