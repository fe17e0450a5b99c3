// Unknown JSON keys: the shared check (io/json_fields.hpp) and the weights
// and checkpoint formats that use it.
#include <gtest/gtest.h>

#include <array>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string_view>

#include "footfall/error.hpp"
#include "footfall/learning/weights_io.hpp"
#include "io/json_fields.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using nlohmann::json;
using std::string_view_literals::operator""sv;
using testing::expect_error;
using testing::TempDir;

constexpr std::array kKeys{"seeds"sv, "budget"sv, "lookahead_steps"sv, "name"sv};

TEST(JsonKeys, DistanceCountsEditsSwapsAndPrefixes) {
  EXPECT_EQ(io::key_distance("seeds", "seeds"), 0u);
  EXPECT_EQ(io::key_distance("seed", "seeds"), 1u);
  EXPECT_EQ(io::key_distance("budgets", "budget"), 1u);
  EXPECT_EQ(io::key_distance("lenght", "length"), 1u);              // two letters swapped
  EXPECT_EQ(io::key_distance("lookahead", "lookahead_steps"), 1u);  // a prefix
  EXPECT_EQ(io::key_distance("ab", "abcdef"), 4u);  // too short to count as a prefix
  EXPECT_EQ(io::key_distance("abc", "xyz"), 3u);
  EXPECT_EQ(io::key_distance("", "name"), 4u);
  EXPECT_EQ(io::nearest_key("nmae", kKeys), "name");
  EXPECT_EQ(io::nearest_key("lookahead", kKeys), "lookahead_steps");
  EXPECT_EQ(io::nearest_key("x", std::span<const std::string_view>{}), "");
}

TEST(JsonKeys, AnUnknownKeyNamesTheSourceTheObjectAndTheNearestKey) {
  const auto check = [](const char* text, const std::string& where) {
    io::check_keys(json::parse(text), kKeys, "suite 'x.json'", where);
  };
  EXPECT_NO_THROW(check(R"({"seeds": [1], "name": "a"})", ""));
  expect_error([&] { check(R"({"name": "a", "seed": [1]})", ""); },
               {"suite 'x.json': unknown key \"seed\" at the top level (did you mean \"seeds\"?)"});
  expect_error([&] { check(R"({"budgets": {}})", "scorers[0]"); },
               {"unknown key \"budgets\" in scorers[0] (did you mean \"budget\"?)"});
  expect_error([&] { check(R"({"lookahead": 3})", ""); }, {"did you mean \"lookahead_steps\""});
  // Nothing near: the known keys are listed instead of a guess.
  expect_error([&] { check(R"({"zzzzzz": 1})", ""); },
               {"unknown key \"zzzzzz\"", "(known keys: seeds, budget, lookahead_steps, name)"});
  // A key's control bytes are printed escaped.
  expect_error([&] { check("{\"na\\u001bme\": 1}", ""); }, {"\"na\\x1bme\""});
  // Not an object: left to the parser's own message.
  EXPECT_NO_THROW(check("[1, 2]", ""));
}

TEST(JsonKeys, AFieldReaderReadsOnlyKeysOfItsTable) {
  const json j = json::parse(R"({"name": "a"})");
  const io::JsonFields f(j, "f", kKeys, "f");
  EXPECT_EQ(f.string("name"), "a");
  EXPECT_FALSE(f.has("seeds"));
  EXPECT_THROW((void)f.has("colour"), std::logic_error);  // a parser bug, not bad input
}

WeightsFile trained_file() {
  const StepModel model = testing::flat_model(ComRule::kFixed);
  TrainOptions t;
  t.trajectories = 3;
  const TrainResult r = train_td0(model, t);
  return WeightsFile{r.value, model.config().robot, model.config().grid, ComRule::kFixed,
                     t,       r.transitions,        r.diverged};
}

TEST(JsonKeys, WeightsFilesRefuseUnknownKeysAtEveryLevel) {
  const json good = json::parse(weights_to_json(trained_file()));
  EXPECT_NO_THROW((void)weights_from_json(good.dump(), "w.json"));
  const auto with = [&](const json::json_pointer& at, const json& value) {
    json j = good;
    j[at] = value;
    return j.dump();
  };
  expect_error([&] { (void)weights_from_json(with("/weight"_json_pointer, 1), "w.json"); },
               {"w.json: unknown key \"weight\" at the top level (did you mean \"weights\"?)"});
  expect_error([&] { (void)weights_from_json(with("/robot/nmae"_json_pointer, "x"), "w.json"); },
               {"w.json: unknown key \"nmae\" in robot (did you mean \"name\"?)"});
  expect_error(
      [&] { (void)weights_from_json(with("/robot/limits_rad/kne"_json_pointer, 1), "w.json"); },
      {"unknown key \"kne\" in robot.limits_rad (did you mean \"knee\"?)"});
  expect_error([&] { (void)weights_from_json(with("/training/sed"_json_pointer, 1), "w.json"); },
               {"unknown key \"sed\" in training (did you mean \"seed\"?)"});
  expect_error([&] { (void)weights_from_json(with("/grid/cols"_json_pointer, 1), "w.json"); },
               {"unknown key \"cols\" in grid"});
  expect_error([&] { (void)weights_from_json(with("/scaling/scales"_json_pointer, 1), "w.json"); },
               {"unknown key \"scales\" in scaling (did you mean \"scale\"?)"});
  expect_error([&] { (void)weights_from_json(with("/reward/stuk"_json_pointer, 1), "w.json"); },
               {"unknown key \"stuk\" in reward (did you mean \"stuck\"?)"});
  // Another format is named as such, not by its keys.
  json plan = good;
  plan["format"] = "footfall.plan";
  plan["steps"] = 3;
  expect_error([&] { (void)weights_from_json(plan.dump(), "w.json"); },
               {"format is 'footfall.plan'"});
}

TEST(JsonKeys, TheShippedWeightsLoad) {
  EXPECT_NO_THROW((void)load_weights(std::string(FOOTFALL_DATA_DIR) + "/weights/navigation.json"));
}

TEST(JsonKeys, CheckpointsRecordTheirRunAndRefuseUnknownKeys) {
  const TempDir dir;
  Checkpoint c{trained_file(), 3, {1, 2, 3}, {1, 2, 3, 4}, {}};
  c.run.preset = "terrain";
  c.run.terrain = RunTerrain{"t.bt", "fnv1a64:00000000000000ff", 0.02, 0.35, 1.5};
  c.run.start_W = {0.4, 0.1};
  c.run.goal_W = {5.6, -0.1};
  save_checkpoint(dir.file("ck.json"), c);
  const Checkpoint back = load_checkpoint(dir.file("ck.json"));
  EXPECT_EQ(back.run.preset, "terrain");
  ASSERT_TRUE(back.run.terrain.has_value());
  EXPECT_EQ(back.run.terrain->file, "t.bt");
  EXPECT_EQ(back.run.terrain->hash, "fnv1a64:00000000000000ff");
  EXPECT_EQ(back.run.terrain->cell_m, 0.02);
  EXPECT_EQ(back.run.terrain->clearance_m, 0.35);
  EXPECT_EQ(back.run.terrain->max_surface_z_m, 1.5);
  EXPECT_EQ(back.run.start_W, c.run.start_W);
  EXPECT_EQ(back.run.goal_W, c.run.goal_W);
  EXPECT_NO_THROW((void)load_weights(dir.file("ck.json")));  // still a weights file

  c.run.terrain.reset();  // flat ground: "terrain": null
  save_checkpoint(dir.file("flat.json"), c);
  EXPECT_FALSE(load_checkpoint(dir.file("flat.json")).run.terrain.has_value());

  const json saved = json::parse(testing::read_text(dir.file("ck.json")));
  const auto load_with = [&](const json::json_pointer& at, const json& value) {
    json j = saved;
    j[at] = value;
    testing::write_text(dir.file("bad.json"), j.dump());
    return load_checkpoint(dir.file("bad.json"));
  };
  expect_error([&] { (void)load_with("/checkpoint/episode_done"_json_pointer, 1); },
               {"checkpoint '", "bad.json': unknown key \"episode_done\" in checkpoint",
                "did you mean \"episodes_done\""});
  expect_error([&] { (void)load_with("/checkpoint/run/goals"_json_pointer, 1); },
               {"unknown key \"goals\" in checkpoint.run (did you mean \"goal\"?)"});
  expect_error([&] { (void)load_with("/checkpoint/run/terrain/hsh"_json_pointer, 1); },
               {"unknown key \"hsh\" in checkpoint.run.terrain (did you mean \"hash\"?)"});
  // A checkpoint written before runs were recorded cannot be resumed safely.
  json old = saved;
  old["checkpoint"].erase("run");
  testing::write_text(dir.file("old.json"), old.dump());
  expect_error([&] { (void)load_checkpoint(dir.file("old.json")); }, {"key 'run' is missing"});
}

}  // namespace
}  // namespace footfall
