// Unknown keys in suites and terrain manifests are errors naming the key,
// the file, the object and the nearest known key.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "footfall/bench/suite.hpp"
#include "test_support.hpp"

namespace footfall::bench {
namespace {

using footfall::testing::expect_error;
using footfall::testing::TempDir;
using footfall::testing::write_text;
using nlohmann::json;

/// A valid suite with an object of every kind the format has: a scorer
/// object, a budget, a generated entry with sampling options and a random
/// pair rule, and a file entry with a list of pairs.
json full_suite() {
  return json::parse(R"({
    "format": "footfall.suite", "version": 1, "name": "keys", "seeds": [1],
    "lookahead_steps": 2, "budget": {"max_steps": 10},
    "scorers": ["hand", {"name": "z", "type": "zero"}],
    "terrains": [
      {"generate": {"kind": "flat", "difficulty": 0.3}, "sample": {"cell": 0.02},
       "pairs": {"random": 1, "start_box": [0.4, 0, 0.5, 0.1], "goal_box": [3, 0, 3.1, 0.1]}},
      {"file": "t.bt", "name": "t", "pairs": [{"start": [0.5, 0, 0], "goal": [3, 0]}]}]})");
}

struct Typo {
  const char* pointer;  ///< where the unknown key goes
  const char* message;  ///< what the error says
};

TEST(SuiteKeys, AnUnknownKeyAnywhereNamesItAndTheNearestKnownOne) {
  EXPECT_NO_THROW((void)parse_suite(full_suite().dump(), "", "suite 's.json'"));
  const Typo typos[] = {
      {"/seed", "unknown key \"seed\" at the top level (did you mean \"seeds\"?)"},
      {"/budgets", "unknown key \"budgets\" at the top level (did you mean \"budget\"?)"},
      {"/lookahead",
       "unknown key \"lookahead\" at the top level (did you mean \"lookahead_steps\"?)"},
      {"/budget/max_step", "unknown key \"max_step\" in budget (did you mean \"max_steps\"?)"},
      {"/scorers/1/wieghts", "unknown key \"wieghts\" in scorers[1] (did you mean \"weights\"?)"},
      {"/terrains/0/pair", "unknown key \"pair\" in terrains[0] (did you mean \"pairs\"?)"},
      {"/terrains/0/generate/dificulty",
       "unknown key \"dificulty\" in terrains[0].generate (did you mean \"difficulty\"?)"},
      {"/terrains/0/sample/cel",
       "unknown key \"cel\" in terrains[0].sample (did you mean \"cell\"?)"},
      {"/terrains/0/pairs/goalbox",
       "unknown key \"goalbox\" in terrains[0].pairs (did you mean \"goal_box\"?)"},
      {"/terrains/1/difficuly",
       "unknown key \"difficuly\" in terrains[1] (did you mean \"difficulty\"?)"},
      {"/terrains/1/pairs/0/strat",
       "unknown key \"strat\" in terrains[1].pairs[0] (did you mean \"start\"?)"},
      // A key of another kind of entry is unknown in this one.
      {"/terrains/1/prefix", "unknown key \"prefix\" in terrains[1]"},
  };
  for (const Typo& t : typos) {
    json j = full_suite();
    j[json::json_pointer(t.pointer)] = 1;
    expect_error([&] { (void)parse_suite(j.dump(), "", "suite 's.json'"); },
                 {std::string("suite 's.json': ") + t.message});
  }
}

TEST(SuiteKeys, ATerrainManifestRefusesUnknownKeys) {
  const TempDir dir;
  const auto suite_over = [&](const json& manifest) {
    write_text(dir.file("m.json"), manifest.dump());
    json s = full_suite();
    s["terrains"] = json::parse(R"([{"manifest": "m.json", "names": ["a"], "pairs": "given"}])");
    return s.dump();
  };
  const json entry = json::parse(
      R"({"name": "a", "kind": "flat", "file": "a.bt", "licence": "x", "source": "y",
          "start": [0.4, 0, 0], "goal": [3, 0], "sample": {}})");
  const json good = {{"format", "footfall.terrain_manifest"},
                     {"version", 1},
                     {"note", "n"},
                     {"terrains", json::array({entry})}};
  EXPECT_NO_THROW((void)parse_suite(suite_over(good), dir.file(""), "suite 's.json'"));
  json top = good;
  top["terain"] = json::array();
  expect_error([&] { (void)parse_suite(suite_over(top), dir.file(""), "suite 's.json'"); },
               {"terrain manifest '", "m.json': unknown key \"terain\" at the top level",
                "did you mean \"terrains\"?"});
  json inner = good;
  inner["terrains"][0]["license"] = "x";
  expect_error([&] { (void)parse_suite(suite_over(inner), dir.file(""), "suite 's.json'"); },
               {"m.json': unknown key \"license\" in terrains[0] (did you mean \"licence\"?)"});
  // The suite entry that names the manifest is checked as a manifest entry.
  json s = json::parse(suite_over(good));
  s["terrains"][0]["name"] = "a";
  expect_error([&] { (void)parse_suite(s.dump(), dir.file(""), "suite 's.json'"); },
               {"unknown key \"name\" in terrains[0] (did you mean \"names\"?)"});
}

TEST(SuiteKeys, EveryShippedSuiteAndTheManifestStillLoad) {
  int suites = 0;
  for (const auto& e :
       std::filesystem::directory_iterator(std::string(FOOTFALL_DATA_DIR) + "/suites")) {
    if (e.path().extension() != ".json") continue;
    EXPECT_NO_THROW((void)load_suite(e.path().string())) << e.path();
    ++suites;
  }
  EXPECT_GE(suites, 5);
}

}  // namespace
}  // namespace footfall::bench
