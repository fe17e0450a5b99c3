#include "footfall/learning/weights_io.hpp"

#include <charconv>
#include <limits>

#include <nlohmann/json.hpp>

#include "../io/json_fields.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"

namespace footfall {

namespace {

using io::JsonFields;
using nlohmann::json;
using std::string_view_literals::operator""sv;

// The keys of each object of the format: what the readers below read, and
// all a file may hold. "checkpoint" is a checkpoint's own block (a checkpoint
// also loads as a weights file).
constexpr std::array kTopKeys{"format"sv,        "version"sv,  "feature_set"sv, "dimension"sv,
                              "feature_names"sv, "scaling"sv,  "weights"sv,     "robot"sv,
                              "grid"sv,          "com_rule"sv, "training"sv,    "transitions"sv,
                              "diverged"sv,      "reward"sv,   "checkpoint"sv};
constexpr std::array kScalingKeys{"mode"sv, "centre"sv, "scale"sv};
constexpr std::array kRobotKeys{
    "name"sv,           "body_length_m"sv,    "body_width_m"sv,      "thigh_length_m"sv,
    "shank_length_m"sv, "nominal_height_m"sv, "max_step_height_m"sv, "grid_cell_m"sv,
    "limits_rad"sv};
constexpr std::array kLimitKeys{"abduction"sv, "flexion"sv, "knee"sv};
constexpr std::array kGridKeys{"columns"sv, "rows"sv, "first_row"sv, "cell_m"sv};
constexpr std::array kTrainingKeys{"alpha"sv,        "gamma"sv,           "epsilon"sv,
                                   "trajectories"sv, "max_transitions"sv, "step_cap"sv,
                                   "seed"sv,         "update"sv,          "target"sv};
constexpr std::array kRewardKeys{"fall"sv, "stuck"sv, "fall_epsilon_m"sv, "progress_per_m"sv,
                                 "step_cost"sv};
constexpr std::array kCheckpointKeys{"episodes_done"sv, "episode_steps"sv, "rng_state"sv, "run"sv};
constexpr std::array kRunKeys{"preset"sv, "terrain"sv, "start"sv, "goal"sv};
constexpr std::array kRunTerrainKeys{"file"sv, "hash"sv, "cell_m"sv, "clearance_m"sv,
                                     "max_surface_z_m"sv};

json robot_to_json(const RobotModel& r) {
  const JointLimits& l = r.limits;
  return {{"name", r.name},
          {"body_length_m", r.body_length_m},
          {"body_width_m", r.body_width_m},
          {"thigh_length_m", r.thigh_length_m},
          {"shank_length_m", r.shank_length_m},
          {"nominal_height_m", r.nominal_height_m},
          {"max_step_height_m", r.max_step_height_m},
          {"grid_cell_m", r.grid_cell_m},
          {"limits_rad",
           {{"abduction", {l.abduction_min_rad, l.abduction_max_rad}},
            {"flexion", {l.flexion_min_rad, l.flexion_max_rad}},
            {"knee", {l.knee_min_rad, l.knee_max_rad}}}}};
}

RobotModel robot_from_json(const JsonFields& f) {
  RobotModel r;
  r.name = f.string("name");
  r.body_length_m = f.number("body_length_m");
  r.body_width_m = f.number("body_width_m");
  r.thigh_length_m = f.number("thigh_length_m");
  r.shank_length_m = f.number("shank_length_m");
  r.nominal_height_m = f.number("nominal_height_m");
  r.max_step_height_m = f.number("max_step_height_m");
  r.grid_cell_m = f.number("grid_cell_m");
  const JsonFields lim = f.object("limits_rad", kLimitKeys);
  const Eigen::VectorXd ab = lim.vector("abduction", 2);
  const Eigen::VectorXd fl = lim.vector("flexion", 2);
  const Eigen::VectorXd kn = lim.vector("knee", 2);
  r.limits = {ab[0], ab[1], fl[0], fl[1], kn[0], kn[1]};
  try {
    r.validate();
  } catch (const Error& e) {
    f.fail(e.what());
  }
  return r;
}

json training_to_json(const TrainOptions& t) {
  return {{"alpha", t.alpha},
          {"gamma", t.gamma},
          {"epsilon", t.epsilon},
          {"trajectories", t.trajectories},
          {"max_transitions", t.max_transitions},
          {"step_cap", t.step_cap},
          {"seed", t.seed},
          {"update", std::string(to_string(t.update))},
          {"target", std::string(to_string(t.target))}};
}

template <typename F>
auto named(const JsonFields& f, const char* key, F&& from_string) {
  try {
    return from_string(f.string(key));
  } catch (const Error& e) {
    f.fail(e.what());
  }
}

TrainOptions training_from_json(const JsonFields& f, FeatureSet set, Scaling scaling) {
  TrainOptions t;
  t.alpha = f.number("alpha");
  t.gamma = f.number("gamma");
  t.epsilon = f.number("epsilon");
  t.trajectories = f.int_in("trajectories", 0, std::numeric_limits<int>::max());
  t.max_transitions = f.integer("max_transitions");
  t.step_cap = f.int_in("step_cap", 0, std::numeric_limits<int>::max());
  const auto& seed = f.at("seed");
  if (!seed.is_number_unsigned()) f.fail("'seed' is not a non-negative whole number");
  t.seed = seed.get<std::uint64_t>();
  t.update = named(f, "update", update_rule_from_string);
  t.target = named(f, "target", policy_target_from_string);
  t.features = set;
  t.scaling = scaling;
  return t;
}

json run_to_json(const RunInputs& r) {
  json terrain = nullptr;
  if (r.terrain) {
    terrain = {{"file", r.terrain->file},
               {"hash", r.terrain->hash},
               {"cell_m", r.terrain->cell_m},
               {"clearance_m", r.terrain->clearance_m}};
    if (r.terrain->max_surface_z_m) terrain["max_surface_z_m"] = *r.terrain->max_surface_z_m;
  }
  return {{"preset", r.preset},
          {"terrain", terrain},
          {"start", {r.start_W.x(), r.start_W.y()}},
          {"goal", {r.goal_W.x(), r.goal_W.y()}}};
}

RunInputs run_from_json(const JsonFields& f) {
  RunInputs r;
  r.preset = f.string("preset");
  const Eigen::VectorXd start = f.vector("start", 2), goal = f.vector("goal", 2);
  r.start_W = start;
  r.goal_W = goal;
  if (f.at("terrain").is_null()) return r;
  const JsonFields t = f.object("terrain", kRunTerrainKeys);
  RunTerrain terrain{t.string("file"), t.string("hash"), t.number("cell_m"),
                     t.number("clearance_m"), std::nullopt};
  if (t.has("max_surface_z_m")) terrain.max_surface_z_m = t.number("max_surface_z_m");
  r.terrain = std::move(terrain);
  return r;
}

}  // namespace

std::string weights_to_json(const WeightsFile& w) {
  const ValueFunction& v = w.value;
  const FeatureSet set = v.feature_set();
  json names = json::array();
  for (int i = 0; i < feature_dimension(set); ++i) names.push_back(feature_name(set, i));
  const json j = {{"format", std::string(kWeightsFormat)},
                  {"version", kWeightsVersion},
                  {"feature_set", std::string(to_string(set))},
                  {"dimension", feature_dimension(set)},
                  {"feature_names", names},
                  {"scaling",
                   {{"mode", std::string(to_string(v.scaling().mode))},
                    {"centre", io::to_json_array(v.scaling().centre)},
                    {"scale", io::to_json_array(v.scaling().scale)}}},
                  {"weights", io::to_json_array(v.weights())},
                  {"robot", robot_to_json(w.robot)},
                  {"grid",
                   {{"columns", w.grid.columns},
                    {"rows", w.grid.rows},
                    {"first_row", w.grid.first_row},
                    {"cell_m", w.grid.cell_m}}},
                  {"com_rule", std::string(to_string(w.com_rule))},
                  {"training", training_to_json(w.training)},
                  {"transitions", w.transitions},
                  {"diverged", w.diverged},
                  {"reward",
                   {{"fall", w.reward.fall_reward},
                    {"stuck", w.reward.stuck_reward},
                    {"fall_epsilon_m", w.reward.fall_epsilon_m},
                    {"progress_per_m", w.reward.progress_per_m},
                    {"step_cost", w.reward.step_cost}}}};
  return j.dump(2) + "\n";
}

WeightsFile weights_from_json(const std::string& text, const std::string& source) {
  const json j = io::parse_json(text, source);
  {
    // Another kind of file is named as such before its keys are looked at.
    const JsonFields head(j, source);
    if (head.string("format") != kWeightsFormat)
      head.fail("format is '" + head.string("format") + "', expected '" +
                std::string(kWeightsFormat) + "'");
    if (head.integer("version") != kWeightsVersion)
      head.fail("version " + std::to_string(head.integer("version")) +
                " is not supported (expected " + std::to_string(kWeightsVersion) + ")");
  }
  const JsonFields f(j, source, kTopKeys, source);
  const FeatureSet set = named(f, "feature_set", feature_set_from_string);
  const int n = feature_dimension(set);
  if (f.integer("dimension") != n)
    f.fail("dimension " + std::to_string(f.integer("dimension")) + " does not match feature set " +
           std::string(to_string(set)) + " (" + std::to_string(n) + ")");
  const JsonFields sc = f.object("scaling", kScalingKeys);
  FeatureScaling scaling{named(sc, "mode", scaling_from_string), sc.vector("centre", n),
                         sc.vector("scale", n)};
  if ((scaling.scale.array() <= 0.0).any()) sc.fail("a scale is not positive");
  const Eigen::VectorXd weights = f.vector("weights", n);
  const Scaling mode = scaling.mode;
  WeightsFile w{ValueFunction(set, std::move(scaling), weights)};
  w.robot = robot_from_json(f.object("robot", kRobotKeys));
  const JsonFields g = f.object("grid", kGridKeys);
  constexpr int kBig = std::numeric_limits<int>::max();
  w.grid = ActionGrid{g.int_in("columns", -kBig, kBig), g.int_in("rows", -kBig, kBig),
                      g.int_in("first_row", -kBig, kBig), g.number("cell_m")};
  try {
    w.grid.validate();
  } catch (const Error& e) {
    g.fail(e.what());
  }
  w.com_rule = named(f, "com_rule", com_rule_from_string);
  w.training = training_from_json(f.object("training", kTrainingKeys), set, mode);
  w.transitions = f.integer("transitions");
  w.diverged = f.boolean("diverged");
  if (f.has("reward")) {
    const JsonFields r = f.object("reward", kRewardKeys);
    w.reward.fall_reward = r.number("fall");
    w.reward.stuck_reward = r.number("stuck");
    w.reward.fall_epsilon_m = r.number("fall_epsilon_m");
    w.reward.progress_per_m = r.number("progress_per_m");
    w.reward.step_cost = r.number("step_cost");
    if (w.reward.fall_epsilon_m < 0.0 || w.reward.step_cost < 0.0)
      r.fail("fall_epsilon_m and step_cost must be ≥ 0");
  }
  return w;
}

LearnedScorer learned_scorer(const WeightsFile& w) {
  return LearnedScorer(w.value, w.training.gamma, w.training.target, w.reward.fall_reward);
}

void save_weights(const std::string& path, const WeightsFile& w) {
  io::write_file_atomic(path, weights_to_json(w));
}

WeightsFile load_weights(const std::string& path) {
  const std::string text = io::read_file(path, "weights file", io::kMaxSmallInputBytes);
  return weights_from_json(text, "weights file " + quote_name(path));
}

void save_checkpoint(const std::string& path, const Checkpoint& c) {
  json j = json::parse(weights_to_json(c.weights));
  json rng = json::array();
  for (std::uint64_t s : c.rng_state) rng.push_back(std::to_string(s));  // exact, as text
  j["checkpoint"] = {{"episodes_done", c.episodes_done},
                     {"episode_steps", c.episode_steps},
                     {"rng_state", rng},
                     {"run", run_to_json(c.run)}};
  io::write_file_atomic(path, j.dump(2) + "\n");
}

Checkpoint load_checkpoint(const std::string& path) {
  const std::string source = "checkpoint " + quote_name(path);
  const std::string text = io::read_file(path, "checkpoint", io::kMaxSmallInputBytes);
  const json j = io::parse_json(text, source);
  Checkpoint c{weights_from_json(text, source), 0, {}, {}, {}};
  const JsonFields f(j, source, kTopKeys, source);
  const JsonFields k = f.object("checkpoint", kCheckpointKeys);
  c.episodes_done = k.int_in("episodes_done", 0, c.weights.training.trajectories);
  const Eigen::VectorXd steps = k.vector("episode_steps", c.episodes_done);
  for (Eigen::Index i = 0; i < steps.size(); ++i) {
    if (!(steps[i] >= 0.0 && steps[i] <= std::numeric_limits<int>::max()))
      k.fail("'episode_steps'[" + std::to_string(i) + "] is outside 0.." +
             std::to_string(std::numeric_limits<int>::max()));
    c.episode_steps.push_back(static_cast<int>(steps[i]));
  }
  const json& rng = k.at("rng_state");
  if (!rng.is_array() || rng.size() != 4) k.fail("'rng_state' must hold 4 numbers as text");
  for (std::size_t i = 0; i < 4; ++i) {
    if (!rng[i].is_string()) k.fail("'rng_state' must hold 4 numbers as text");
    const std::string v = rng[i].get<std::string>();
    std::uint64_t x = 0;
    const auto r = std::from_chars(v.data(), v.data() + v.size(), x);
    if (v.empty() || r.ec != std::errc() || r.ptr != v.data() + v.size())
      k.fail("'rng_state'[" + std::to_string(i) + "] " + quote_name(v) + " is not a whole number");
    c.rng_state[i] = x;
  }
  c.run = run_from_json(k.object("run", kRunKeys));
  return c;
}

}  // namespace footfall
