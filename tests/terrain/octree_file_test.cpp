#include "footfall/terrain/octree_file.hpp"

#include <gtest/gtest.h>

#include <fstream>

#include "footfall/error.hpp"
#include "test_support.hpp"

namespace footfall::terrain {
namespace {

const std::string kScan = std::string(FOOTFALL_DATA_DIR) + "/terrains/scans/geb079.bt";

TEST(OctreeFile, LoadsTheCorridorScan) {
  const OctreeInfo info = read_octree_info(kScan);
  EXPECT_NEAR(info.resolution_m, 0.08, 1e-9);
  EXPECT_GT(info.leaf_count, 1000u);
  EXPECT_GT(info.occupied_leaf_count, 0u);
  EXPECT_LE(info.occupied_leaf_count, info.leaf_count);
  const Eigen::Vector3d extent = info.max_W - info.min_W;
  EXPECT_GT(extent.x(), 30.0);  // a 39 m × 15 m corridor
  EXPECT_GT(extent.y(), 10.0);
}

void expect_error(const std::string& path, const std::string& needle) {
  footfall::testing::expect_error([&] { (void)read_octree_info(path); }, {path, needle});
}

TEST(OctreeFile, DamagedFilesAreRefused) {
  const footfall::testing::TempDir dir;
  const std::string good = footfall::testing::read_text(kScan);
  expect_error(dir.file("missing.bt"), "no such file");
  footfall::testing::write_text(dir.file("empty.bt"), "");
  expect_error(dir.file("empty.bt"), "empty");
  footfall::testing::write_text(dir.file("magic.bt"), "# not an octomap\n" + good.substr(40));
  expect_error(dir.file("magic.bt"), "not a readable binary octree");
  footfall::testing::write_text(dir.file("half.bt"), good.substr(0, good.size() / 2));
  expect_error(dir.file("half.bt"), "not a readable binary octree");
  footfall::testing::write_text(dir.file("junk.ot"), "random bytes \x01\x02\x03");
  expect_error(dir.file("junk.ot"), "not a readable octree");
}

TEST(OctreeFile, ReportsTheOctomapVersion) {
  EXPECT_EQ(octomap_version().rfind("OctoMap 1.", 0), 0u);
}

}  // namespace
}  // namespace footfall::terrain
