#pragma once
// The terrain-kinds experiment behind `footfall train --preset terrain-kinds`.

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "footfall/learning/trainer.hpp"
#include "footfall/terrain/generators.hpp"

namespace footfall::cli {

/// A generated 6 m × 2 m terrain (defaults of GeneratorOptions) voxelised and
/// sampled back into footholds: the whole pipeline a terrain file goes through.
std::shared_ptr<FootholdMap> generated_foothold_map(terrain::TerrainKind kind, double difficulty,
                                                    std::uint64_t seed);

/// The training used on terrain (preset `terrain`): terrain39 features, α = 0.005.
TrainOptions terrain_training();

struct TerrainWalkOptions {
  std::vector<double> difficulties{0.3, 0.6, 1.0};
  int seeds{3};
  std::uint64_t first_seed{1};
  TrainOptions train{terrain_training()};  ///< seed and step cap are set per case
  int step_cap{300};
  int threads{2};
};

/// Every generated kind × difficulty × seed: train, then walk with the learned
/// value, W = 0 and the hand-tuned scorer. Prints a markdown table.
int run_terrain_walks(const TerrainWalkOptions& options, bool quiet, const std::string& json_path);

}  // namespace footfall::cli
