#pragma once
/// @file
/// TD(0) training of the linear value over episodes of the walk (report Algorithm 1).

#include <cstdint>
#include <functional>
#include <vector>

#include "footfall/learning/scorer.hpp"
#include "footfall/learning/step_model.hpp"
#include "footfall/learning/td0.hpp"
#include "footfall/learning/value_function.hpp"

namespace footfall {

/// Learning settings. Defaults follow the report where it speaks (α = 0.05,
/// W = 0, 100 trajectories, episodes end at the first fall) and DESIGN.md §2
/// elsewhere (γ = 0.95, ε = 0.1, the correct update, scaled features).
struct TrainOptions {
  double alpha{0.05};
  double gamma{0.95};
  double epsilon{0.1};
  int trajectories{100};
  std::int64_t max_transitions{0};  ///< 0: no budget in transitions
  int step_cap{1000};               ///< an episode cut here bootstraps from V̂(s')
  std::uint64_t seed{1};
  UpdateRule update{UpdateRule::kSemiGradient};
  FeatureSet features{FeatureSet::kSeed35};
  Scaling scaling{Scaling::kScaled};
  PolicyTarget target{PolicyTarget::kAfterstate};

  /// @throws Error naming the first field out of range.
  void validate() const;
};

struct TrainProgress {
  int trajectory{0};  ///< episodes finished
  int trajectories{0};
  int steps{0};  ///< stable steps of the episode just finished
  std::int64_t transitions{0};
};

struct TrainResult {
  ValueFunction value;
  std::vector<int> episode_steps;  ///< stable steps per episode
  std::int64_t transitions{0};
  /// A weight left the finite range (raw features with α too large); training
  /// stopped there and `value` holds the last finite weights.
  bool diverged{false};
};

/// Trains from W = 0. Deterministic for a given model, options and seed.
TrainResult train_td0(const StepModel& model, const TrainOptions& options,
                      const std::function<void(const TrainProgress&)>& on_episode = {});

/// Continues training from `initial` (its feature set and scaling are kept).
TrainResult train_td0(const StepModel& model, const TrainOptions& options, ValueFunction initial,
                      const std::function<void(const TrainProgress&)>& on_episode = {});

}  // namespace footfall
