#include "footfall/terrain/terrain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>

#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/heightmap.hpp"
#include "test_support.hpp"

namespace footfall::terrain {
namespace {

using footfall::testing::expect_error;
using footfall::testing::read_text;
using footfall::testing::TempDir;
using footfall::testing::write_text;

const std::string kData = std::string(FOOTFALL_DATA_DIR) + "/terrains";

/// A smooth bump on a 2 m × 1 m grid at `cell`, origin on the voxel grid.
HeightGrid bump(double cell) {
  HeightGrid g = HeightGrid::flat({-1.0, -0.5}, static_cast<int>(std::lround(2.0 / cell)),
                                  static_cast<int>(std::lround(1.0 / cell)), cell);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d p = g.geometry.centre_W(i, j);
      g.at(i, j) = static_cast<float>(0.1 * std::exp(-p.squaredNorm() / 0.1) + 0.013 * p.x());
    }
  return g;
}

void expect_same_heights(const HeightGrid& a, const HeightGrid& b, double tol) {
  ASSERT_EQ(a.geometry.nx, b.geometry.nx);
  ASSERT_EQ(a.geometry.ny, b.geometry.ny);
  EXPECT_NEAR((a.geometry.origin_W - b.geometry.origin_W).norm(), 0.0, 1e-9);
  for (std::size_t k = 0; k < a.height_m.size(); ++k) {
    ASSERT_EQ(std::isnan(a.height_m[k]), std::isnan(b.height_m[k])) << k;
    if (!std::isnan(a.height_m[k])) {
      ASSERT_NEAR(a.height_m[k], b.height_m[k], tol) << k;
    }
  }
}

TEST(Terrain, HeightmapOctreeAndFootholdsAgreeWithinOneVoxel) {
  for (double cell : {0.02, 0.05}) {
    const HeightGrid g = bump(cell);
    const Terrain t = Terrain::from_heights(g);
    EXPECT_DOUBLE_EQ(t.resolution_m(), cell);
    const HeightGrid back = t.heights();
    expect_same_heights(g, back, cell);
    const FootholdMap map = t.sample();
    for (int j = 0; j < g.geometry.ny; ++j)
      for (int i = 0; i < g.geometry.nx; ++i) {
        const Eigen::Vector2d p = g.geometry.centre_W(i, j);
        const FootholdCell* c = map.at(p.x(), p.y());
        ASSERT_NE(c, nullptr);
        ASSERT_NEAR(c->height_m, g.at(i, j), cell);
      }
  }
}

// Regression: sampled at 4 cm, a 3 cm octree lost its top layer on every
// third row (column centres on pruned-leaf boundaries fell between the two
// leaves, whose centres OctoMap gives as floats), and the IHMC ramp's start
// became untraversable.
TEST(Terrain, ACellThatIsNotAMultipleOfTheResolutionKeepsEverySurface) {
  HeightGrid g = HeightGrid::flat({-0.39, -2.91}, 100, 100, 0.03, -0.18F);
  const Terrain t = Terrain::from_heights(g);
  for (double cell : {0.04, 0.05, 0.07}) {
    SampleOptions o;
    o.cell_m = cell;
    const HeightGrid h = t.heights(o);
    int wrong = 0, supported = 0;
    for (int j = 1; j + 1 < h.geometry.ny; ++j)
      for (int i = 1; i + 1 < h.geometry.nx; ++i) {
        if (std::isnan(h.at(i, j))) continue;
        ++supported;
        wrong += std::abs(h.at(i, j) + 0.18F) > 1e-4F;
      }
    EXPECT_GT(supported, 0) << cell;
    EXPECT_EQ(wrong, 0) << cell;
  }
}

TEST(Terrain, BinaryAndFullFilesRoundTrip) {
  const TempDir dir;
  const Terrain t = Terrain::from_heights(bump(0.04));
  for (const char* name : {"t.bt", "t.ot"}) {
    const std::string path = dir.file(name);
    t.save(path);
    const Terrain back = Terrain::load(path);
    EXPECT_EQ(back.info().leaf_count, t.info().leaf_count) << name;
    EXPECT_EQ(back.info().occupied_leaf_count, t.info().occupied_leaf_count) << name;
    expect_same_heights(t.heights(), back.heights(), 1e-6);
  }
  // Saving leaves no temporary file beside the output.
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("")))
    files += e.is_regular_file();
  EXPECT_EQ(files, 2);
  expect_error([&] { t.save(dir.file("t.png")); }, {"t.png", "extension"});
}

TEST(Terrain, TheCeilingRuleChoosesTheSurfaceWithRoomAbove) {
  // A floor at z = 0 and, over x in [0, 1), a 4 cm slab (a table) at 0.3 m.
  HeightGrid two;
  two.geometry.origin_W = {-1.0, -0.5};
  two.geometry.cell_m = 0.02;
  two.geometry.nx = 100;
  two.geometry.ny = 50;
  two.height_m.assign(two.geometry.cell_count(), 0.0F);
  HeightGrid top = two;
  for (int j = 0; j < 50; ++j)
    for (int i = 0; i < 100; ++i) top.at(i, j) = i >= 50 ? 0.30F : std::nanf("");
  const Terrain both = Terrain::from_layers({two, top}, BuildOptions{.fill_voxels = 2});
  SampleOptions o;
  o.ceiling_clearance_m = 0.2;
  // The table top has open space above it: it is the foothold there.
  FootholdMap map = both.sample(o);
  EXPECT_NEAR(map.at(0.5, 0.0)->height_m, 0.30, 0.02);
  EXPECT_NEAR(map.at(-0.5, 0.0)->height_m, 0.0, 0.02);
  // Ignore surfaces above 0.2 m: under the table the floor has 0.26 m of room.
  o.max_surface_z_m = 0.2;
  map = both.sample(o);
  EXPECT_NEAR(map.at(0.5, 0.0)->height_m, 0.0, 0.02);
  // A body needing 0.3 m of room cannot stand under it: no foothold there.
  o.ceiling_clearance_m = 0.3;
  map = both.sample(o);
  EXPECT_EQ(map.at(0.5, 0.0)->reason, FootholdReason::kNoSupport);
  EXPECT_NEAR(map.at(-0.5, 0.0)->height_m, 0.0, 0.02);
}

TEST(Terrain, TheRealScansLoadAndYieldWalkableFootholds) {
  struct Scan {
    const char* file;
    double max_surface_z;
    double min_valid;
  };
  for (const Scan& s :
       {Scan{"scans/geb079.bt", 1.0, 0.10}, Scan{"scans/freiburg1_360.bt", 1.5, 0.05},
        Scan{"scans/scan_dat_0.1.bt", 1.0, 0.03}}) {
    const Terrain t = Terrain::load(kData + "/" + s.file);
    SampleOptions o;
    o.max_surface_z_m = s.max_surface_z;
    const FootholdMap map = t.sample(o);
    EXPECT_GT(map.valid_fraction(), s.min_valid) << s.file;
    EXPECT_GT(map.valid_fraction() * static_cast<double>(map.cells().size()), 3000) << s.file;
    EXPECT_LE(map.height_range()[1], s.max_surface_z + 1e-6) << s.file;
  }
}

TEST(Terrain, DamagedOctreeFilesAreRefusedWithTheirName) {
  const TempDir dir;
  const std::string good = read_text(kData + "/scans/geb079.bt");
  const auto refused = [&](const std::string& name, const std::string& bytes,
                           const std::string& needle) {
    const std::string path = dir.file(name);
    write_text(path, bytes);
    expect_error([&] { (void)Terrain::load(path); }, {path, needle});
  };
  expect_error([&] { (void)Terrain::load(dir.file("missing.bt")); },
               {"missing.bt", "no such file"});
  refused("empty.bt", "", "empty");
  refused("magic.bt", "# not an octomap\n" + good.substr(40), "not a readable binary octree");
  refused("half.bt", good.substr(0, good.size() / 2), "not a readable binary octree");
  refused("cut.bt", good.substr(0, good.size() - 10), "not a readable binary octree");
  std::string absurd = good;
  const auto at = absurd.find("size ");
  ASSERT_NE(at, std::string::npos);
  absurd.replace(at, absurd.find('\n', at) - at, "size 99999999999");
  refused("absurd.bt", absurd, "not a readable binary octree");
  refused("junk.ot", "random bytes \x01\x02\x03", "not a readable octree");
  refused("wrong.xyz", good, "unknown extension");
  // A full (.ot) file cut short: OctoMap returns a partial tree; footfall refuses it.
  const Terrain t = Terrain::from_heights(bump(0.04));
  t.save(dir.file("full.ot"));
  const std::string ot = read_text(dir.file("full.ot"));
  refused("cut.ot", ot.substr(0, ot.size() * 2 / 3), "truncated or damaged");
  std::string big = ot;
  const auto sz = big.find("size ");
  ASSERT_NE(sz, std::string::npos);
  big.replace(sz, big.find('\n', sz) - sz, "size 99999999999");
  refused("absurd.ot", big, "the header says 99999999999");
  // Garbled child bits: OctoMap's own reader would recurse until the stack
  // overflows (seen under ASan); footfall refuses the file before reading it.
  std::string garbled = ot;
  const auto data = garbled.find("data\n") + 5;
  for (std::size_t k = data; k < garbled.size(); ++k) garbled[k] = '\xff';
  refused("garbled.ot", garbled, "truncated or damaged");
  std::string color = ot;
  color.replace(color.find("id OcTree"), 9, "id ColorOcTree");
  refused("color.ot", color, "holds a ColorOcTree");
}

TEST(Terrain, AnOctreeOverTheMemoryLimitIsRefused) {
  BuildOptions o;
  o.max_bytes = 1000;
  expect_error([&] { (void)Terrain::from_heights(bump(0.02), o); }, {"over the limit"});
  SampleOptions s;
  s.cell_m = 1e-4;  // 20000 x 10000 cells
  s.foothold.max_bytes = 1 << 20;
  expect_error([&] { (void)Terrain::from_heights(bump(0.04)).sample(s); },
               {"terrain sample", "over the limit"});
}

// --- heightmaps ---------------------------------------------------------------

std::string pgm(int w, int h, int maxval, const std::vector<unsigned>& px) {
  std::string s = "P5\n# a comment\n" + std::to_string(w) + " " + std::to_string(h) + "\n" +
                  std::to_string(maxval) + "\n";
  for (unsigned v : px) {
    if (maxval > 255) s.push_back(static_cast<char>(v >> 8));
    s.push_back(static_cast<char>(v & 0xFF));
  }
  return s;
}

TEST(Heightmap, ReadsPgm8And16WithTopRowAtMaxY) {
  const TempDir dir;
  write_text(dir.file("a.pgm"), pgm(3, 2, 255, {0, 51, 255, 102, 0, 0}));
  HeightmapImport im;
  im.cell_m = 0.1;
  im.z_scale_m = 0.5;
  im.origin_W = {1.0, 2.0};
  const HeightGrid g = read_heightmap(dir.file("a.pgm"), im);
  EXPECT_EQ(g.geometry.nx, 3);
  EXPECT_EQ(g.geometry.ny, 2);
  EXPECT_EQ(g.geometry.origin_W, Eigen::Vector2d(1.0, 2.0));
  EXPECT_FLOAT_EQ(g.at(2, 1), 0.5F);  // top-right pixel: max grey, max y
  EXPECT_FLOAT_EQ(g.at(1, 1), 0.1F);
  EXPECT_FLOAT_EQ(g.at(0, 0), 0.2F);  // bottom-left pixel
  write_text(dir.file("b.pgm"), pgm(2, 1, 65535, {65535, 32768}));
  const HeightGrid h = read_heightmap(dir.file("b.pgm"), im);
  EXPECT_FLOAT_EQ(h.at(0, 0), 0.5F);
  EXPECT_NEAR(h.at(1, 0), 0.25, 1e-5);
}

TEST(Heightmap, CsvAndPgmRoundTrip) {
  const TempDir dir;
  HeightGrid g = bump(0.05);
  g.at(3, 4) = std::nanf("");
  write_csv_heightmap(dir.file("g.csv"), g);
  HeightmapImport im;
  im.cell_m = 0.05;
  im.origin_W = g.geometry.origin_W;
  expect_same_heights(g, read_heightmap(dir.file("g.csv"), im), 1e-6);
  const Eigen::Vector2d range = write_pgm_heightmap(dir.file("g.pgm"), g);
  im.z_scale_m = range[1] - range[0];
  im.z_offset_m = range[0];
  HeightGrid back = read_heightmap(dir.file("g.pgm"), im);
  back.at(3, 4) = std::nanf("");  // PGM has no "no support": grey 0
  expect_same_heights(g, back, (range[1] - range[0]) / 65535.0 + 1e-6);
}

TEST(Heightmap, BadFilesAreRefusedWithTheirNameAndProblem) {
  const TempDir dir;
  HeightmapImport im;
  const auto refused = [&](const std::string& name, const std::string& bytes,
                           const std::string& needle, HeightmapImport o = {}) {
    const std::string path = dir.file(name);
    write_text(path, bytes);
    expect_error([&] { (void)read_heightmap(path, o); }, {path, needle});
  };
  refused("magic.pgm", "P2\n2 2\n255\n0 0 0 0\n", "P5");
  refused("short.pgm", pgm(4, 4, 255, {1, 2, 3}), "need 16 bytes");
  refused("zero.pgm", pgm(0, 4, 255, {}), "not positive");
  refused("absurd.pgm", "P5\n100000 100000\n255\n", "exceed the limit");
  refused("maxval.pgm", "P5\n1 1\n70000\n\x01\x02", "maxval");
  refused("text.pgm", "P5\nwide 1\n255\n\x01", "width 'wide'");
  HeightmapImport zero;
  zero.cell_m = 0.0;
  refused("cell0.pgm", pgm(1, 1, 255, {1}), "cell size", zero);
  HeightmapImport negative;
  negative.cell_m = -0.02;
  refused("cellneg.csv", "0,0\n0,0\n", "cell size", negative);
  refused("ragged.csv", "0,0,0\n0,0\n", "line 2 has 2 columns");
  refused("nan.csv", "0,nan\n0,0\n", "line 1, column 2: 'nan'");
  refused("inf.csv", "0,0\n0,inf\n", "line 2, column 2");
  refused("word.csv", "0,ground\n", "'ground'");
  refused("empty.csv", "", "empty");
  refused("none.csv", "# only a comment\n", "no rows");
  refused("map.tif", "xx", "unknown extension");
  expect_error([&] { (void)read_heightmap(dir.file("missing.csv"), im); }, {"missing.csv"});
}

TEST(Heightmap, IhmcMapsDecodeWithTheirGoalOnTheRightCells) {
  // data/terrains/ihmc/README.md: the goal of ramp lands on cells 0.26-0.28 m
  // (goal z 0.28), of stairs_2 on 0.84-0.88 m (goal z 0.86).
  struct Case {
    const char* file;
    Eigen::Vector2d goal;
    double z;
  };
  for (const Case& c :
       {Case{"ramp.json", {2.85, -0.4}, 0.28}, Case{"stairs_2.json", {3.6, 0.17}, 0.86},
        Case{"ramp_2.json", {-2.85, -0.33}, 0.29}}) {
    const HeightGrid g = read_ihmc_heightmap(kData + "/ihmc/" + c.file);
    EXPECT_EQ(g.geometry.nx, 167);
    EXPECT_DOUBLE_EQ(g.geometry.cell_m, 0.03);
    const int i = static_cast<int>(std::floor((c.goal.x() - g.geometry.origin_W.x()) / 0.03));
    const int j = static_cast<int>(std::floor((c.goal.y() - g.geometry.origin_W.y()) / 0.03));
    EXPECT_NEAR(g.at(i, j), c.z, 0.03) << c.file;
  }
  const HeightGrid course = read_ihmc_heightmap(kData + "/ihmc/obstacle_course.json");
  EXPECT_EQ(course.geometry.nx, 235);
}

TEST(Heightmap, BadIhmcFilesAreRefused) {
  const TempDir dir;
  const auto refused = [&](const std::string& name, const std::string& text,
                           const std::string& needle) {
    const std::string path = dir.file(name);
    write_text(path, text);
    expect_error([&] { (void)read_ihmc_heightmap(path); }, {path, needle});
  };
  const std::string head =
      R"({"m":{"xy_resolution":0.03,"grid_size_xy":1.0,"grid_center_x":0,"grid_center_y":0,)"
      R"("estimated_ground_height":0,)";
  refused("text.json", "not json", "not valid JSON");
  refused("two.json", R"({"a":{},"b":{}})", "one object");
  refused("nores.json", R"({"m":{"grid_size_xy":1}})", "xy_resolution");
  refused("count.json", head + R"("keys":[1,2],"heights":[0.1]}})", "2 keys but 1 heights");
  refused("off.json", head + R"("keys":[100000],"heights":[0.1]}})", "off the");
  refused("zero.json",
          R"({"m":{"xy_resolution":0,"grid_size_xy":1.0,"grid_center_x":0,"grid_center_y":0,)"
          R"("estimated_ground_height":0,"keys":[],"heights":[]}})",
          "xy_resolution must be positive");
}

TEST(Heightmap, IhmcsOlderSerialisationReadsAsTheCurrentOne) {
  // The older files write "cell_size_in_meters" twice: the resolution, then the grid size.
  const TempDir dir;
  const std::string cells =
      R"("grid_center_x":0.5,"grid_center_y":-0.2,)"
      R"("estimated_ground_height":-0.1,"keys":[0,12,40],"heights":[0.25,0.5,0.75]}})";
  const std::string current = dir.file("current.json"), older = dir.file("older.json");
  write_text(current, R"({"m":{"xy_resolution":0.1,"grid_size_xy":0.6,)" + cells);
  write_text(older, R"({"m":{"cell_size_in_meters":0.1,"cell_size_in_meters":0.6,)" + cells);
  const HeightGrid a = read_ihmc_heightmap(current), b = read_ihmc_heightmap(older);
  EXPECT_EQ(b.geometry.nx, 7);
  EXPECT_EQ(b.geometry.ny, 7);
  EXPECT_DOUBLE_EQ(b.geometry.cell_m, 0.1);
  EXPECT_EQ(b.geometry.origin_W, a.geometry.origin_W);
  EXPECT_EQ(b.height_m, a.height_m);
  EXPECT_FLOAT_EQ(b.at(5, 1), 0.5F);  // key 12 = 5 + 1 * 7

  // Without an estimated ground height the unlisted cells have no data.
  const std::string bare = dir.file("bare.json");
  write_text(bare, R"({"m":{"cell_size_in_meters":0.1,"cell_size_in_meters":0.6,)"
                   R"("grid_center_x":0,"grid_center_y":0,"keys":[3],"heights":[0.2]}})");
  const HeightGrid c = read_ihmc_heightmap(bare);
  EXPECT_FLOAT_EQ(c.at(3, 0), 0.2F);
  EXPECT_TRUE(std::isnan(c.at(4, 0)));

  const std::string once = dir.file("once.json");
  write_text(once, R"({"m":{"cell_size_in_meters":0.1,"grid_center_x":0,"grid_center_y":0,)"
                   R"("keys":[],"heights":[]}})");
  expect_error([&] { (void)read_ihmc_heightmap(once); }, {once, "appears once", "twice"});
}

TEST(OctreeFile, ReportsTheOctomapVersionAndSummarisesAFile) {
  EXPECT_EQ(octomap_version().rfind("OctoMap 1.", 0), 0u);
  const OctreeInfo info = read_octree_info(kData + "/scans/geb079.bt");
  EXPECT_NEAR(info.resolution_m, 0.08, 1e-9);
  EXPECT_GT((info.max_W - info.min_W).x(), 30.0);  // a 39 m × 15 m corridor
}

}  // namespace
}  // namespace footfall::terrain
