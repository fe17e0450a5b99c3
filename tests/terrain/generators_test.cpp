#include "footfall/terrain/generators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <tuple>

#include "footfall/learning/step_model.hpp"
#include "footfall/terrain/terrain.hpp"
#include "test_support.hpp"

namespace footfall::terrain {
namespace {

using footfall::testing::expect_error;

// ---------------------------------------------------------------------------
// The contract every generator keeps, at every difficulty.

class GeneratorContract : public ::testing::TestWithParam<std::tuple<TerrainKind, double>> {
 protected:
  GeneratorOptions options() const {
    GeneratorOptions o;
    o.kind = std::get<0>(GetParam());
    o.difficulty = std::get<1>(GetParam());
    o.seed = 7;
    return o;
  }
};

TEST_P(GeneratorContract, SizeOriginAndHeightsAreAsStated) {
  const GeneratorOptions o = options();
  const HeightGrid g = generate_heights(o);
  EXPECT_EQ(g.geometry.nx, 300);
  EXPECT_EQ(g.geometry.ny, 100);
  EXPECT_EQ(g.geometry.origin_W, Eigen::Vector2d(0.0, -1.0));
  EXPECT_NO_THROW(g.validate("generated"));
  for (float h : g.height_m)
    if (!std::isnan(h)) {
      EXPECT_LT(std::abs(h), 2.0) << "a height beyond 2 m";
    }
}

TEST_P(GeneratorContract, SameSeedSameTerrainBitForBit) {
  const GeneratorOptions o = options();
  const HeightGrid a = generate_heights(o), b = generate_heights(o);
  ASSERT_EQ(a.height_m.size(), b.height_m.size());
  EXPECT_EQ(0,
            std::memcmp(a.height_m.data(), b.height_m.data(), a.height_m.size() * sizeof(float)));
}

TEST_P(GeneratorContract, TheStartPadIsFlatAndTheRobotCanStandOnIt) {
  const GeneratorOptions o = options();
  const HeightGrid g = generate_heights(o);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx && g.geometry.centre_W(i, j).x() < o.start_pad_m; ++i)
      ASSERT_EQ(g.at(i, j), 0.0F) << i << "," << j;
  StepModelConfig c;
  c.terrain = std::make_shared<FootholdMap>(FootholdMap::from_heights(g));
  const StepModel model(c, ReferencePath({{0.4, 0.0}, {5.6, 0.0}}));
  EXPECT_EQ(model.start().outcome, StepOutcome::kStable);
}

TEST_P(GeneratorContract, SurvivesTheOctreeRoundTrip) {
  const HeightGrid g = generate_heights(options());
  const HeightGrid back = Terrain::from_heights(g).heights();
  // Cells with support come back within one voxel; cells without stay without.
  const GridGeometry& a = g.geometry;
  for (int j = 0; j < a.ny; j += 3) {
    for (int i = 0; i < a.nx; i += 3) {
      const Eigen::Vector2d p = a.centre_W(i, j);
      const int bi =
          static_cast<int>(std::floor((p.x() - back.geometry.origin_W.x()) / back.geometry.cell_m));
      const int bj =
          static_cast<int>(std::floor((p.y() - back.geometry.origin_W.y()) / back.geometry.cell_m));
      if (bi < 0 || bj < 0 || bi >= back.geometry.nx || bj >= back.geometry.ny) {
        // Only unsupported border cells may lie outside the octree's bounds.
        EXPECT_TRUE(std::isnan(g.at(i, j))) << "cell " << i << "," << j << " fell off";
        continue;
      }
      const float h = g.at(i, j), hb = back.at(bi, bj);
      ASSERT_EQ(std::isnan(h), std::isnan(hb)) << i << "," << j;
      if (!std::isnan(h)) {
        ASSERT_NEAR(hb, h, a.cell_m) << i << "," << j;
      }
    }
  }
}

TEST_P(GeneratorContract, HarderIsNeverEasier) {
  GeneratorOptions o = options();
  const KindParameters p = kind_parameters(o.kind, o.difficulty);
  const KindParameters q = kind_parameters(o.kind, std::min(1.0, o.difficulty + 0.2));
  EXPECT_GE(q.slope_rad, p.slope_rad);
  EXPECT_GE(q.step_height_m, p.step_height_m);
  EXPECT_GE(q.noise_m, p.noise_m);
  EXPECT_GE(q.gap_m, p.gap_m);
  EXPECT_LE(q.stone_m, p.stone_m);
}

std::string param_name(const ::testing::TestParamInfo<std::tuple<TerrainKind, double>>& info) {
  return std::string(to_string(std::get<0>(info.param))) + "_d" +
         std::to_string(static_cast<int>(std::lround(std::get<1>(info.param) * 10)));
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, GeneratorContract,
    ::testing::Combine(::testing::Values(TerrainKind::kFlat, TerrainKind::kSlope,
                                         TerrainKind::kRough, TerrainKind::kStairsUp,
                                         TerrainKind::kStairsDown, TerrainKind::kSteppingStones,
                                         TerrainKind::kGaps, TerrainKind::kBlocks,
                                         TerrainKind::kPyramid),
                       ::testing::Values(0.0, 0.3, 1.0)),
    param_name);

// ---------------------------------------------------------------------------
// Specifics.

TEST(Generators, StairsHaveTheStatedRise) {
  for (TerrainKind kind : {TerrainKind::kStairsUp, TerrainKind::kStairsDown}) {
    GeneratorOptions o;
    o.kind = kind;
    o.difficulty = 0.5;
    const HeightGrid g = generate_heights(o);
    const KindParameters p = kind_parameters(kind, 0.5);
    const double sign = kind == TerrainKind::kStairsUp ? 1.0 : -1.0;
    int risers = 0;
    for (int i = 1; i < g.geometry.nx; ++i) {
      const double dz = g.at(i, 50) - g.at(i - 1, 50);
      if (dz == 0.0) continue;
      EXPECT_NEAR(dz, sign * p.step_height_m, 1e-6) << "at column " << i;
      ++risers;
    }
    EXPECT_EQ(risers, static_cast<int>(std::floor((6.0 - 0.8 - 0.5) / p.tread_m)) + 1);
  }
}

TEST(Generators, GapsHaveNoSupport) {
  GeneratorOptions o;
  o.kind = TerrainKind::kGaps;
  o.difficulty = 0.3;
  const HeightGrid g = generate_heights(o);
  const FootholdMap map = FootholdMap::from_heights(g);
  const double w = kind_parameters(TerrainKind::kGaps, 0.3).gap_m;
  for (double y : {-0.9, 0.0, 0.9}) {
    const FootholdCell* c = map.at(0.8 + 0.5 * w, y);  // the first gap starts at the pad's end
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->reason, FootholdReason::kNoSupport);
    EXPECT_EQ(map.at(0.8 + w + 0.1, y)->reason, FootholdReason::kValid);
  }
}

TEST(Generators, ASlopesNormalsMatchItsAngle) {
  GeneratorOptions o;
  o.kind = TerrainKind::kSlope;
  o.difficulty = 1.0;
  const FootholdMap map = FootholdMap::from_heights(generate_heights(o));
  const double a = kind_parameters(TerrainKind::kSlope, 1.0).slope_rad;
  const FootholdCell* c = map.at(1.5, 0.0);  // on the way up
  ASSERT_NE(c, nullptr);
  EXPECT_NEAR(c->slope_rad, a, 2e-3);
  EXPECT_NEAR(c->normal_x, -std::sin(a), 2e-3);
  EXPECT_TRUE(c->valid());
}

TEST(Generators, SteppingStonesStandOverAVoid) {
  GeneratorOptions o;
  o.kind = TerrainKind::kSteppingStones;
  const FootholdMap map = FootholdMap::from_heights(generate_heights(o));
  int voids = 0, stones = 0;
  for (double x = 1.0; x < 5.0; x += 0.01) {
    const FootholdCell* c = map.at(x, 0.05);
    (c->reason == FootholdReason::kNoSupport ? voids : stones) += 1;
  }
  EXPECT_GT(voids, 20);
  EXPECT_GT(stones, 200);
}

TEST(Generators, KindsAreSelectedByName) {
  EXPECT_EQ(terrain_kind_from_string("pyramid"), TerrainKind::kPyramid);
  EXPECT_EQ(terrain_kind_names().size(), 9u);
  for (std::string_view n : terrain_kind_names())
    EXPECT_EQ(to_string(terrain_kind_from_string(n)), n);
  expect_error([] { (void)terrain_kind_from_string("lava"); },
               {"unknown terrain kind 'lava'", "pyramid"});
}

TEST(Generators, BadOptionsAreRefused) {
  GeneratorOptions o;
  o.difficulty = 1.5;
  expect_error([&] { (void)generate_heights(o); }, {"difficulty", "[0, 1]"});
  o = {};
  o.cell_m = 0.0;
  expect_error([&] { (void)generate_heights(o); }, {"cell_m"});
  o = {};
  o.length_m = 1.0;
  expect_error([&] { (void)generate_heights(o); }, {"start_pad_m", "no room"});
  o = {};
  o.width_m = std::nan("");
  expect_error([&] { (void)generate_heights(o); }, {"width_m"});
}

}  // namespace
}  // namespace footfall::terrain
