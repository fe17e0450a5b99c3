#include "footfall/learning/weights_io.hpp"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "footfall/error.hpp"
#include "test_support.hpp"

namespace footfall {
namespace {

using testing::TempDir;

WeightsFile trained_file() {
  const StepModel model = testing::flat_model(ComRule::kFixed);
  TrainOptions t;
  t.trajectories = 10;
  t.seed = 9;
  const TrainResult r = train_td0(model, t);
  return WeightsFile{r.value, model.config().robot, model.config().grid, ComRule::kFixed,
                     t,       r.transitions,        r.diverged};
}

TEST(WeightsIo, SaveThenLoadIsIdentical) {
  const TempDir dir;
  const WeightsFile w = trained_file();
  ASSERT_GT(w.value.weights().cwiseAbs().maxCoeff(), 0.0);
  save_weights(dir.file("w.json"), w);
  const WeightsFile back = load_weights(dir.file("w.json"));
  EXPECT_EQ(back.value.weights(), w.value.weights());  // bit for bit
  EXPECT_EQ(back.value.scaling().centre, w.value.scaling().centre);
  EXPECT_EQ(back.value.scaling().scale, w.value.scaling().scale);
  EXPECT_EQ(back.value.feature_set(), FeatureSet::kSeed35);
  EXPECT_EQ(back.robot.name, "small");
  EXPECT_EQ(back.robot.limits.knee_max_rad, w.robot.limits.knee_max_rad);
  EXPECT_EQ(back.grid.size(), 70);
  EXPECT_EQ(back.com_rule, ComRule::kFixed);
  EXPECT_EQ(back.training.seed, 9u);
  EXPECT_EQ(back.training.trajectories, 10);
  EXPECT_EQ(back.transitions, w.transitions);
  // A second save of the loaded file gives the same bytes.
  save_weights(dir.file("again.json"), back);
  EXPECT_EQ(testing::read_text(dir.file("w.json")), testing::read_text(dir.file("again.json")));
  // Nothing is left beside the file (the temporary was renamed).
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("")))
    files += e.is_regular_file();
  EXPECT_EQ(files, 2);
}

TEST(WeightsIo, TheRewardRoundTripsAndOlderFilesGetTheDefaults) {
  WeightsFile w = trained_file();
  w.reward.fall_reward = -5.0;
  w.reward.stuck_reward = -5.0;
  w.reward.progress_per_m = 1.0;
  w.reward.step_cost = 0.25;
  const std::string text = weights_to_json(w);
  const WeightsFile back = weights_from_json(text, "w");
  EXPECT_EQ(back.reward.fall_reward, -5.0);
  EXPECT_EQ(back.reward.stuck_reward, -5.0);
  EXPECT_EQ(back.reward.progress_per_m, 1.0);
  EXPECT_EQ(back.reward.step_cost, 0.25);
  // A file written before the block existed: the report's reward.
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("reward");
  const WeightsFile old = weights_from_json(j.dump(), "old");
  EXPECT_EQ(old.reward.fall_reward, RewardOptions{}.fall_reward);
  EXPECT_EQ(old.reward.step_cost, 0.0);
  j = nlohmann::json::parse(text);
  j["reward"]["step_cost"] = -1.0;
  testing::expect_error([&] { (void)weights_from_json(j.dump(), "neg"); }, {"neg", "step_cost"});
  j["reward"].erase("step_cost");
  testing::expect_error([&] { (void)weights_from_json(j.dump(), "missing"); },
                        {"missing", "step_cost"});
}

/// Expects load_weights(path) to throw an Error whose message holds `path` and `needle`.
void expect_load_error(const std::string& path, const std::string& needle) {
  testing::expect_error([&] { (void)load_weights(path); }, {path, needle});
}

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

class WeightsIoBadInput : public ::testing::Test {
 protected:
  void SetUp() override {
    save_weights(dir_.file("good.json"), trained_file());
    good_ = testing::read_text(dir_.file("good.json"));
  }
  std::string write(const std::string& name, const std::string& text) {
    testing::write_text(dir_.file(name), text);
    return dir_.file(name);
  }
  TempDir dir_;
  std::string good_;
};

TEST_F(WeightsIoBadInput, MissingFile) {
  expect_load_error(dir_.file("nope.json"), "no such file");
}

TEST_F(WeightsIoBadInput, EmptyAndTruncatedFiles) {
  expect_load_error(write("empty.json", ""), "not valid JSON");
  expect_load_error(write("half.json", good_.substr(0, good_.size() / 2)), "not valid JSON");
}

TEST_F(WeightsIoBadInput, NotJson) {
  expect_load_error(write("text.json", "weights: 1, 2, 3\n"), "not valid JSON");
  expect_load_error(write("array.json", "[1, 2, 3]"), "expected a JSON object");
  // A number no double holds: the JSON parser's out_of_range, not only its
  // parse_error, is bad input (found by fuzz_weights).
  expect_load_error(write("huge.json", "{\"dimension\": 3.8e85638555701}"), "not valid JSON");
}

TEST_F(WeightsIoBadInput, AnotherFeatureSetOrDimension) {
  expect_load_error(write("set.json", replace(good_, "\"seed35\"", "\"seed23\"")),
                    "does not match feature set seed23");
  expect_load_error(write("dim.json", replace(good_, "\"dimension\": 35", "\"dimension\": 34")),
                    "dimension 34");
  expect_load_error(write("unknown.json", replace(good_, "\"seed35\"", "\"seed99\"")),
                    "unknown feature set 'seed99'");
  expect_load_error(write("short.json", replace(good_, "\"weights\": [", "\"weights\": [1.0, ")),
                    "has 36 values, expected 35");
}

TEST_F(WeightsIoBadInput, NanAndNonNumbers) {
  const std::string weights_key = "\"weights\": [\n    ";
  const auto pos = good_.find(weights_key) + weights_key.size();
  const auto end = good_.find(',', pos);
  std::string with_null = good_;
  with_null.replace(pos, end - pos, "null");  // how JSON writers emit NaN
  expect_load_error(write("null.json", with_null), "'weights'[0] is not a finite number");
  std::string with_nan = good_;
  with_nan.replace(pos, end - pos, "NaN");  // not JSON at all
  expect_load_error(write("nan.json", with_nan), "not valid JSON");
  std::string with_string = good_;
  with_string.replace(pos, end - pos, "\"NaN\"");
  expect_load_error(write("str.json", with_string), "'weights'[0] is not a finite number");
}

TEST_F(WeightsIoBadInput, WrongFormatVersionOrMissingKeys) {
  expect_load_error(write("fmt.json", replace(good_, "footfall.weights", "footfall.plan")),
                    "format is 'footfall.plan'");
  expect_load_error(write("ver.json", replace(good_, "\"version\": 1", "\"version\": 7")),
                    "version 7 is not supported");
  // (A misspelt key is an unknown key: tests/lib/json_keys_test.cpp.)
  expect_load_error(write("key.json", replace(good_, "\"com_rule\": \"fixed\",", "")),
                    "key 'com_rule' is missing");
  expect_load_error(
      write("rule.json", replace(good_, "\"com_rule\": \"fixed\"", "\"com_rule\": \"hover\"")),
      "unknown COM rule 'hover'");
  expect_load_error(
      write("scale.json", replace(good_, "\"scale\": [\n      1.0", "\"scale\": [\n      0.0")),
      "scale is not positive");
}

TEST(WeightsIo, WritingToAMissingDirectoryFailsCleanly) {
  const TempDir dir;
  EXPECT_THROW(save_weights(dir.file("no/such/dir/w.json"), trained_file()), Error);
}

}  // namespace
}  // namespace footfall
