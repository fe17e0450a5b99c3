#pragma once
/// @file
/// The terrain-kinds experiment (`footfall train --preset terrain-kinds`):
/// train on each generated kind, difficulty and seed, then walk it with the
/// learned value and the baselines.

#include <cstdint>
#include <functional>
#include <vector>

#include "footfall/experiments/generated_map.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/learning/walker.hpp"
#include "footfall/terrain/generators.hpp"

namespace footfall::experiments {

/// A walk passes when it reaches the goal or walks this many steps before
/// any fall or Stuck (issue 3).
inline constexpr int kTerrainWalkMinSteps = 50;

/// The pass criterion: the goal, or ≥ kTerrainWalkMinSteps stable steps before
/// the walk ended. (A walk may still fall later; the table counts those too.)
[[nodiscard]] bool passes_terrain_walk(const WalkResult& walk);

/// The settings of run_terrain_walks().
struct TerrainWalkOptions {
  std::vector<double> difficulties{0.3, 0.6,
                                   1.0};  ///< each in [0, 1]; 0 is the kind at its mildest
  int seeds{3};                 ///< per (kind, difficulty): first_seed, first_seed + 1, …
  std::uint64_t first_seed{1};  ///< the first terrain seed, also the case's training and walk seed
  TrainOptions train{terrain_training()};  ///< seed and step cap are set per case
  int step_cap{300};                       ///< training episodes and walks
  int threads{2};                          ///< cases run at once; the results do not depend on it
};

/// One (kind, difficulty, seed): its training and the three walks.
struct TerrainWalkCase {
  terrain::TerrainKind kind{terrain::TerrainKind::kFlat};  ///< the generated terrain's kind
  double difficulty{0.0};  ///< the generator's difficulty, in [0, 1]
  std::uint64_t seed{1};   ///< the terrain's, the training's and the walks' seed
  bool diverged{false};    ///< the training's weights left the finite range
  WalkResult learned;      ///< with the value learned on this terrain
  WalkResult zero;         ///< W = 0: the reward alone
  WalkResult hand;         ///< the hand-tuned scorer
};

/// Every curriculum kind × difficulty × seed, in that order (the seeds of one
/// kind and difficulty adjacent), on the small robot, seed70 grid and incentre
/// rule along the terrain's x axis. The results do not depend on the thread
/// count. `on_case(done, total)` is called after each case (serialised).
/// @throws Error for no difficulties, a difficulty outside [0, 1], or seeds,
/// threads or step_cap below 1.
[[nodiscard]] std::vector<TerrainWalkCase> run_terrain_walks(
    const TerrainWalkOptions& options,
    const std::function<void(int done, int total)>& on_case = {});

}  // namespace footfall::experiments
