#include "footfall/experiments/navigation_training.hpp"

#include <string_view>

#include "footfall/experiments/generated_map.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/terrain/generators.hpp"

namespace footfall::experiments {

namespace {

/// A start pose and goal on a generated 6 m × 2 m strip, drawn from `rng`.
struct StartGoal {
  Eigen::Vector3d start;
  Eigen::Vector2d goal;
};

StartGoal draw_start_goal(Rng& rng) {
  StartGoal p;
  p.start = {0.4 + 0.1 * rng.uniform01(), 0.5 * (rng.uniform01() - 0.5),
             0.5 * (rng.uniform01() - 0.5)};
  p.goal = {5.55 + 0.1 * rng.uniform01(), 1.0 * (rng.uniform01() - 0.5)};  // on the end pad
  return p;
}

StepModelConfig navigation_config(const NavigationOptions& o) {
  StepModelConfig config;
  config.grid = action_grid_preset("nav144", config.robot.grid_cell_m);
  config.keep_feet_on_their_side = true;
  config.reward.progress_per_m = o.progress_per_m;
  config.reward.step_cost = o.step_cost;
  config.reward.fall_reward = config.reward.stuck_reward = o.fall_reward;
  return config;
}

}  // namespace

WeightsFile train_navigation(const NavigationOptions& o,
                             const std::function<void(int, int)>& on_terrain) {
  const auto kinds = terrain::curriculum_kind_names();
  TrainOptions t = terrain_training();
  t.trajectories = o.trajectories_per_terrain;
  t.step_cap = o.step_cap;
  t.gamma = o.gamma;
  t.alpha = o.alpha;
  StepModelConfig config = navigation_config(o);
  ValueFunction value = ValueFunction::zero(t.features, t.scaling, config.robot);
  Rng rng(o.seed);
  long long transitions = 0;
  bool diverged = false;
  const int total = static_cast<int>(std::size(kNavigationStages) * kinds.size());
  int done = 0;
  for (const double difficulty : kNavigationStages) {
    for (const std::string_view name : kinds) {
      config.terrain =
          generated_foothold_map(terrain::terrain_kind_from_string(name), difficulty, rng.next());
      const StartGoal p = draw_start_goal(rng);
      const StepModel model(config, ReferencePath({p.start.head<2>(), p.goal}));
      t.seed = rng.next();
      TrainResult r = train_td0(model, t, value);
      value = std::move(r.value);
      transitions += r.transitions;
      diverged = diverged || r.diverged;
      if (on_terrain) on_terrain(++done, total);
    }
  }
  t.seed = o.seed;
  return WeightsFile{value, config.robot, config.grid, config.com_rule,
                     t,     transitions,  diverged,    config.reward};
}

}  // namespace footfall::experiments
