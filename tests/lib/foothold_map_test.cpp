#include "footfall/model/foothold_map.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <string_view>

#include "footfall/model/foothold_presets.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using footfall::testing::expect_error;

HeightGrid grid(int nx, int ny, double cell, float h = 0.0F) {
  return HeightGrid::flat({0.0, 0.0}, nx, ny, cell, h);
}

TEST(FootholdMap, CellsFitIn32Bytes) { EXPECT_LE(sizeof(FootholdCell), 32u); }

TEST(FootholdMap, FlatGroundIsValidAwayFromTheBorder) {
  const FootholdMap map = FootholdMap::from_heights(grid(50, 40, 0.02, 0.25F));
  const FootholdCell* c = map.at(0.5, 0.4);
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->valid());
  EXPECT_FLOAT_EQ(c->height_m, 0.25F);
  EXPECT_NEAR(c->slope_rad, 0.0, 1e-6);
  EXPECT_NEAR(c->roughness_m, 0.0, 1e-6);
  EXPECT_NEAR(c->normal_z, 1.0, 1e-6);
  // The map's border counts as an edge: beyond it there is no known ground.
  EXPECT_EQ(map.cell(0, 20).reason, FootholdReason::kNearEdge);
  EXPECT_FLOAT_EQ(map.cell(0, 20).edge_distance_m, 0.01F);  // half a cell to the border
  EXPECT_NEAR(map.cell(5, 20).edge_distance_m, 0.11, 1e-6);
  EXPECT_EQ(map.at(-0.01, 0.2), nullptr);
  EXPECT_EQ(map.at(1.0, 0.2), nullptr);  // x max is exclusive
  EXPECT_EQ(map.at(std::nan(""), 0.2), nullptr);
  EXPECT_EQ(map.height_range(), Eigen::Vector2d(0.25, 0.25));
}

TEST(FootholdMap, SlopeNormalsMatchTheAngle) {
  for (double deg : {5.0, 20.0, 40.0}) {
    const double a = deg * M_PI / 180.0;
    HeightGrid g = grid(40, 40, 0.02);
    for (int j = 0; j < 40; ++j)
      for (int i = 0; i < 40; ++i)
        g.at(i, j) = static_cast<float>(std::tan(a) * g.geometry.centre_W(i, j).x());
    const FootholdMap map = FootholdMap::from_heights(g);
    const FootholdCell& c = map.cell(20, 20);
    EXPECT_NEAR(c.slope_rad, a, 1e-4) << deg;
    EXPECT_NEAR(c.normal_x, -std::sin(a), 1e-4);
    EXPECT_NEAR(c.normal_y, 0.0, 1e-6);
    EXPECT_NEAR(c.roughness_m, 0.0, 1e-5);
    EXPECT_EQ(c.valid(), a <= FootholdOptions{}.max_slope_rad) << deg;
    if (!c.valid()) {
      EXPECT_EQ(c.reason, FootholdReason::kTooSteep);
    }
  }
}

TEST(FootholdMap, StepsAndGapsAreEdges) {
  HeightGrid g = grid(60, 20, 0.02);
  for (int j = 0; j < 20; ++j) {
    for (int i = 30; i < 60; ++i) g.at(i, j) = 0.05F;       // a 5 cm step at x = 0.6
    g.at(10, j) = std::numeric_limits<float>::quiet_NaN();  // a gap at x = 0.2
  }
  const FootholdMap map = FootholdMap::from_heights(g);
  EXPECT_EQ(map.cell(10, 10).reason, FootholdReason::kNoSupport);
  EXPECT_TRUE(std::isnan(map.cell(10, 10).height_m));
  EXPECT_FLOAT_EQ(map.cell(9, 10).edge_distance_m, 0.01F);
  EXPECT_FALSE(map.cell(9, 10).valid());
  EXPECT_FLOAT_EQ(map.cell(29, 10).edge_distance_m, 0.0F);  // both sides of a step are on it
  EXPECT_FLOAT_EQ(map.cell(30, 10).edge_distance_m, 0.0F);
  EXPECT_NEAR(map.cell(33, 10).edge_distance_m, 0.05, 1e-6);
  EXPECT_TRUE(map.cell(35, 10).valid());
  EXPECT_FLOAT_EQ(map.cell(35, 10).height_m, 0.05F);
  // Along a middle row, exactly these cells are not footholds: the border,
  // the gap and its neighbours, the step's two sides and their neighbours.
  const std::set<int> invalid{0, 9, 10, 11, 28, 29, 30, 31, 59};
  for (int i = 0; i < 60; ++i) EXPECT_EQ(map.cell(i, 10).valid(), invalid.count(i) == 0) << i;
}

TEST(FootholdMap, RoughCellsAreInvalid) {
  HeightGrid g = grid(20, 20, 0.02);
  for (int j = 0; j < 20; ++j)
    for (int i = 0; i < 20; ++i) g.at(i, j) = ((i + j) % 2 == 0) ? 0.025F : 0.0F;  // 2.5 cm chequer
  FootholdOptions o;
  o.edge_height_m = 0.05;    // not edges: only rough
  o.estimate_noise = false;  // a map rough everywhere looks like noise: judge it as exact
  const FootholdMap map = FootholdMap::from_heights(g, o);
  EXPECT_EQ(map.cell(10, 10).reason, FootholdReason::kTooRough);
  EXPECT_GT(map.cell(10, 10).roughness_m, 0.01);
}

/// A floor at z = 0 with seeded Gaussian noise of `sigma` [m].
HeightGrid noisy_floor(double sigma, double cell = 0.02, int n = 100) {
  HeightGrid g = grid(n, n, cell);
  std::mt19937 rng(7);
  std::normal_distribution<float> noise(0.0F, static_cast<float>(sigma));
  for (float& h : g.height_m) h = noise(rng);
  return g;
}

/// The share of valid cells away from the border.
double interior_valid_share(const FootholdMap& map) {
  const GridGeometry& g = map.geometry();
  int valid = 0, all = 0;
  for (int j = 5; j < g.ny - 5; ++j)
    for (int i = 5; i < g.nx - 5; ++i, ++all) valid += map.cell(i, j).valid() ? 1 : 0;
  return static_cast<double>(valid) / all;
}

TEST(FootholdMap, ANoisyFloorIsJudgedAgainstItsEstimatedNoise) {
  EXPECT_NEAR(FootholdMap::from_heights(noisy_floor(0.006)).noise_m(), 0.006, 0.0015);
  // 12 mm of noise: the estimate stops at its cap (1 cm), which is enough.
  const HeightGrid floor = noisy_floor(0.012);
  const FootholdMap map = FootholdMap::from_heights(floor);
  EXPECT_DOUBLE_EQ(map.noise_m(), FootholdOptions{}.max_noise_estimate_m);
  EXPECT_GE(interior_valid_share(map), 0.95);
  FootholdOptions exact;
  exact.estimate_noise = false;
  EXPECT_LT(interior_valid_share(FootholdMap::from_heights(floor, exact)), 0.8);
}

TEST(FootholdMap, TheNoiseEstimateIsCappedSoARoughFieldStaysRough) {
  HeightGrid g = grid(40, 40, 0.02);
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 40; ++i) g.at(i, j) = ((i + j) % 2 == 0) ? 0.05F : 0.0F;  // 5 cm chequer
  FootholdOptions o;
  o.edge_height_m = 0.1;  // not edges: only rough
  const FootholdMap map = FootholdMap::from_heights(g, o);
  EXPECT_DOUBLE_EQ(map.noise_m(), o.max_noise_estimate_m);
  EXPECT_EQ(map.cell(20, 20).reason, FootholdReason::kTooRough);
}

TEST(FootholdMap, AVoxelQuantisedRampIsNotAStaircaseOfEdges) {
  // A 10° ramp at 3 cm cells, its heights rounded to 3 cm voxels as an
  // octree stores them: every voxel boundary is a 3 cm jump.
  const double q = 0.03;
  HeightGrid g = grid(100, 40, q);
  for (int j = 0; j < 40; ++j)
    for (int i = 0; i < 100; ++i)
      g.at(i, j) = static_cast<float>(q * std::round(std::tan(0.1745) * (i + 0.5) * q / q));
  FootholdOptions o = FootholdOptions{};
  o.foot_radius_m = 0.03;
  o.edge_height_m = 0.05;
  o.min_edge_distance_m = 0.03;
  o.height_resolution_m = q;
  EXPECT_GE(interior_valid_share(FootholdMap::from_heights(g, o)), 0.95);
  o.height_resolution_m = 0.0;  // judged as exact heights, the voxel steps are rough
  o.edge_height_m = 0.02;       // and, with a small-foot edge, edges
  EXPECT_LT(interior_valid_share(FootholdMap::from_heights(g, o)), 0.5);
}

TEST(FootholdMap, EachRobotPresetHasItsThresholds) {
  EXPECT_EQ(foothold_options(robot_preset("small")).edge_height_m, FootholdOptions{}.edge_height_m);
  EXPECT_EQ(foothold_options(robot_preset("small")).max_roughness_m,
            FootholdOptions{}.max_roughness_m);
  double last_radius = 0.0;
  for (std::string_view name : robot_preset_names()) {
    const RobotModel robot = robot_preset(name);
    const FootholdOptions o = foothold_options(robot);
    EXPECT_NO_THROW(o.validate()) << name;
    EXPECT_GT(o.foot_radius_m, last_radius) << name;  // listed small to large
    EXPECT_GE(o.edge_height_m, 0.25 * robot.max_step_height_m - 1e-12) << name;
    EXPECT_EQ(o.min_edge_distance_m, o.foot_radius_m) << name;
    last_radius = o.foot_radius_m;
  }
  RobotModel custom = robot_preset("medium");
  custom.name = "custom";
  EXPECT_DOUBLE_EQ(foot_radius_m(custom), custom.leg_length_m() / 16.0);
}

TEST(FootholdMap, BadGridsAndOptionsAreRefused) {
  HeightGrid g = grid(10, 10, 0.02);
  g.geometry.cell_m = 0.0;
  expect_error([&] { (void)FootholdMap::from_heights(g, {}, "g.csv"); }, {"g.csv", "cell size"});
  g.geometry.cell_m = -0.1;
  expect_error([&] { (void)FootholdMap::from_heights(g, {}, "g.csv"); }, {"g.csv", "cell size"});
  g.geometry.cell_m = std::nan("");
  expect_error([&] { (void)FootholdMap::from_heights(g, {}, "g.csv"); }, {"g.csv", "cell size"});
  g = grid(10, 10, 0.02);
  g.height_m.pop_back();
  expect_error([&] { (void)FootholdMap::from_heights(g, {}, "g.csv"); }, {"g.csv", "99 heights"});
  g = grid(10, 10, 0.02);
  g.height_m[3] = std::numeric_limits<float>::infinity();
  expect_error([&] { (void)FootholdMap::from_heights(g, {}, "g.csv"); }, {"g.csv", "infinite"});
  g = grid(10, 10, 0.02);
  FootholdOptions o;
  o.max_slope_rad = -1.0;
  expect_error([&] { (void)FootholdMap::from_heights(g, o); }, {"max_slope_rad"});
}

TEST(FootholdMap, AMapOverTheMemoryLimitIsRefusedBeforeAllocating) {
  GridGeometry huge;
  huge.cell_m = 0.001;
  huge.nx = huge.ny = 1'000'000;  // 10^12 cells: allocating would fail long before
  FootholdOptions o;
  o.max_bytes = std::size_t{1} << 30;
  expect_error([&] { check_foothold_budget(huge, o, "huge.bt"); },
               {"huge.bt", "1000000 x 1000000", "over the limit of 1073741824 bytes"});
  HeightGrid g = grid(100, 100, 0.02);
  o.max_bytes = 1000;
  expect_error([&] { (void)FootholdMap::from_heights(g, o, "small"); },
               {"small", "over the limit"});
}

TEST(FootholdMap, FlatHelperCoversTheRectangle) {
  const FootholdMap map = flat_foothold_map({-1.0, -0.5}, {1.0, 0.5}, 0.04, 0.1);
  EXPECT_EQ(map.geometry().nx, 50);
  EXPECT_EQ(map.geometry().ny, 25);
  ASSERT_NE(map.at(0.0, 0.0), nullptr);
  EXPECT_FLOAT_EQ(map.at(0.0, 0.0)->height_m, 0.1F);
  expect_error([] { (void)flat_foothold_map({0, 0}, {0, 1}, 0.02); }, {"check failed"});
}

}  // namespace
}  // namespace footfall
