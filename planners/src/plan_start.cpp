// FootstepPlanner::plan's footstep level set-up: the step model and the start.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "footfall/error.hpp"
#include "plan_steps.hpp"

namespace footfall::planners {

namespace {

/// How far the start's yaw may be turned when its feet cannot stand, and in
/// what steps: enough to bring a foot off a riser's edge or a steep cell.
constexpr double kStartYawLimit_rad = 20.0 * std::numbers::pi / 180.0;
constexpr int kStartYawSteps = 4;

/// A re-placement of the start: a shift on the map's grid and a turn.
struct StartOffset {
  Eigen::Vector2d shift;
  double turn_rad;
};

/// Shifts on a grid of `step` within `radius` and turns of up to
/// kStartYawLimit_rad, least change first: ordered by |shift| / radius +
/// |turn| / limit (ties: the smaller shift, then scan order), so no change
/// comes first.
std::vector<StartOffset> start_offsets(double step, double radius) {
  std::vector<StartOffset> out;
  const int n = radius > 0.0 ? static_cast<int>(std::floor(radius / step)) : 0;
  const int turns = radius > 0.0 ? 2 * kStartYawSteps : 0;  // radius 0: the start as given
  for (int t = 0; t <= turns; ++t) {
    // 0, +1, −1, +2, −2, … steps of the limit / kStartYawSteps
    const int k = (t + 1) / 2 * (t % 2 == 1 ? 1 : -1);
    const double turn = kStartYawLimit_rad * k / kStartYawSteps;
    for (int j = -n; j <= n; ++j)
      for (int i = -n; i <= n; ++i)
        if (std::hypot(i, j) * step <= radius) out.push_back({{i * step, j * step}, turn});
  }
  const auto change = [&](const StartOffset& o) {
    return (radius > 0.0 ? o.shift.norm() / radius : 0.0) +
           std::abs(o.turn_rad) / kStartYawLimit_rad;
  };
  std::stable_sort(out.begin(), out.end(), [&](const StartOffset& a, const StartOffset& b) {
    if (change(a) != change(b)) return change(a) < change(b);
    return a.shift.squaredNorm() < b.shift.squaredNorm();
  });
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
  // Only a learned value can read joint angles (seed35 features); the other
  // scorers leave the step the angles' trigonometry (null: hand-tuned).
  const Scorer* scorer = q.scorer.get();
  config.joint_angles = scorer != nullptr &&
                        dynamic_cast<const HandTunedScorer*>(scorer) == nullptr &&
                        dynamic_cast<const ZeroScorer*>(scorer) == nullptr &&
                        dynamic_cast<const RandomScorer*>(scorer) == nullptr;
  return StepModel(config, ReferencePath(path));
}

std::optional<Transition> start_transition(const PlanRequest& q, const StepModel& model,
                                           Eigen::Vector3d start, PlanResult& r) {
  std::string first_error;
  const double radius = start_replace_radius(q);
  for (const StartOffset& o : start_offsets(q.map->geometry().cell_m, radius)) {
    const bool moved = o.shift.squaredNorm() > 0.0 || o.turn_rad != 0.0;
    try {
      const double yaw = wrap_angle(start.z() + o.turn_rad);
      Transition t = model.start(start.head<2>() + o.shift, yaw);
      if (t.outcome == StepOutcome::kFall && moved) continue;
      r.start = Eigen::Vector3d(start.x() + o.shift.x(), start.y() + o.shift.y(), yaw);
      r.start_replaced = r.start_replaced || moved;
      return t;
    } catch (const Error& e) {
      if (first_error.empty()) first_error = e.what();
    }
  }
  fail(r, PlanStatus::kInvalidRequest, FailureCause::kStartBlocked,
       first_error + " (nor within " + std::to_string(radius) + " m and " +
           std::to_string(
               static_cast<int>(std::lround(kStartYawLimit_rad * 180.0 / std::numbers::pi))) +
           " degrees of it)");
  return std::nullopt;
}

}  // namespace footfall::planners
