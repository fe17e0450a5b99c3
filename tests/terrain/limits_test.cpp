// Sizes and work read from a few bytes are checked against documented limits
// before anything is allocated or computed.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/heightmap.hpp"
#include "footfall/terrain/terrain.hpp"
#include "test_support.hpp"

namespace footfall::terrain {
namespace {

using testing::expect_error;
using testing::TempDir;

std::string flat_bt(const TempDir& dir) {
  GeneratorOptions g;
  g.length_m = 2.0;
  g.width_m = 1.0;
  const std::string path = dir.file("flat.bt");
  Terrain::from_heights(generate_heights(g)).save(path);
  return path;
}

std::string with_resolution(const TempDir& dir, const std::string& src, const std::string& res) {
  std::string bytes = testing::read_text(src);
  const auto at = bytes.find("res 0.02");
  EXPECT_NE(at, std::string::npos);
  bytes.replace(at, 8, "res " + res);
  const std::string path = dir.file("res.bt");
  testing::write_text(path, bytes);
  return path;
}

TEST(TerrainLimits, AResolutionOutsideTheLimitsIsRefusedBeforeOctoMapReadsIt) {
  const TempDir dir;
  const std::string good = flat_bt(dir);
  for (const char* res : {"1e300", "1e-9", "0.0001", "0", "-0.02", "nan", "x"})
    expect_error([&] { (void)Terrain::load(with_resolution(dir, good, res)); },
                 {"res.bt", "resolution"});
  EXPECT_NO_THROW((void)Terrain::load(with_resolution(dir, good, "0.001")));
}

TEST(TerrainLimits, ABtCutByOneOrTwoBytesIsDamaged) {
  const TempDir dir;
  const std::string bytes = testing::read_text(flat_bt(dir));
  for (std::size_t cut : {1u, 2u}) {
    testing::write_text(dir.file("cut.bt"), bytes.substr(0, bytes.size() - cut));
    expect_error([&] { (void)Terrain::load(dir.file("cut.bt")); },
                 {"cut.bt", "truncated or damaged"});
  }
}

TEST(TerrainLimits, SamplingIsBoundedBeforeTheWork) {
  const TempDir dir;
  const Terrain t = Terrain::load(flat_bt(dir));
  SampleOptions o;
  o.cell_m = 1e-4;  // 20000 x 10000 columns
  expect_error([&] { (void)t.heights(o); }, {"over the limit of 16777216 columns"});
  o.cell_m = 1e-3;  // 2000 x 1000 columns, each fitting a 41 x 41 window
  expect_error([&] { (void)t.sample(o); }, {"plane-fit samples, over the limit"});
  o.cell_m = 0.0;
  o.min_W = {-1e300, -1e300};
  o.max_W = {1e300, 1e300};
  expect_error([&] { (void)t.heights(o); }, {"over the limit of 16777216 columns"});
}

TEST(TerrainLimits, AHugeIhmcGridIsRefusedBeforeAllocating) {
  const TempDir dir;
  for (const char* size : {"99999", "35000", "1e300"}) {
    testing::write_text(dir.file("big.json"),
                        std::string(R"({"m":{"xy_resolution":1,"grid_size_xy":)") + size +
                            R"(,"grid_center_x":0,"grid_center_y":0,)"
                            R"("estimated_ground_height":0,"keys":[],"heights":[]}})");
    expect_error([&] { (void)read_ihmc_heightmap(dir.file("big.json")); },
                 {"big.json", "over the limit of 67108864 cells"});
  }
}

TEST(TerrainLimits, AHugeGeneratedTerrainNamesTheLimit) {
  GeneratorOptions g;
  g.length_m = 1000.0;
  g.width_m = 1000.0;
  expect_error([&] { g.validate(); }, {"1000 m x 1000 m", "over the limit of 50000000 cells"});
}

}  // namespace
}  // namespace footfall::terrain
