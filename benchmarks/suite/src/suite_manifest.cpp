// Reading a suite manifest ("footfall.suite" v1): its settings, scorers and
// comparison here, its terrains in suite_terrains.cpp.

#include <array>
#include <filesystem>
#include <limits>
#include <set>
#include <string_view>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/robot_model.hpp"
#include "suite_terrains.hpp"

namespace footfall::bench {

namespace manifest {

namespace {

using std::string_view_literals::operator""sv;

// The keys of a suite's top level, of its budget and of a scorer: what the
// readers below read. Any other key is refused, naming the nearest of these.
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

ScorerKind scorer_kind(const Where& where, const std::string& name, const std::string& field) {
  try {
    return scorer_kind_from_string(name);
  } catch (const Error& e) {
    where.fail(field, e.what());
  }
}

/// A scorer: its name alone, or {name, type, weights, search}.
ScorerSpec scorer_spec(const Where& where, const json& j, const std::string& field,
                       const std::string& base_dir) {
  ScorerSpec spec;
  std::string type;
  if (j.is_string()) {
    spec.label = type = j.get<std::string>();
  } else {
    known_keys(where, j, kScorerKeys, field);
    spec.label = string(where, member(where, j, field, "name"), field + ".name");
    type = j.contains("type") ? string(where, j.at("type"), field + ".type") : spec.label;
    if (j.contains("weights"))
      spec.weights_path = resolve(base_dir, string(where, j.at("weights"), field + ".weights"));
    if (j.contains("search")) spec.search = search_kind(where, j.at("search"), field + ".search");
  }
  check_name(where, field + ".name", spec.label);
  spec.kind = scorer_kind(where, type, field + ".type");
  const bool learned = spec.kind == ScorerKind::kLearned;
  if (learned && spec.weights_path.empty()) where.fail(field, "a learned scorer needs 'weights'");
  if (!learned && !spec.weights_path.empty())
    where.fail(field + ".weights", "only a learned scorer takes weights");
  return spec;
}

void check_format(const Where& where, const json& j) {
  if (!j.is_object()) where.fail("top level", "must be an object");
  if (!j.contains("format") || j.at("format") != "footfall.suite")
    where.fail("format", "must be \"footfall.suite\"");
  if (!j.contains("version") || j.at("version") != 1) where.fail("version", "must be 1");
  known_keys(where, j, kSuiteKeys, "");
}

/// The name, description, robot, grid, goal tolerance, lookahead, search and
/// body-path planner; returns the suite's robot.
std::string read_settings(const Where& where, const json& j, Suite& suite) {
  suite.name = string(where, member(where, j, "top level", "name"), "name");
  check_name(where, "name", suite.name);
  if (j.contains("description"))
    suite.description = string(where, j.at("description"), "description");
  const std::string robot =
      j.contains("robot") ? string(where, j.at("robot"), "robot") : std::string("small");
  if (j.contains("grid")) suite.grid = string(where, j.at("grid"), "grid");
  try {
    (void)robot_preset(robot);
    (void)action_grid_preset(suite.grid, 0.02);
  } catch (const Error& e) {
    where.fail("robot/grid", e.what());
  }
  if (j.contains("goal_tolerance"))
    suite.goal_tolerance_m = number(where, j.at("goal_tolerance"), "goal_tolerance", 1e-3, 100.0);
  if (j.contains("lookahead_steps"))
    suite.lookahead_steps = static_cast<int>(integer(
        where, j.at("lookahead_steps"), "lookahead_steps", 0, planners::kMaxLookaheadSteps));
  if (j.contains("search")) suite.search = search_kind(where, j.at("search"), "search");
  if (j.contains("body_path_planner")) {
    try {
      suite.body_path_planner = planners::body_path_planner_from_string(
          string(where, j.at("body_path_planner"), "body_path_planner"));
    } catch (const Error& e) {
      where.fail("body_path_planner", e.what());
    }
  }
  return robot;
}

void read_budget(const Where& where, const json& budget, Suite& suite) {
  if (!budget.is_object()) where.fail("budget", "must be an object");
  known_keys(where, budget, kBudgetKeys, "budget");
  for (const auto& [key, value] : budget.items()) {
    if (key == "max_steps")
      suite.max_steps = static_cast<int>(integer(where, value, "budget.max_steps", 1, 10'000'000));
    else if (key == "max_time_s")
      suite.max_time_s = number(where, value, "budget.max_time_s", 1e-3, 1e6);
    else if (key == "max_steps_without_progress")
      suite.max_steps_without_progress = static_cast<int>(
          integer(where, value, "budget.max_steps_without_progress", 0, 10'000'000));
  }
}

void read_com_rules(const Where& where, const json& rules, Suite& suite) {
  if (!rules.is_array() || rules.empty())
    where.fail("com_rules", "must be a non-empty array of names");
  suite.com_rules.clear();
  for (std::size_t i = 0; i < rules.size(); ++i) {
    const std::string field = "com_rules[" + std::to_string(i) + "]";
    try {
      suite.com_rules.push_back(com_rule_from_string(string(where, rules[i], field)));
    } catch (const Error& e) {
      where.fail(field, e.what());
    }
  }
}

void read_seeds(const Where& where, const json& seeds, Suite& suite) {
  if (!seeds.is_array() || seeds.empty())
    where.fail("seeds", "must be a non-empty array of integers");
  suite.seeds.clear();
  for (std::size_t i = 0; i < seeds.size(); ++i)
    suite.seeds.push_back(seed(where, seeds[i], "seeds[" + std::to_string(i) + "]"));
}

/// Reads the scorers; returns their labels.
std::set<std::string> read_scorers(const Where& where, const json& scorers,
                                   const std::string& base_dir, Suite& suite) {
  if (!scorers.is_array() || scorers.empty()) where.fail("scorers", "must be a non-empty array");
  std::set<std::string> labels;
  for (std::size_t i = 0; i < scorers.size(); ++i) {
    const std::string field = "scorers[" + std::to_string(i) + "]";
    suite.scorers.push_back(scorer_spec(where, scorers[i], field, base_dir));
    if (!labels.insert(suite.scorers.back().label).second)
      where.fail(field, "the name '" + suite.scorers.back().label + "' is used twice");
  }
  return labels;
}

void read_compare(const Where& where, const json& compare, const std::set<std::string>& labels,
                  Suite& suite) {
  if (!compare.is_array() || compare.size() != 2 || !compare[0].is_string() ||
      !compare[1].is_string())
    where.fail("compare", "must be two scorer names");
  const std::string a = compare[0], b = compare[1];
  if (!labels.count(a) || !labels.count(b) || a == b)
    where.fail("compare", "must name two different scorers of the suite");
  suite.compare = std::make_pair(a, b);
}

}  // namespace

}  // namespace manifest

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
  Suite s =
      parse_suite(text, std::filesystem::path(path).parent_path().string(), "suite '" + path + "'");
  s.path = path;
  return s;
}

Suite parse_suite(const std::string& text, const std::string& base_dir, const std::string& what) {
  using namespace manifest;
  const Where where{what};
  const json j = parse_json(text, what);
  check_format(where, j);
  Suite suite;
  suite.text = text;
  const std::string robot = read_settings(where, j, suite);
  if (j.contains("budget")) read_budget(where, j.at("budget"), suite);
  if (j.contains("com_rules")) read_com_rules(where, j.at("com_rules"), suite);
  if (j.contains("seeds")) read_seeds(where, j.at("seeds"), suite);
  const std::set<std::string> labels =
      read_scorers(where, member(where, j, "top level", "scorers"), base_dir, suite);
  if (j.contains("compare")) read_compare(where, j.at("compare"), labels, suite);
  read_terrains(where, member(where, j, "top level", "terrains"), base_dir, robot, suite);
  return suite;
}

}  // namespace footfall::bench
