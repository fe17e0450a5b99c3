#include "footfall/experiments/generated_map.hpp"

#include <gtest/gtest.h>

#include "footfall/error.hpp"

namespace footfall::experiments {
namespace {

TEST(GeneratedMap, TheSameSeedGivesTheSameFootholds) {
  const auto a = generated_foothold_map(terrain::TerrainKind::kBlocks, 0.6, 4);
  const auto b = generated_foothold_map(terrain::TerrainKind::kBlocks, 0.6, 4);
  const auto c = generated_foothold_map(terrain::TerrainKind::kBlocks, 0.6, 5);
  ASSERT_EQ(a->cells().size(), b->cells().size());
  EXPECT_NEAR(a->geometry().max_W().x() - a->geometry().origin_W.x(),
              terrain::GeneratorOptions{}.length_m, 2 * a->geometry().cell_m);
  bool same = true, differs = false;
  for (std::size_t i = 0; i < a->cells().size(); ++i) {
    same = same && a->cells()[i].reason == b->cells()[i].reason;
    differs = differs || a->cells()[i].reason != c->cells()[i].reason;
  }
  EXPECT_TRUE(same);
  EXPECT_TRUE(differs);
  EXPECT_GT(a->valid_fraction(), 0.0);
}

TEST(GeneratedMap, RefusesADifficultyOutsideZeroToOne) {
  EXPECT_THROW((void)generated_foothold_map(terrain::TerrainKind::kFlat, 1.5, 1), Error);
}

TEST(GeneratedMap, TerrainTrainingIsTerrain39AtASmallerRate) {
  const TrainOptions t = terrain_training();
  EXPECT_EQ(t.features, FeatureSet::kTerrain39);
  EXPECT_DOUBLE_EQ(t.alpha, 0.005);
}

}  // namespace
}  // namespace footfall::experiments
