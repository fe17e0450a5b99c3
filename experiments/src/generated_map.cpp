#include "footfall/experiments/generated_map.hpp"

#include "footfall/terrain/terrain.hpp"

namespace footfall::experiments {

std::shared_ptr<FootholdMap> generated_foothold_map(terrain::TerrainKind kind, double difficulty,
                                                    std::uint64_t seed) {
  terrain::GeneratorOptions g;
  g.kind = kind;
  g.difficulty = difficulty;
  g.seed = seed;
  return std::make_shared<FootholdMap>(
      terrain::Terrain::from_heights(terrain::generate_heights(g)).sample());
}

TrainOptions terrain_training() {
  TrainOptions t;
  t.features = FeatureSet::kTerrain39;
  // terrain39 has a bias and more features than seed35: at α = 0.01 one seed
  // in three fell on the stairs, at 0.005 none did (docs/terrain.md).
  t.alpha = 0.005;
  return t;
}

}  // namespace footfall::experiments
