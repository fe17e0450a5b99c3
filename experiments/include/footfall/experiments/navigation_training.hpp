#pragma once
/// @file
/// Navigation training (`footfall train --preset navigation`): the value the
/// planner's learned scorer uses (data/weights/navigation.json).

#include <cstdint>
#include <functional>

#include "footfall/learning/reward.hpp"
#include "footfall/learning/weights_io.hpp"

namespace footfall::experiments {

/// The settings of train_navigation(); the defaults made the shipped
/// data/weights/navigation.json.
struct NavigationOptions {
  int trajectories_per_terrain{40};  ///< training episodes on each generated terrain
  int step_cap{300};                 ///< steps after which an episode is cut off
  /// Reward per metre of progress along the path [1/m]; the navigation
  /// value, unlike the report's, is paid for moving towards the goal.
  double progress_per_m{kNavigationProgressReward};
  double step_cost{0.0};  ///< reward taken per step; 0: the goal bootstraps (RewardOptions)
  double gamma{0.95};     ///< TD discount, in [0, 1]
  /// −5, not the report's −100: at −100 (and −10, −20) the fall term swamps
  /// the value and the learned scorer dawdles (docs/benchmarks.md).
  double fall_reward{-5.0};
  double alpha{0.005};  ///< TD step size, > 0; terrain_training()'s, a tenth of the report's
  /// Seeds the draw of every terrain, start–goal pair and episode, so one
  /// seed gives the same weights on every run.
  std::uint64_t seed{1};
};

/// The curriculum's difficulties, easy to hard; every curriculum kind is
/// trained on at each.
inline constexpr double kNavigationStages[] = {0.0, 0.3, 0.6};

/// TD(0) over every curriculum kind at each of kNavigationStages, each terrain
/// with a random straight start–goal pair; one value carried through.
/// terrain39 features, nav144 grid, the side check on. `on_terrain(done,
/// total)` is called after each terrain. @throws Error for options the
/// trainer refuses.
[[nodiscard]] WeightsFile train_navigation(
    const NavigationOptions& options,
    const std::function<void(int done, int total)>& on_terrain = {});

}  // namespace footfall::experiments
