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
#include "footfall/model/rng.hpp"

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

/// Everything a training run carries from one episode to the next, so that
/// a run stopped after any episode and resumed from this state ends with the
/// same weights, bit for bit, as one that never stopped.
struct TrainState {
  ValueFunction value;
  Rng rng{1};
  int episodes_done{0};
  std::vector<int> episode_steps;
  std::int64_t transitions{0};
  bool diverged{false};
};

/// The state a run of `options` starts from (W = 0, the seeded RNG).
TrainState initial_train_state(const StepModel& model, const TrainOptions& options);

/// Runs episodes from `state` until options.trajectories are done, the
/// transition budget or divergence stops it, or `after_episode` returns
/// false (then `state` is what a resume continues from).
void train_td0_from(
    const StepModel& model, const TrainOptions& options, TrainState& state,
    const std::function<bool(const TrainProgress&, const TrainState&)>& after_episode);

/// Trains from W = 0. Deterministic for a given model, options and seed.
TrainResult train_td0(const StepModel& model, const TrainOptions& options,
                      const std::function<void(const TrainProgress&)>& on_episode = {});

/// Continues training from `initial` (its feature set and scaling are kept).
TrainResult train_td0(const StepModel& model, const TrainOptions& options, ValueFunction initial,
                      const std::function<void(const TrainProgress&)>& on_episode = {});

}  // namespace footfall
