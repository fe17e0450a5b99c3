// FootstepPlanner::plan's footstep level set-up: the step model and the start.
#include <algorithm>
#include <cmath>

#include "footfall/error.hpp"
#include "plan_steps.hpp"

namespace footfall::planners {

namespace {

/// Offsets on a grid of `step` within `radius`, nearest first (ties in scan order).
std::vector<Eigen::Vector2d> offsets_by_distance(double step, double radius) {
  std::vector<Eigen::Vector2d> out;
  const int n = static_cast<int>(std::floor(radius / step));
  for (int j = -n; j <= n; ++j)
    for (int i = -n; i <= n; ++i)
      if (std::hypot(i, j) * step <= radius) out.emplace_back(i * step, j * step);
  std::stable_sort(out.begin(), out.end(),
                   [](const auto& a, const auto& b) { return a.squaredNorm() < b.squaredNorm(); });
  return out;
}

}  // namespace

StepModel step_model_for(const PlanRequest& q, const std::vector<Eigen::Vector2d>& path) {
  StepModelConfig config;
  config.robot = q.robot;
  config.grid = action_grid_preset(q.grid, q.robot.grid_cell_m);
  config.com_rule = q.com_rule;
  config.terrain = q.map;
  config.goal_tolerance_m = 0.0;
  config.keep_feet_on_their_side = true;  // the planner turns
  config.reward = q.reward;
  return StepModel(config, ReferencePath(path));
}

std::optional<Transition> start_transition(const PlanRequest& q, const StepModel& model,
                                           Eigen::Vector3d start, PlanResult& r) {
  std::string first_error;
  const double radius = start_replace_radius(q);
  for (const Eigen::Vector2d& d : offsets_by_distance(q.map->geometry().cell_m, radius)) {
    try {
      Transition t = model.start(start.head<2>() + d, start.z());
      if (t.outcome == StepOutcome::kFall && d.squaredNorm() > 0.0) continue;
      r.start = Eigen::Vector3d(start.x() + d.x(), start.y() + d.y(), start.z());
      r.start_replaced = r.start_replaced || d.squaredNorm() > 0.0;
      return t;
    } catch (const Error& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  fail(r, PlanStatus::kInvalidRequest, FailureCause::kStartBlocked,
       first_error + " (nor within " + std::to_string(radius) + " m of it)");
  return std::nullopt;
}

}  // namespace footfall::planners
