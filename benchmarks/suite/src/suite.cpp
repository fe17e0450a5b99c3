// Suite manifests and the runner.

#include "footfall/bench/suite.hpp"
#include "footfall/model/foothold_presets.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/parallel.hpp"
#include "io/json_fields.hpp"

namespace footfall::bench {

namespace {

using nlohmann::json;
using std::string_view_literals::operator""sv;
namespace fs = std::filesystem;

// The keys each object of a suite, and of a terrain manifest, may hold: what
// the parser below reads. Any other key is refused, naming the nearest of these.
constexpr std::array kSuiteKeys{"format"sv,         "version"sv,
                                "name"sv,           "description"sv,
                                "robot"sv,          "grid"sv,
                                "goal_tolerance"sv, "lookahead_steps"sv,
                                "search"sv,         "body_path_planner"sv,
                                "budget"sv,         "com_rules"sv,
                                "seeds"sv,          "scorers"sv,
                                "compare"sv,        "terrains"sv};
constexpr std::array kBudgetKeys{"max_steps"sv, "max_time_s"sv, "max_steps_without_progress"sv};
constexpr std::array kScorerKeys{"name"sv, "type"sv, "weights"sv, "search"sv};
constexpr std::array kGenerateEntryKeys{"generate"sv, "prefix"sv,   "pairs"sv,
                                        "robot"sv,    "feasible"sv, "sample"sv};
constexpr std::array kManifestEntryKeys{"manifest"sv, "names"sv,    "kinds"sv, "pairs"sv,
                                        "robot"sv,    "feasible"sv, "sample"sv};
constexpr std::array kFileEntryKeys{"file"sv,  "name"sv,  "kind"sv,     "difficulty"sv,
                                    "pairs"sv, "robot"sv, "feasible"sv, "sample"sv};
constexpr std::array kGeneratorKeys{"kind"sv,
                                    "kinds"sv,
                                    "difficulty"sv,
                                    "difficulties"sv,
                                    "seed"sv,
                                    "length"sv,
                                    "width"sv,
                                    "cell"sv,
                                    "scale"sv,
                                    "start_pad"sv,
                                    "end_pad"sv,
                                    "step_height"sv,
                                    "step_height_x_max_step"sv,
                                    "gap"sv,
                                    "gap_x_step_reach"sv,
                                    "corridor_width"sv,
                                    "corridor_width_x_body_width"sv};
constexpr std::array kSampleKeys{"cell"sv, "clearance"sv, "max_surface_z"sv};
constexpr std::array kRandomPairsKeys{"random"sv, "seed"sv, "start_box"sv, "goal_box"sv, "yaw"sv};
constexpr std::array kPairKeys{"start"sv, "goal"sv};
constexpr std::array kManifestKeys{"format"sv, "version"sv, "note"sv, "terrains"sv};
constexpr std::array kManifestTerrainKeys{"name"sv,   "file"sv,    "kind"sv,  "difficulty"sv,
                                          "source"sv, "licence"sv, "robot"sv, "start"sv,
                                          "goal"sv,   "sample"sv};

/// Errors say which file and which field.
struct Where {
  std::string what;
  [[noreturn]] void fail(const std::string& field, const std::string& message) const {
    throw Error(what + ": " + field + ": " + message);
  }
};

/// Refuses a key of the object `j` at `field` ("" for the top level) that
/// `keys` does not hold.
void known_keys(const Where& w, const json& j, io::KeyTable keys, const std::string& field) {
  io::check_keys(j, keys, w.what, field);
}

/// Names become CSV fields and OMPL log values: keep them plain.
void check_name(const Where& w, const std::string& field, const std::string& name) {
  if (name.empty() || name.size() > 128) w.fail(field, "must be 1 to 128 characters");
  for (char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.'))
      w.fail(field, "'" + name + "' may hold only letters, digits, '_', '-' and '.'");
}

const json& member(const Where& w, const json& j, const std::string& field, const char* key) {
  if (!j.is_object() || !j.contains(key)) w.fail(field, std::string("needs '") + key + "'");
  return j.at(key);
}

double number(const Where& w, const json& j, const std::string& field, double lo, double hi) {
  if (!j.is_number()) w.fail(field, "must be a number");
  const double v = j.get<double>();
  if (!std::isfinite(v) || v < lo || v > hi)
    w.fail(field,
           "must be a finite number in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

long long integer(const Where& w, const json& j, const std::string& field, long long lo,
                  long long hi) {
  if (!j.is_number_integer() && !j.is_number_unsigned()) w.fail(field, "must be an integer");
  const long long v = j.is_number_unsigned()
                          ? static_cast<long long>(std::min<std::uint64_t>(
                                j.get<std::uint64_t>(), static_cast<std::uint64_t>(hi) + 1))
                          : j.get<long long>();
  if (v < lo || v > hi)
    w.fail(field, "must be an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  return v;
}

std::string string(const Where& w, const json& j, const std::string& field) {
  if (!j.is_string()) w.fail(field, "must be a string");
  return j.get<std::string>();
}

std::vector<double> numbers(const Where& w, const json& j, const std::string& field,
                            std::size_t count, double lo = -1e6, double hi = 1e6) {
  if (!j.is_array() || j.size() != count)
    w.fail(field, "must be an array of " + std::to_string(count) + " numbers");
  std::vector<double> v;
  for (std::size_t i = 0; i < count; ++i)
    v.push_back(number(w, j[i], field + "[" + std::to_string(i) + "]", lo, hi));
  return v;
}

std::string resolve(const std::string& base_dir, const std::string& p) {
  if (p.empty() || fs::path(p).is_absolute() || base_dir.empty()) return p;
  return (fs::path(base_dir) / p).lexically_normal().string();
}

json parse_json(const std::string& text, const std::string& what) {
  try {
    return json::parse(text);
  } catch (const json::exception& e) {
    throw Error(what + ": not valid JSON (" + e.what() + ")");
  }
}

StartGoal start_goal(const Where& w, const json& j, const std::string& field) {
  const auto s = numbers(w, member(w, j, field, "start"), field + ".start", 3);
  const auto g = numbers(w, member(w, j, field, "goal"), field + ".goal", 2);
  return {{s[0], s[1], s[2]}, {g[0], g[1]}};
}

/// A seeded rule: start uniform in a box with a yaw range, goal uniform in a box.
std::vector<StartGoal> random_pairs(const Where& w, const json& j, const std::string& field,
                                    std::size_t terrain_index) {
  known_keys(w, j, kRandomPairsKeys, field);
  const int n = static_cast<int>(integer(w, j.at("random"), field + ".random", 1, 100000));
  const std::uint64_t seed =
      j.contains("seed")
          ? static_cast<std::uint64_t>(integer(w, j.at("seed"), field + ".seed", 0, (1LL << 62)))
          : 1;
  const auto box = [&](const char* key) {
    const auto b = numbers(w, member(w, j, field, key), field + "." + key, 4);
    if (!(b[0] <= b[2] && b[1] <= b[3])) w.fail(field + "." + key, "must be [x0, y0, x1, y1]");
    return b;
  };
  const auto sb = box("start_box"), gb = box("goal_box");
  std::vector<double> yaw{0.0, 0.0};
  if (j.contains("yaw")) yaw = numbers(w, j.at("yaw"), field + ".yaw", 2, -10.0, 10.0);
  if (yaw[0] > yaw[1]) w.fail(field + ".yaw", "must be [low, high]");
  Rng rng(mix_seed(seed, terrain_index));
  std::vector<StartGoal> pairs;
  const auto in = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform01(); };
  for (int k = 0; k < n; ++k) {
    StartGoal p;
    p.start.x() = in(sb[0], sb[2]);
    p.start.y() = in(sb[1], sb[3]);
    p.start.z() = in(yaw[0], yaw[1]);
    p.goal.x() = in(gb[0], gb[2]);
    p.goal.y() = in(gb[1], gb[3]);
    pairs.push_back(p);
  }
  return pairs;
}

terrain::SampleOptions sample_options(const Where& w, const json& j, const std::string& field) {
  terrain::SampleOptions o;
  if (j.is_null()) return o;
  if (!j.is_object()) w.fail(field, "must be an object");
  known_keys(w, j, kSampleKeys, field);
  for (const auto& [key, value] : j.items()) {
    if (key == "cell")
      o.cell_m = number(w, value, field + ".cell", 1e-4, 10.0);
    else if (key == "clearance")
      o.ceiling_clearance_m = number(w, value, field + ".clearance", 1e-3, 100.0);
    else if (key == "max_surface_z")
      o.max_surface_z_m = number(w, value, field + ".max_surface_z", -1e4, 1e4);
  }
  return o;
}

/// The pairs of one terrain entry: "given" (from its manifest entry), a list,
/// or a random rule.
std::vector<StartGoal> pairs_of(const Where& w, const json& j, const std::string& field,
                                std::size_t terrain_index, const std::vector<StartGoal>& given) {
  if (j.is_string()) {
    if (j.get<std::string>() != "given") w.fail(field, "must be \"given\", a list or a rule");
    if (given.empty()) w.fail(field, "\"given\" needs a manifest entry with start and goal");
    return given;
  }
  if (j.is_array()) {
    std::vector<StartGoal> v;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string at = field + "[" + std::to_string(i) + "]";
      known_keys(w, j[i], kPairKeys, at);
      v.push_back(start_goal(w, j[i], at));
    }
    if (v.empty()) w.fail(field, "must list at least one pair");
    return v;
  }
  if (j.is_object() && j.contains("random")) return random_pairs(w, j, field, terrain_index);
  w.fail(field, "must be \"given\", a list of {start, goal} or {random: N, start_box, goal_box}");
}

planners::FootstepSearchKind search_kind(const Where& w, const json& j, const std::string& field) {
  try {
    return planners::footstep_search_from_string(string(w, j, field));
  } catch (const Error& e) {
    w.fail(field, e.what());
  }
}

ScorerKind scorer_kind(const Where& w, const std::string& name, const std::string& field) {
  try {
    return scorer_kind_from_string(name);
  } catch (const Error& e) {
    w.fail(field, e.what());
  }
}

ScorerSpec scorer_spec(const Where& w, const json& j, const std::string& field,
                       const std::string& base_dir) {
  ScorerSpec s;
  std::string type;
  if (j.is_string()) {
    s.label = type = j.get<std::string>();
  } else {
    known_keys(w, j, kScorerKeys, field);
    s.label = string(w, member(w, j, field, "name"), field + ".name");
    type = j.contains("type") ? string(w, j.at("type"), field + ".type") : s.label;
    if (j.contains("weights"))
      s.weights_path = resolve(base_dir, string(w, j.at("weights"), field + ".weights"));
    if (j.contains("search")) s.search = search_kind(w, j.at("search"), field + ".search");
  }
  check_name(w, field + ".name", s.label);
  s.kind = scorer_kind(w, type, field + ".type");
  const bool learned = s.kind == ScorerKind::kLearned;
  if (learned && s.weights_path.empty()) w.fail(field, "a learned scorer needs 'weights'");
  if (!learned && !s.weights_path.empty())
    w.fail(field + ".weights", "only a learned scorer takes weights");
  return s;
}

/// The furthest one foot moves forward in one step: the action grid's last
/// row at the robot's grid cell [m].
double step_reach_m(const std::string& grid, const RobotModel& robot) {
  const ActionGrid g = action_grid_preset(grid, robot.grid_cell_m);
  return (g.first_row + g.rows - 1) * g.cell_m;
}

/// A size of the generator in metres, given either as `key` [m] or as
/// `key_x_<unit>` (a multiple of the robot's `unit_m`); 0 when neither is there.
double size_m(const Where& w, const json& g, const std::string& field, const std::string& key,
              const std::string& unit, double unit_m, double hi_m) {
  const std::string rel = key + "_x_" + unit;
  if (g.contains(key) && g.contains(rel))
    w.fail(field + "." + rel, "give '" + key + "' or '" + rel + "', not both");
  if (g.contains(key)) return number(w, g.at(key), field + "." + key, 0.0, hi_m);
  if (g.contains(rel)) return unit_m * number(w, g.at(rel), field + "." + rel, 0.0, hi_m / unit_m);
  return 0.0;
}

/// The generator options of a `generate` entry for one kind and the entry's
/// robot; robot-relative sizes are turned into metres here.
terrain::GeneratorOptions generator_options(const Where& w, const json& g, const std::string& field,
                                            const std::string& kind, const RobotModel& robot,
                                            const std::string& grid) {
  terrain::GeneratorOptions o;
  try {
    o.kind = terrain::terrain_kind_from_string(kind);
  } catch (const Error& err) {
    w.fail(field, err.what());
  }
  if (g.contains("seed"))
    o.seed = static_cast<std::uint64_t>(integer(w, g.at("seed"), field + ".seed", 0, (1LL << 62)));
  if (g.contains("length")) o.length_m = number(w, g.at("length"), field + ".length", 0.5, 200.0);
  if (g.contains("width")) o.width_m = number(w, g.at("width"), field + ".width", 0.5, 200.0);
  if (g.contains("cell")) o.cell_m = number(w, g.at("cell"), field + ".cell", 0.002, 1.0);
  if (g.contains("scale")) o.scale = number(w, g.at("scale"), field + ".scale", 0.1, 10.0);
  if (g.contains("start_pad"))
    o.start_pad_m = number(w, g.at("start_pad"), field + ".start_pad", 0.0, 200.0);
  if (g.contains("end_pad"))
    o.end_pad_m = number(w, g.at("end_pad"), field + ".end_pad", 0.0, 200.0);
  o.step_height_m = size_m(w, g, field, "step_height", "max_step", robot.max_step_height_m, 1.0);
  o.gap_m = size_m(w, g, field, "gap", "step_reach", step_reach_m(grid, robot), 200.0);
  o.corridor_width_m =
      size_m(w, g, field, "corridor_width", "body_width", robot.body_width_m, 200.0);
  try {
    o.validate();
  } catch (const Error& err) {
    w.fail(field, err.what());
  }
  return o;
}

}  // namespace

std::size_t Suite::run_count() const {
  constexpr std::size_t kMax = std::numeric_limits<std::size_t>::max();
  std::size_t n = 0;
  for (const TerrainCase& t : terrains) n = t.pairs.size() > kMax - n ? kMax : n + t.pairs.size();
  for (const std::size_t k : {com_rules.size(), seeds.size(), scorers.size()})
    n = k != 0 && n > kMax / k ? kMax : n * k;
  return n;
}

void check_run_count(const Suite& s) {
  const std::size_t n = s.run_count();
  if (n > kMaxSuiteRuns)
    throw Error("suite " + quote_name(s.path.empty() ? s.name : s.path) + ": " +
                (n == std::numeric_limits<std::size_t>::max() ? std::string("too many")
                                                              : std::to_string(n)) +
                " runs, over the limit of " + std::to_string(kMaxSuiteRuns) + " runs");
}

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  Shard s;
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    std::size_t used = 0;
    s.index = std::stoi(text.substr(0, slash), &used);
    if (used != slash) throw std::invalid_argument("trailing");
    s.count = std::stoi(text.substr(slash + 1), &used);
    if (used != text.size() - slash - 1) throw std::invalid_argument("trailing");
  } catch (const std::exception&) {
    throw Error("shard '" + text + "': expected K/N, e.g. 1/4");
  }
  if (s.count < 1 || s.count > 100000 || s.index < 1 || s.index > s.count)
    throw Error("shard '" + text + "': needs 1 ≤ K ≤ N ≤ 100000");
  return s;
}

Suite load_suite(const std::string& path) {
  const std::string text = io::read_file(path, "suite", io::kMaxSmallInputBytes);
  Suite s = parse_suite(text, fs::path(path).parent_path().string(), "suite '" + path + "'");
  s.path = path;
  return s;
}

Suite parse_suite(const std::string& text, const std::string& base_dir, const std::string& what) {
  const Where w{what};
  const json j = parse_json(text, what);
  if (!j.is_object()) w.fail("top level", "must be an object");
  if (!j.contains("format") || j.at("format") != "footfall.suite")
    w.fail("format", "must be \"footfall.suite\"");
  if (!j.contains("version") || j.at("version") != 1) w.fail("version", "must be 1");
  known_keys(w, j, kSuiteKeys, "");
  Suite s;
  s.text = text;
  s.name = string(w, member(w, j, "top level", "name"), "name");
  check_name(w, "name", s.name);
  if (j.contains("description")) s.description = string(w, j.at("description"), "description");
  const std::string default_robot =
      j.contains("robot") ? string(w, j.at("robot"), "robot") : std::string("small");
  if (j.contains("grid")) s.grid = string(w, j.at("grid"), "grid");
  try {
    (void)robot_preset(default_robot);
    (void)action_grid_preset(s.grid, 0.02);
  } catch (const Error& e) {
    w.fail("robot/grid", e.what());
  }
  if (j.contains("goal_tolerance"))
    s.goal_tolerance_m = number(w, j.at("goal_tolerance"), "goal_tolerance", 1e-3, 100.0);
  if (j.contains("lookahead_steps"))
    s.lookahead_steps = static_cast<int>(
        integer(w, j.at("lookahead_steps"), "lookahead_steps", 0, planners::kMaxLookaheadSteps));
  if (j.contains("search")) s.search = search_kind(w, j.at("search"), "search");
  if (j.contains("body_path_planner")) {
    try {
      s.body_path_planner = planners::body_path_planner_from_string(
          string(w, j.at("body_path_planner"), "body_path_planner"));
    } catch (const Error& e) {
      w.fail("body_path_planner", e.what());
    }
  }
  if (j.contains("budget")) {
    const json& b = j.at("budget");
    if (!b.is_object()) w.fail("budget", "must be an object");
    known_keys(w, b, kBudgetKeys, "budget");
    for (const auto& [key, value] : b.items()) {
      if (key == "max_steps")
        s.max_steps = static_cast<int>(integer(w, value, "budget.max_steps", 1, 10'000'000));
      else if (key == "max_time_s")
        s.max_time_s = number(w, value, "budget.max_time_s", 1e-3, 1e6);
      else if (key == "max_steps_without_progress")
        s.max_steps_without_progress =
            static_cast<int>(integer(w, value, "budget.max_steps_without_progress", 0, 10'000'000));
    }
  }
  if (j.contains("com_rules")) {
    const json& c = j.at("com_rules");
    if (!c.is_array() || c.empty()) w.fail("com_rules", "must be a non-empty array of names");
    s.com_rules.clear();
    for (std::size_t i = 0; i < c.size(); ++i) {
      try {
        s.com_rules.push_back(
            com_rule_from_string(string(w, c[i], "com_rules[" + std::to_string(i) + "]")));
      } catch (const Error& e) {
        w.fail("com_rules[" + std::to_string(i) + "]", e.what());
      }
    }
  }
  if (j.contains("seeds")) {
    const json& c = j.at("seeds");
    if (!c.is_array() || c.empty()) w.fail("seeds", "must be a non-empty array of integers");
    s.seeds.clear();
    for (std::size_t i = 0; i < c.size(); ++i)
      s.seeds.push_back(static_cast<std::uint64_t>(
          integer(w, c[i], "seeds[" + std::to_string(i) + "]", 0, (1LL << 62))));
  }
  const json& scorers = member(w, j, "top level", "scorers");
  if (!scorers.is_array() || scorers.empty()) w.fail("scorers", "must be a non-empty array");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < scorers.size(); ++i) {
    s.scorers.push_back(scorer_spec(w, scorers[i], "scorers[" + std::to_string(i) + "]", base_dir));
    if (!labels.insert(s.scorers.back().label).second)
      w.fail("scorers[" + std::to_string(i) + "]",
             "the name '" + s.scorers.back().label + "' is used twice");
  }
  if (j.contains("compare")) {
    const json& c = j.at("compare");
    if (!c.is_array() || c.size() != 2 || !c[0].is_string() || !c[1].is_string())
      w.fail("compare", "must be two scorer names");
    const std::string a = c[0], b = c[1];
    if (!labels.count(a) || !labels.count(b) || a == b)
      w.fail("compare", "must name two different scorers of the suite");
    s.compare = std::make_pair(a, b);
  }

  const json& terrains = member(w, j, "top level", "terrains");
  if (!terrains.is_array() || terrains.empty()) w.fail("terrains", "must be a non-empty array");
  std::set<std::string> names;
  // Checks a terrain, draws its pairs (the entry's "pairs", with `given` from
  // a manifest entry) and appends it.
  const auto add = [&](TerrainCase t, const json& entry, const std::string& field,
                       const std::vector<StartGoal>& given) {
    t.pairs =
        pairs_of(w, member(w, entry, field, "pairs"), field + ".pairs", s.terrains.size(), given);
    check_name(w, field + ".name", t.name);
    check_name(w, field + ".kind", t.kind);
    if (entry.contains("feasible")) {
      if (!entry.at("feasible").is_boolean()) w.fail(field + ".feasible", "must be true or false");
      t.feasible = entry.at("feasible").get<bool>();
    }
    try {
      (void)robot_preset(t.robot);
    } catch (const Error& e) {
      w.fail(field + ".robot", e.what());
    }
    if (!names.insert(t.name).second)
      w.fail(field, "the terrain name '" + t.name + "' is used twice");
    s.terrains.push_back(std::move(t));
  };
  const auto robot_of = [&](const std::string& field, const std::string& name) {
    try {
      return robot_preset(name);
    } catch (const Error& e) {
      w.fail(field + ".robot", e.what());
    }
  };
  for (std::size_t i = 0; i < terrains.size(); ++i) {
    const std::string field = "terrains[" + std::to_string(i) + "]";
    const json& e = terrains[i];
    if (!e.is_object()) w.fail(field, "must be an object");
    const std::string robot =
        e.contains("robot") ? string(w, e.at("robot"), field + ".robot") : default_robot;
    if (e.contains("generate")) {
      // {generate: {kinds: "all" | [..] | kind: K, difficulties: [..] | difficulty: D, seed}}
      known_keys(w, e, kGenerateEntryKeys, field);
      const json& g = e.at("generate");
      known_keys(w, g, kGeneratorKeys, field + ".generate");
      std::vector<std::string> kinds;
      if (g.contains("kinds") && g.at("kinds") == "all") {
        for (auto k : terrain::curriculum_kind_names()) kinds.emplace_back(k);
      } else if (g.contains("kinds") && g.at("kinds").is_array()) {
        for (std::size_t k = 0; k < g.at("kinds").size(); ++k)
          kinds.push_back(
              string(w, g.at("kinds")[k], field + ".generate.kinds[" + std::to_string(k) + "]"));
      } else {
        kinds.push_back(
            string(w, member(w, g, field + ".generate", "kind"), field + ".generate.kind"));
      }
      std::vector<double> difficulties;
      if (g.contains("difficulties")) {
        const json& d = g.at("difficulties");
        if (!d.is_array() || d.empty())
          w.fail(field + ".generate.difficulties", "must be a non-empty array");
        for (std::size_t k = 0; k < d.size(); ++k)
          difficulties.push_back(number(
              w, d[k], field + ".generate.difficulties[" + std::to_string(k) + "]", 0.0, 1.0));
      } else {
        difficulties.push_back(number(w, member(w, g, field + ".generate", "difficulty"),
                                      field + ".generate.difficulty", 0.0, 1.0));
      }
      const terrain::SampleOptions sample =
          sample_options(w, e.value("sample", json()), field + ".sample");
      const std::string prefix =
          e.contains("prefix") ? string(w, e.at("prefix"), field + ".prefix") + "_" : "";
      for (const std::string& kind : kinds) {
        terrain::GeneratorOptions o =
            generator_options(w, g, field + ".generate", kind, robot_of(field, robot), s.grid);
        for (double d : difficulties) {
          o.difficulty = d;
          char name[64];
          std::snprintf(name, sizeof name, "%s_d%02d", kind.c_str(),
                        static_cast<int>(std::lround(d * 10)));
          TerrainCase t;
          t.name = prefix + name;
          t.kind = kind;
          t.difficulty = d;
          t.generator = o;
          t.robot = robot;
          t.sample = sample;
          add(std::move(t), e, field, {});
        }
      }
    } else if (e.contains("manifest")) {
      // Entries of a terrain manifest (data/terrains/manifest.json), by name or kind.
      const std::string mpath = resolve(base_dir, string(w, e.at("manifest"), field + ".manifest"));
      const json m =
          parse_json(io::read_file(mpath, "terrain manifest"), "terrain manifest '" + mpath + "'");
      known_keys(w, e, kManifestEntryKeys, field);
      const Where mw{"terrain manifest '" + mpath + "'"};
      if (!m.is_object() || !m.contains("terrains") || !m.at("terrains").is_array())
        mw.fail("terrains", "must be an array");
      known_keys(mw, m, kManifestKeys, "");
      std::set<std::string> wanted_names, wanted_kinds;
      if (e.contains("names"))
        for (const auto& n : e.at("names")) wanted_names.insert(string(w, n, field + ".names"));
      if (e.contains("kinds"))
        for (const auto& n : e.at("kinds")) wanted_kinds.insert(string(w, n, field + ".kinds"));
      if (wanted_names.empty() && wanted_kinds.empty())
        w.fail(field, "a manifest entry needs 'names' or 'kinds'");
      const fs::path mdir = fs::path(mpath).parent_path();
      std::set<std::string> found;
      for (std::size_t k = 0; k < m.at("terrains").size(); ++k) {
        const json& t = m.at("terrains")[k];
        const std::string mf = "terrains[" + std::to_string(k) + "]";
        known_keys(mw, t, kManifestTerrainKeys, mf);
        const std::string name = string(mw, member(mw, t, mf, "name"), mf + ".name");
        const std::string kind = string(mw, member(mw, t, mf, "kind"), mf + ".kind");
        if (!wanted_names.count(name) && !wanted_kinds.count(kind)) continue;
        found.insert(name);
        found.insert(kind);
        TerrainCase c;
        c.name = name;
        c.kind = kind;
        if (t.contains("difficulty") && t.at("difficulty").is_number())
          c.difficulty = t.at("difficulty").get<double>();
        c.file = (mdir / string(mw, member(mw, t, mf, "file"), mf + ".file"))
                     .lexically_normal()
                     .string();
        // The suite entry's robot and sampling win over the manifest's.
        c.robot = !e.contains("robot") && t.contains("robot")
                      ? string(mw, t.at("robot"), mf + ".robot")
                      : robot;
        c.sample = e.contains("sample")
                       ? sample_options(w, e.at("sample"), field + ".sample")
                       : sample_options(mw, t.value("sample", json()), mf + ".sample");
        std::vector<StartGoal> given;
        if (t.contains("start") && t.contains("goal")) given.push_back(start_goal(mw, t, mf));
        add(std::move(c), e, field, given);
      }
      for (const auto& n : wanted_names)
        if (!found.count(n)) w.fail(field + ".names", "'" + n + "' is not in " + mpath);
      for (const auto& n : wanted_kinds)
        if (!found.count(n)) w.fail(field + ".kinds", "no terrain of kind '" + n + "' in " + mpath);
    } else if (e.contains("file")) {
      known_keys(w, e, kFileEntryKeys, field);
      TerrainCase c;
      c.file = resolve(base_dir, string(w, e.at("file"), field + ".file"));
      c.name = e.contains("name") ? string(w, e.at("name"), field + ".name")
                                  : fs::path(c.file).stem().string();
      c.kind = e.contains("kind") ? string(w, e.at("kind"), field + ".kind") : "file";
      if (e.contains("difficulty"))
        c.difficulty = number(w, e.at("difficulty"), field + ".difficulty", 0.0, 1.0);
      c.robot = robot;
      c.sample = sample_options(w, e.value("sample", json()), field + ".sample");
      add(std::move(c), e, field, {});
    } else {
      w.fail(field, "needs 'generate', 'manifest' or 'file'");
    }
  }
  return s;
}

// ---- the runner ----------------------------------------------------------------

namespace {

struct Run {
  std::size_t id;
  std::size_t terrain, pair, com, seed, scorer;
};

/// The full expansion in id order: terrain, pair, COM rule, seed, scorer.
std::vector<Run> expand(const Suite& s) {
  check_run_count(s);
  std::vector<Run> runs;
  runs.reserve(s.run_count());
  std::size_t id = 0;
  for (std::size_t t = 0; t < s.terrains.size(); ++t)
    for (std::size_t p = 0; p < s.terrains[t].pairs.size(); ++p)
      for (std::size_t c = 0; c < s.com_rules.size(); ++c)
        for (std::size_t e = 0; e < s.seeds.size(); ++e)
          for (std::size_t k = 0; k < s.scorers.size(); ++k) runs.push_back({id++, t, p, c, e, k});
  return runs;
}

std::shared_ptr<const FootholdMap> load_map(const TerrainCase& t, double cell_m) {
  terrain::SampleOptions o = t.sample;
  if (o.cell_m == 0.0) o.cell_m = cell_m;
  o.foothold = foothold_options(robot_preset(t.robot));
  if (t.generator)
    return std::make_shared<FootholdMap>(
        terrain::Terrain::from_heights(terrain::generate_heights(*t.generator)).sample(o));
  return std::make_shared<FootholdMap>(terrain::Terrain::load_any(t.file).sample(o));
}

RunRow row_of(const Suite& s, const Run& r, const planners::PlanResult& p) {
  const TerrainCase& t = s.terrains[r.terrain];
  RunRow row;
  row.run_id = r.id;
  row.suite = s.name;
  row.terrain = t.name;
  row.kind = t.kind;
  row.difficulty = t.difficulty;
  row.robot = t.robot;
  row.feasible = t.feasible;
  row.pair = static_cast<int>(r.pair);
  row.start_goal = t.pairs[r.pair];
  row.scorer = s.scorers[r.scorer].label;
  row.com_rule = s.com_rules[r.com];
  row.seed = s.seeds[r.seed];
  row.status = p.status;
  row.cause = p.cause;
  row.steps = p.steps;
  row.search = s.scorers[r.scorer].search.value_or(s.search);
  row.expansions = p.expansions;
  row.distance_to_goal_m =
      p.com_track.empty() ? std::numeric_limits<double>::quiet_NaN() : p.distance_to_goal_m;
  row.body_path_m = p.path_length_m;
  for (std::size_t k = 1; k < p.com_track.size(); ++k)
    row.walked_m += (p.com_track[k] - p.com_track[k - 1]).head<2>().norm();
  if (!p.margins.empty()) {
    row.min_margin_m = *std::min_element(p.margins.begin(), p.margins.end());
    double sum = 0.0;
    for (double m : p.margins) sum += m;
    row.mean_margin_m = sum / static_cast<double>(p.margins.size());
  }
  row.time_total_s = p.timings.total_s;
  row.time_per_step_ms = p.steps > 0 ? 1e3 * p.timings.footsteps_s / p.steps : 0.0;
  return row;
}

/// Which run a picture shows; the picture's title adds the status and cause.
std::string picture_label(const RunRow& r) { return r.terrain + " " + r.scorer; }

}  // namespace

std::vector<std::size_t> pictured_runs(const Suite& s) {
  // For each kind: the hardest terrain (the last one of the highest difficulty).
  std::map<std::string, std::size_t> hardest;
  std::vector<std::string> order;
  for (std::size_t t = 0; t < s.terrains.size(); ++t) {
    const TerrainCase& c = s.terrains[t];
    auto it = hardest.find(c.kind);
    if (it == hardest.end()) {
      hardest[c.kind] = t;
      order.push_back(c.kind);
    } else if (c.difficulty >= s.terrains[it->second].difficulty) {
      it->second = t;
    }
  }
  std::vector<std::size_t> scorers;
  for (std::size_t k = 0; k < s.scorers.size(); ++k)
    if (!s.compare || s.scorers[k].label == s.compare->first ||
        s.scorers[k].label == s.compare->second)
      scorers.push_back(k);
  std::vector<std::size_t> ids;
  for (const Run& r : expand(s))
    if (r.pair == 0 && r.com == 0 && r.seed == 0 &&
        hardest.at(s.terrains[r.terrain].kind) == r.terrain &&
        std::find(scorers.begin(), scorers.end(), r.scorer) != scorers.end())
      ids.push_back(r.id);
  return ids;
}

namespace {

/// Where a resumed row differs from the run the suite gives its id, or "".
std::string identity_mismatch(const RunRow& done, const RunRow& want) {
  const auto differs = [](double a, double b, double tolerance) {
    return std::isnan(a) != std::isnan(b) || (!std::isnan(a) && std::abs(a - b) > tolerance);
  };
  const auto field = [](const std::string& name, const std::string& got, const std::string& is) {
    return name + " '" + got + "' where the suite has '" + is + "'";
  };
  if (done.suite != want.suite) return field("suite", done.suite, want.suite);
  if (done.terrain != want.terrain) return field("terrain", done.terrain, want.terrain);
  if (done.kind != want.kind) return field("kind", done.kind, want.kind);
  if (done.robot != want.robot) return field("robot", done.robot, want.robot);
  if (done.feasible != want.feasible)
    return field("feasible", done.feasible ? "1" : "0", want.feasible ? "1" : "0");
  if (done.pair != want.pair)
    return field("pair", std::to_string(done.pair), std::to_string(want.pair));
  if (done.scorer != want.scorer) return field("scorer", done.scorer, want.scorer);
  if (done.com_rule != want.com_rule)
    return field("com_rule", std::string(to_string(done.com_rule)),
                 std::string(to_string(want.com_rule)));
  if (done.seed != want.seed)
    return field("seed", std::to_string(done.seed), std::to_string(want.seed));
  if (done.search != want.search)
    return field("search", std::string(planners::to_string(done.search)),
                 std::string(planners::to_string(want.search)));
  // runs.csv keeps 2 decimals of the difficulty and 4 of the poses.
  if (differs(done.difficulty, want.difficulty, 0.006)) return "another difficulty";
  for (int k = 0; k < 3; ++k)
    if (differs(done.start_goal.start[k], want.start_goal.start[k], 1e-4))
      return "another start pose";
  for (int k = 0; k < 2; ++k)
    if (differs(done.start_goal.goal[k], want.start_goal.goal[k], 1e-4)) return "another goal";
  return "";
}

std::string picture_file(const Suite& s, const Run& r) {
  return "plan_" + s.terrains[r.terrain].kind + "_" + s.scorers[r.scorer].label + ".png";
}

}  // namespace

void check_done_rows(const Suite& s, const Shard& shard, const std::vector<RunRow>& rows) {
  if (rows.empty()) return;
  const std::vector<Run> all = expand(s);
  std::set<std::size_t> seen;
  for (const RunRow& row : rows) {
    const std::string run = "run " + std::to_string(row.run_id);
    if (row.run_id >= all.size())
      throw Error(run + " is not in suite '" + s.name + "' (" + std::to_string(all.size()) +
                  " runs)");
    if (!shard.contains(row.run_id))
      throw Error(run + " is not in shard " + std::to_string(shard.index) + "/" +
                  std::to_string(shard.count));
    const std::string why = identity_mismatch(row, row_of(s, all[row.run_id], {}));
    if (!why.empty()) throw Error(run + " is not the suite's run of that id: " + why);
    if (!seen.insert(row.run_id).second) throw Error(run + " is there twice");
  }
}

BenchResult run_suite(const Suite& s, const BenchOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<Run> all = expand(s);
  const std::vector<std::size_t> pictured = pictured_runs(s);
  const auto is_pictured = [&](std::size_t id) {
    return o.pictures && std::binary_search(pictured.begin(), pictured.end(), id);
  };
  const auto stopped = [&] { return o.stop && o.stop(); };

  // Runs already done (a resumed run) are checked against the suite and kept;
  // a pictured one without its picture is planned again.
  check_done_rows(s, o.shard, o.done);
  std::map<std::size_t, const RunRow*> done;
  std::map<std::string, const Picture*> done_pictures;
  for (const Picture& p : o.done_pictures) done_pictures[p.file] = &p;
  for (const RunRow& row : o.done) done.emplace(row.run_id, &row);
  std::vector<Run> runs;
  std::size_t kept = 0;
  for (const Run& r : all) {
    if (!o.shard.contains(r.id)) continue;
    const auto d = done.find(r.id);
    if (d != done.end() && (!is_pictured(r.id) || done_pictures.contains(picture_file(s, r)))) {
      ++kept;
      continue;
    }
    runs.push_back(r);
  }

  // One scorer per spec; the hand-tuned one depends on the robot, so it is
  // built per terrain below.
  std::vector<std::shared_ptr<const Scorer>> scorers;
  for (const ScorerSpec& spec : s.scorers)
    scorers.push_back(
        spec.kind == ScorerKind::kHand
            ? nullptr
            : make_scorer(spec.kind,
                          spec.kind == ScorerKind::kLearned
                              ? std::make_shared<const WeightsFile>(load_weights(spec.weights_path))
                              : nullptr,
                          RobotModel{}));

  // Terrains this shard still needs, read and sampled once, in parallel.
  std::vector<char> needed(s.terrains.size(), 0);
  for (const Run& r : runs) needed[r.terrain] = 1;
  std::vector<std::size_t> to_load;
  for (std::size_t t = 0; t < s.terrains.size(); ++t)
    if (needed[t]) to_load.push_back(t);
  std::vector<std::shared_ptr<const FootholdMap>> maps(s.terrains.size());
  std::vector<RobotModel> robots(s.terrains.size());
  std::vector<std::shared_ptr<const Scorer>> hand(s.terrains.size());
  parallel_for(to_load.size(), o.threads, [&](std::size_t i) {
    if (stopped()) return;
    const std::size_t t = to_load[i];
    robots[t] = robot_preset(s.terrains[t].robot);
    hand[t] = make_scorer(ScorerKind::kHand, nullptr, robots[t]);
    try {
      maps[t] = load_map(s.terrains[t], robots[t].grid_cell_m);
    } catch (const Error& e) {
      throw Error("terrain '" + s.terrains[t].name + "': " + e.what());
    }
  });

  std::vector<RunRow> rows(runs.size());
  std::vector<char> ran(runs.size(), 0);
  std::vector<std::string> pngs(runs.size());
  const planners::FootstepPlanner planner;
  // Progress counts the runs done, not those skipped after a stop.
  const int total = static_cast<int>(kept + runs.size());
  int finished = static_cast<int>(kept);
  std::mutex progress_mutex;
  parallel_for(runs.size(), o.threads, [&](std::size_t i) {
    const Run& r = runs[i];
    if (!maps[r.terrain] || stopped()) return;  // stopped: no new run starts
    const TerrainCase& t = s.terrains[r.terrain];
    planners::PlanRequest q;
    q.map = maps[r.terrain];
    q.start = t.pairs[r.pair].start;
    q.goal = t.pairs[r.pair].goal;
    q.goal_tolerance_m = s.goal_tolerance_m;
    q.robot = robots[r.terrain];
    q.scorer = scorers[r.scorer] ? scorers[r.scorer] : hand[r.terrain];
    q.com_rule = s.com_rules[r.com];
    q.grid = s.grid;
    q.max_steps = s.max_steps;
    q.max_time_s = s.max_time_s;
    q.max_steps_without_progress = s.max_steps_without_progress;
    q.lookahead_steps = s.lookahead_steps;
    q.search = s.scorers[r.scorer].search.value_or(s.search);
    q.body_path.planner = s.body_path_planner;
    q.seed = s.seeds[r.seed];
    const planners::PlanResult p = planner.plan(q);
    rows[i] = row_of(s, r, p);
    if (is_pictured(r.id)) {
      planners::PlanPictureOptions po;
      po.label = picture_label(rows[i]);
      pngs[i] = planners::draw_plan(q, p, planners::PictureFormat::kPng, po);
    }
    ran[i] = 1;
    const std::scoped_lock lock(progress_mutex);
    ++finished;
    if (o.progress) o.progress(finished, total);
  });

  // The rows in run-id order: those kept from `done` and those run now.
  BenchResult result;
  std::map<std::size_t, RunRow> by_id;
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (ran[i]) by_id[runs[i].id] = std::move(rows[i]);
  for (const auto& [id, row] : done) by_id.try_emplace(id, *row);
  result.complete = std::all_of(ran.begin(), ran.end(), [](char c) { return c != 0; });
  for (auto& [id, row] : by_id) result.rows.push_back(std::move(row));
  std::map<std::size_t, std::string> pictures_by_id;  // in run order
  for (std::size_t i = 0; i < runs.size(); ++i)
    if (!pngs[i].empty()) pictures_by_id[runs[i].id] = std::move(pngs[i]);
  for (std::size_t id : pictured)
    if (o.pictures && o.shard.contains(id) && !pictures_by_id.contains(id) && done.contains(id)) {
      const auto p = done_pictures.find(picture_file(s, all[id]));
      if (p != done_pictures.end()) pictures_by_id[id] = p->second->png;
    }
  for (auto& [id, png] : pictures_by_id)
    result.pictures.push_back({picture_file(s, all[id]), std::move(png)});
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace footfall::bench
