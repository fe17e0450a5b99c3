#pragma once
/// @file
/// Generated terrain as the experiments walk on it: through the octree and
/// back, as a terrain file would be read.

#include <cstdint>
#include <memory>

#include "footfall/learning/trainer.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/terrain/generators.hpp"

namespace footfall::experiments {

/// A generated terrain (the other GeneratorOptions at their defaults: 6 m × 2 m)
/// voxelised and sampled back into footholds: the whole pipeline a terrain file
/// goes through. @throws Error for a difficulty outside [0, 1].
[[nodiscard]] std::shared_ptr<FootholdMap> generated_foothold_map(terrain::TerrainKind kind,
                                                                  double difficulty,
                                                                  std::uint64_t seed);

/// The training used on terrain (`footfall train --preset terrain`): terrain39
/// features, α = 0.005.
[[nodiscard]] TrainOptions terrain_training();

}  // namespace footfall::experiments
