#pragma once
/// @file
/// The report's experiment (its Table 1) reproduced side by side with
/// footfall's own settings: learn on flat ground for 100 trajectories, then
/// walk greedily and count the steps.

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "footfall/learning/trainer.hpp"
#include "footfall/learning/walker.hpp"
#include "footfall/stability/com_rule.hpp"

namespace footfall {

/// What ranks the actions in a strategy.
enum class StrategyScorer : std::uint8_t { kLearned, kZero, kHand };

/// One row of the table.
struct Strategy {
  std::string name;                                 ///< short key ("a", "b", ..., "zero-fixed")
  std::string description;                          ///< what the row changes
  StrategyScorer scorer{StrategyScorer::kLearned};  ///< what ranks the actions
  ComRule com_rule{ComRule::kFixed};                ///< the COM rule; `fixed` is the report's
  TrainOptions train{};                             ///< used by learned rows; seed set per run
};

/// The rows, each changing one thing from its neighbour: (a) the report's own
/// setting (literal update, fixed rule, raw features, γ = 1, argmax V̂(s'));
/// (a2) the literal update with footfall's scaled features and policy; (b) the
/// correct update with raw features; (c) scaled; (d) the incentre rule;
/// (e) seed23; (f) the incentre rule with raw features; and the baselines
/// W = 0 and hand-tuned under the fixed and incentre rules.
std::vector<Strategy> report_strategies();

/// One row per COM rule (fixed, centroid, incentre, refine), each with the
/// learned scorer (correct update, scaled seed35), for comparing the rules.
std::vector<Strategy> com_rule_strategies();

/// The settings of run_report_experiment(); each must be ≥ 1 (trajectories ≥ 0).
struct ReportOptions {
  int seeds{5};                 ///< runs per strategy: first_seed, first_seed + 1, …
  std::uint64_t first_seed{1};  ///< the first run's training and walk seed
  int trajectories{100};        ///< training episodes of a learned row (the report's 100)
  int step_cap{1000};           ///< greedy walks (and training episodes) stop here
  int threads{2};               ///< runs at once; the results do not depend on it
};

/// One row of the table: a strategy's walks over every seed, summarised.
struct StrategyResult {
  Strategy strategy;                 ///< the row
  std::vector<std::uint64_t> seeds;  ///< the seeds run, in order
  std::vector<WalkResult> walks;     ///< one greedy walk per seed (no track)
  int max_steps{0};                  ///< most stable steps of any walk
  double mean_steps{0.0};            ///< stable steps per walk, averaged over the seeds
  int capped{0};                     ///< walks that reached the step cap
  double min_margin_m{0.0};          ///< smallest margin over every walk
  double mean_margin_m{0.0};         ///< mean over walks of each walk\'s mean margin
  int diverged{0};                   ///< training runs whose weights left the finite range
};

/// Runs every (strategy, seed) pair on `threads` threads; the results do not
/// depend on the thread count. `on_run` is called after each run (from the
/// worker threads, serialised).
std::vector<StrategyResult> run_report_experiment(
    const std::vector<Strategy>& strategies, const ReportOptions& options,
    const std::function<void(int done, int total)>& on_run = {});

/// The same experiment on the robot and grid of `base` (flat ground, straight path along x).
StepModelConfig report_model_config(ComRule rule, const StepModelConfig& base = {});

}  // namespace footfall
