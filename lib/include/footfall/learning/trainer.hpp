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
  double alpha{0.05};   ///< TD step size, > 0 (the report's)
  double gamma{0.95};   ///< discount, in [0, 1]
  double epsilon{0.1};  ///< ε-greedy exploration: the chance of a random feasible action, in [0, 1]
  int trajectories{100};            ///< episodes to run, ≥ 0 (the report's 100)
  std::int64_t max_transitions{0};  ///< 0: no budget in transitions
  int step_cap{1000};               ///< an episode cut here bootstraps from V̂(s')
  std::uint64_t seed{1};            ///< seeds the exploration draws: one seed, one set of weights
  UpdateRule update{UpdateRule::kSemiGradient};  ///< the semi-gradient W ← W + α·δ·φ(s), not the
                                                 ///< report's literal update
  FeatureSet features{FeatureSet::kSeed35};  ///< the report's 35 features, which V̂ is linear in
  Scaling scaling{Scaling::kScaled};  ///< (φ − φ_nominal) / unit per feature; the report used raw φ
  PolicyTarget target{PolicyTarget::kAfterstate};  ///< how the behaviour policy reads V̂

  /// @throws Error naming the first field out of range.
  void validate() const;
};

/// Where a training run is, passed to the callbacks after each episode.
struct TrainProgress {
  int trajectory{0};            ///< episodes finished
  int trajectories{0};          ///< episodes the run will do (TrainOptions::trajectories)
  int steps{0};                 ///< stable steps of the episode just finished
  std::int64_t transitions{0};  ///< TD updates so far, over all episodes
};

/// What a training run learned, and how long its episodes lasted.
struct TrainResult {
  ValueFunction value;             ///< the learned value (weights, features, scaling)
  std::vector<int> episode_steps;  ///< stable steps per episode
  std::int64_t transitions{0};     ///< TD updates made
  /// A weight left the finite range (raw features with α too large); training
  /// stopped there and `value` holds the last finite weights.
  bool diverged{false};
};

/// Everything a training run carries from one episode to the next, so that
/// a run stopped after any episode and resumed from this state ends with the
/// same weights, bit for bit, as one that never stopped.
struct TrainState {
  ValueFunction value;             ///< the weights learned so far
  Rng rng{1};                      ///< the exploration RNG, mid-stream
  int episodes_done{0};            ///< episodes finished
  std::vector<int> episode_steps;  ///< stable steps of each finished episode
  std::int64_t transitions{0};     ///< TD updates made
  bool diverged{false};            ///< a weight left the finite range; training stops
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
