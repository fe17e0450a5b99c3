#include "footfall/terrain/generators.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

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
  EXPECT_LE(q.tread_m, p.tread_m);
  EXPECT_LE(q.platform_m, p.platform_m);
  EXPECT_GE(q.tilt_rad, p.tilt_rad);
  EXPECT_GE(q.layers, p.layers);
  EXPECT_LE(q.corridor_m, p.corridor_m);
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
                                         TerrainKind::kPyramid, TerrainKind::kRisers,
                                         TerrainKind::kPlatforms, TerrainKind::kCinderBlocks,
                                         TerrainKind::kCorridor, TerrainKind::kWall,
                                         TerrainKind::kWideGap),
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
  EXPECT_EQ(terrain_kind_from_string("wide_gap"), TerrainKind::kWideGap);
  EXPECT_EQ(terrain_kind_names().size(), 15u);
  ASSERT_EQ(curriculum_kind_names().size(), 9u);
  EXPECT_EQ(curriculum_kind_names().back(), "pyramid");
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

// ---------------------------------------------------------------------------
// The hard kinds: exact sizes.

/// Lengths of the runs of cells without support along row j, with whether
/// each run ends before the row does.
std::vector<int> nan_runs(const HeightGrid& g, int j) {
  std::vector<int> runs;
  int n = 0;
  for (int i = 0; i < g.geometry.nx; ++i) {
    if (std::isnan(g.at(i, j))) {
      ++n;
    } else if (n > 0) {
      runs.push_back(n);
      n = 0;
    }
  }
  return runs;
}

TEST(HardGenerators, RisersHaveExactlyTheAskedRise) {
  GeneratorOptions o;
  o.kind = TerrainKind::kRisers;
  o.difficulty = 0.5;
  o.step_height_m = 0.2;
  const HeightGrid g = generate_heights(o);
  int up = 0, down = 0;
  for (int j : {0, 50, 99})
    for (int i = 1; i < g.geometry.nx; ++i) {
      const double dz = g.at(i, j) - g.at(i - 1, j);
      if (dz == 0.0) continue;
      EXPECT_NEAR(std::abs(dz), 0.2, 1e-6) << "at column " << i;
      (dz > 0.0 ? up : down) += 1;
    }
  EXPECT_GT(up, 3);
  EXPECT_EQ(up, down);  // back down to the end pad
  EXPECT_EQ(g.at(g.geometry.nx - 1, 50), 0.0F);
  // Without the override the rise comes from the difficulty.
  o.step_height_m = 0.0;
  EXPECT_NEAR(kind_parameters(o).step_height_m, 0.06, 1e-12);
}

TEST(HardGenerators, PlatformGapsHaveTheAskedWidthAndHeightChange) {
  GeneratorOptions o;
  o.kind = TerrainKind::kPlatforms;
  o.difficulty = 0.5;
  o.gap_m = 0.10;
  o.step_height_m = 0.05;
  const HeightGrid g = generate_heights(o);
  const std::vector<int> runs = nan_runs(g, 50);
  ASSERT_GE(runs.size(), 4u);
  for (int n : runs) EXPECT_NEAR(n * o.cell_m, 0.10, o.cell_m + 1e-9);
  // Across each gap the height changes by exactly ± the asked change.
  float before = 0.0F;
  bool in_gap = false;
  int changes = 0;
  for (int i = 0; i < g.geometry.nx; ++i) {
    const float h = g.at(i, 50);
    if (std::isnan(h)) {
      in_gap = true;
      continue;
    }
    if (in_gap) {
      EXPECT_NEAR(std::abs(h - before), 0.05, 1e-6) << "at column " << i;
      ++changes;
    } else {
      EXPECT_EQ(h, before) << "a platform is flat, at column " << i;
    }
    before = h;
    in_gap = false;
  }
  EXPECT_EQ(changes, static_cast<int>(runs.size()));
}

TEST(HardGenerators, CinderBlocksTiltAtMostFifteenDegreesInLayers) {
  GeneratorOptions o;
  o.kind = TerrainKind::kCinderBlocks;
  o.difficulty = 1.0;
  const KindParameters p = kind_parameters(o);
  EXPECT_EQ(p.layers, 3);
  EXPECT_NEAR(p.tilt_rad, 15.0 * std::numbers::pi / 180.0, 1e-12);
  const FootholdMap map = FootholdMap::from_heights(generate_heights(o));
  double steepest = 0.0;
  int blocks = 0;
  for (double x = o.start_pad_m + 0.5 * p.block_m; x < 5.5 - 0.5 * p.block_m; x += p.block_m)
    for (double y = -1.0 + 0.5 * p.block_m; y < 1.0; y += p.block_m) {
      const FootholdCell* c = map.at(x, y);
      ASSERT_NE(c, nullptr);
      EXPECT_LE(c->slope_rad, p.tilt_rad + 1e-3) << x << "," << y;
      steepest = std::max<double>(steepest, c->slope_rad);
      // The centre of a block lies on its layer, a multiple of 0.15 m (the
      // cell's centre is up to a cell from the block's: tilt × 0.015 m off).
      const double layers = c->height_m / 0.15;
      EXPECT_NEAR(c->height_m, 0.15 * std::round(layers), 0.005) << x << "," << y;
      EXPECT_GE(std::round(layers), 1.0);
      EXPECT_LE(std::round(layers), 3.0);
      ++blocks;
    }
  EXPECT_GT(blocks, 50);
  EXPECT_GT(steepest, 10.0 * std::numbers::pi / 180.0);
}

TEST(HardGenerators, TheCorridorIsAsWideAsAsked) {
  GeneratorOptions o;
  o.kind = TerrainKind::kCorridor;
  o.corridor_width_m = 0.25;  // the walls' faces between cell centres
  const HeightGrid g = generate_heights(o);
  for (int i : {45, 150, 270}) {  // inside the feature: x = 0.91, 3.01, 5.41
    int free = 0, wall = 0;
    for (int j = 0; j < g.geometry.ny; ++j) {
      const float h = g.at(i, j);
      if (h == 0.0F) ++free;
      if (h == static_cast<float>(kCorridorWallHeight_m)) ++wall;
    }
    EXPECT_NEAR(free * o.cell_m, 0.25, o.cell_m + 1e-9) << "column " << i;
    EXPECT_NEAR(wall * o.cell_m, 0.08, o.cell_m + 1e-9) << "two 0.04 m walls";
  }
  EXPECT_TRUE(std::isnan(g.at(150, 0)));  // no way around the walls
  EXPECT_EQ(g.at(10, 0), 0.0F);           // the start pad is open
  // The walls' tops are no foothold.
  const FootholdMap map = FootholdMap::from_heights(g);
  for (double y = 0.125; y < 0.165; y += 0.01) {
    EXPECT_FALSE(map.at(3.0, y)->valid()) << y;
    EXPECT_FALSE(map.at(3.0, -y)->valid()) << -y;
  }
}

TEST(HardGenerators, TheWallAndTheWideGapSpanTheWholeWidth) {
  GeneratorOptions o;
  o.kind = TerrainKind::kWall;
  o.step_height_m = 0.16;
  const HeightGrid wall = generate_heights(o);
  o = {};
  o.kind = TerrainKind::kWideGap;
  o.gap_m = 0.48;
  const HeightGrid gap = generate_heights(o);
  for (int j = 0; j < wall.geometry.ny; ++j) {
    int risers = 0;
    for (int i = 1; i < wall.geometry.nx; ++i) {
      const double dz = wall.at(i, j) - wall.at(i - 1, j);
      if (dz != 0.0) {
        EXPECT_NEAR(dz, 0.16, 1e-6);
        ++risers;
      }
    }
    EXPECT_EQ(risers, 1) << "row " << j;
    const std::vector<int> runs = nan_runs(gap, j);
    ASSERT_EQ(runs.size(), 1u) << "row " << j;
    EXPECT_NEAR(runs[0] * o.cell_m, 0.48, o.cell_m + 1e-9);
  }
}

TEST(HardGenerators, TheSameSeedGivesTheSameTerrainAndAnotherSeedAnother) {
  for (TerrainKind kind : {TerrainKind::kPlatforms, TerrainKind::kCinderBlocks}) {
    GeneratorOptions o;
    o.kind = kind;
    o.difficulty = 0.6;
    o.seed = 3;
    const HeightGrid a = generate_heights(o), b = generate_heights(o);
    o.seed = 4;
    const HeightGrid c = generate_heights(o);
    EXPECT_EQ(0,
              std::memcmp(a.height_m.data(), b.height_m.data(), a.height_m.size() * sizeof(float)));
    EXPECT_NE(0,
              std::memcmp(a.height_m.data(), c.height_m.data(), a.height_m.size() * sizeof(float)))
        << to_string(kind);
  }
}

TEST(HardGenerators, AFortyMetreFlatWalkFitsAtTheMediumCell) {
  GeneratorOptions o;
  o.length_m = 40.0;
  const HeightGrid g = generate_heights(o);
  EXPECT_EQ(g.geometry.nx, 2000);
  SampleOptions s;
  s.cell_m = 0.04;
  const FootholdMap map = Terrain::from_heights(g).sample(s);
  ASSERT_NE(map.at(39.5, 0.0), nullptr);
  EXPECT_TRUE(map.at(39.5, 0.0)->valid());
}

TEST(HardGenerators, BadOverridesAreRefusedByName) {
  GeneratorOptions o;
  o.kind = TerrainKind::kRisers;
  o.step_height_m = -0.1;
  expect_error([&] { (void)generate_heights(o); }, {"step_height_m", "[0, 1"});
  o.step_height_m = std::nan("");
  expect_error([&] { (void)generate_heights(o); }, {"step_height_m"});
  o = {};
  o.kind = TerrainKind::kSlope;
  o.step_height_m = 0.1;
  expect_error([&] { (void)generate_heights(o); }, {"step_height_m", "does not apply", "slope"});
  o = {};
  o.kind = TerrainKind::kWideGap;
  o.gap_m = 5.0;  // the feature is 4.7 m long
  expect_error([&] { (void)generate_heights(o); }, {"gap_m"});
  o = {};
  o.kind = TerrainKind::kCorridor;
  o.corridor_width_m = 2.0;
  expect_error([&] { (void)generate_heights(o); }, {"corridor_width_m"});
  o = {};
  o.end_pad_m = -1.0;
  expect_error([&] { (void)generate_heights(o); }, {"end_pad_m"});
  o = {};
  o.end_pad_m = 5.5;
  expect_error([&] { (void)generate_heights(o); }, {"no room"});
  o = {};
  o.length_m = 200.0;
  o.width_m = 200.0;
  o.cell_m = 0.002;
  expect_error([&] { (void)generate_heights(o); }, {"cell_m", "cells"});
}

}  // namespace
}  // namespace footfall::terrain
