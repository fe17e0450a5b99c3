// Foothold classification on real sensor maps (the 11 IHMC height maps and
// the 3 scans of data/terrains/manifest.json): on their large level areas —
// floors, stair treads, platform tops, found from the heights alone by
// level_area_mask — at least 95 % of the cells away from the areas' borders
// are valid footholds for the robot the manifest names. With the fixed
// small-robot thresholds of before (2 cm window, 1 cm roughness, 3 cm edge
// jump, no allowance for noise or voxel quantisation) over a third of the
// IHMC floors were invalid.

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "footfall/model/foothold_presets.hpp"
#include "footfall/model/level_areas.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall::terrain {
namespace {

const std::string kDir = std::string(FOOTFALL_DATA_DIR) + "/terrains/";

struct Sampled {
  std::string name;
  FootholdMap map;
};

/// Every real map of the manifest, sampled as the suites sample it.
std::vector<Sampled> real_maps(FootholdOptions (*options)(const RobotModel&)) {
  std::ifstream in(kDir + "manifest.json");
  const nlohmann::json m = nlohmann::json::parse(in);
  std::vector<Sampled> out;
  for (const auto& e : m.at("terrains")) {
    const std::string kind = e.at("kind");
    if (kind != "ihmc" && kind != "scan") continue;
    SampleOptions o;
    const nlohmann::json& s = e.value("sample", nlohmann::json::object());
    if (s.contains("max_surface_z")) o.max_surface_z_m = s.at("max_surface_z");
    o.foothold = options(robot_preset(e.at("robot").get<std::string>()));
    out.push_back(
        {e.at("name"), Terrain::load_any(kDir + e.at("file").get<std::string>()).sample(o)});
  }
  return out;
}

FootholdOptions robot_thresholds(const RobotModel& robot) { return foothold_options(robot); }

TEST(RealMapFootholds, LevelAreasAreAtLeast95PercentValid) {
  const std::vector<Sampled> maps = real_maps(robot_thresholds);
  ASSERT_EQ(maps.size(), 14U);
  for (const Sampled& s : maps) {
    const LevelAreaShare share = valid_share_on_level_areas(s.map);
    std::printf("%-24s noise %.4f m, %d level areas, %zu cells, %.1f %% valid\n", s.name.c_str(),
                s.map.noise_m(), share.areas, share.cells, 100.0 * share.share());
    EXPECT_GE(share.areas, 1) << s.name;
    EXPECT_GE(share.share(), 0.95) << s.name;
  }
}

}  // namespace
}  // namespace footfall::terrain
