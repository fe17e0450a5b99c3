// data/terrains/manifest.json: every entry names a file that loads, with its
// source and licence, and the small-robot entries' starts can be stood on.

#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>

#include "footfall/learning/step_model.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"
#include "test_support.hpp"

namespace footfall::terrain {
namespace {

const std::string kDir = std::string(FOOTFALL_DATA_DIR) + "/terrains/";

nlohmann::json manifest() {
  std::ifstream in(kDir + "manifest.json");
  return nlohmann::json::parse(in);
}

Terrain load_entry(const nlohmann::json& e) {
  return Terrain::load_any(kDir + e.at("file").get<std::string>());
}

TEST(Manifest, EveryEntryLoadsAndNamesItsSource) {
  const nlohmann::json m = manifest();
  EXPECT_EQ(m.at("format"), "footfall.terrain_manifest");
  std::set<std::string> names, generated_kinds;
  for (const auto& e : m.at("terrains")) {
    const std::string name = e.at("name");
    SCOPED_TRACE(name);
    EXPECT_TRUE(names.insert(name).second) << "duplicate name";
    EXPECT_FALSE(e.at("source").get<std::string>().empty());
    EXPECT_FALSE(e.at("licence").get<std::string>().empty());
    EXPECT_EQ(e.at("start").size(), 3u);
    EXPECT_EQ(e.at("goal").size(), 2u);
    const Terrain t = load_entry(e);
    EXPECT_GT(t.info().occupied_leaf_count, 0u);
    if (e.at("kind") != "scan" && e.at("kind") != "ihmc") {
      generated_kinds.insert(e.at("kind").get<std::string>());
      EXPECT_NO_THROW((void)terrain_kind_from_string(e.at("kind").get<std::string>()));
    }
  }
  // Every generated kind at three difficulties.
  EXPECT_EQ(generated_kinds.size(), curriculum_kind_names().size());
  EXPECT_EQ(names.size(), curriculum_kind_names().size() * 3 + 3 + 11);
}

TEST(Manifest, SmallRobotStartsAreStandable) {
  const nlohmann::json m = manifest();  // not a temporary: the loop refers into it
  for (const auto& e : m.at("terrains")) {
    if (e.at("robot") != "small") continue;
    SCOPED_TRACE(e.at("name").get<std::string>());
    SampleOptions o;
    o.cell_m = RobotModel{}.grid_cell_m;
    if (e.at("sample").contains("max_surface_z"))
      o.max_surface_z_m = e.at("sample").at("max_surface_z");
    StepModelConfig c;
    c.terrain = std::make_shared<FootholdMap>(load_entry(e).sample(o));
    const auto& s = e.at("start");
    const auto& g = e.at("goal");
    const StepModel model(c, ReferencePath({{s[0].get<double>(), s[1].get<double>()},
                                            {g[0].get<double>(), g[1].get<double>()}}));
    EXPECT_EQ(model.start().outcome, StepOutcome::kStable);
    ASSERT_NE(c.terrain->at(g[0].get<double>(), g[1].get<double>()), nullptr);
  }
}

}  // namespace
}  // namespace footfall::terrain
