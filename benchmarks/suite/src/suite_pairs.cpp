// A terrain entry's start–goal pairs: given by its manifest entry, listed, or
// drawn by a seeded rule.

#include <array>
#include <string_view>

#include "footfall/model/rng.hpp"
#include "suite_terrains.hpp"

namespace footfall::bench::manifest {

namespace {

using std::string_view_literals::operator""sv;

constexpr std::array kRandomPairsKeys{"random"sv, "seed"sv, "start_box"sv, "goal_box"sv, "yaw"sv};
constexpr std::array kPairKeys{"start"sv, "goal"sv};

/// A box [x0, y0, x1, y1] of the rule.
std::vector<double> box(const Where& where, const json& j, const std::string& field,
                        const char* key) {
  const auto corners = numbers(where, member(where, j, field, key), field + "." + key, 4);
  if (!(corners[0] <= corners[2] && corners[1] <= corners[3]))
    where.fail(field + "." + key, "must be [x0, y0, x1, y1]");
  return corners;
}

/// A seeded rule: start uniform in a box with a yaw range, goal uniform in a box.
std::vector<StartGoal> random_pairs(const Where& where, const json& j, const std::string& field,
                                    std::size_t terrain_index) {
  known_keys(where, j, kRandomPairsKeys, field);
  const int count = static_cast<int>(integer(where, j.at("random"), field + ".random", 1, 100000));
  const std::uint64_t rule_seed =
      j.contains("seed") ? seed(where, j.at("seed"), field + ".seed") : 1;
  const auto start_box = box(where, j, field, "start_box");
  const auto goal_box = box(where, j, field, "goal_box");
  std::vector<double> yaw{0.0, 0.0};
  if (j.contains("yaw")) yaw = numbers(where, j.at("yaw"), field + ".yaw", 2, -10.0, 10.0);
  if (yaw[0] > yaw[1]) where.fail(field + ".yaw", "must be [low, high]");
  Rng rng(mix_seed(rule_seed, terrain_index));
  const auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * rng.uniform01(); };
  std::vector<StartGoal> pairs;
  for (int k = 0; k < count; ++k) {
    StartGoal pair;
    pair.start.x() = uniform(start_box[0], start_box[2]);
    pair.start.y() = uniform(start_box[1], start_box[3]);
    pair.start.z() = uniform(yaw[0], yaw[1]);
    pair.goal.x() = uniform(goal_box[0], goal_box[2]);
    pair.goal.y() = uniform(goal_box[1], goal_box[3]);
    pairs.push_back(pair);
  }
  return pairs;
}

}  // namespace

std::vector<StartGoal> pairs_of(const Where& where, const json& j, const std::string& field,
                                std::size_t terrain_index, const std::vector<StartGoal>& given) {
  if (j.is_string()) {
    if (j.get<std::string>() != "given") where.fail(field, "must be \"given\", a list or a rule");
    if (given.empty()) where.fail(field, "\"given\" needs a manifest entry with start and goal");
    return given;
  }
  if (j.is_array()) {
    std::vector<StartGoal> pairs;
    for (std::size_t i = 0; i < j.size(); ++i) {
      const std::string at = field + "[" + std::to_string(i) + "]";
      known_keys(where, j[i], kPairKeys, at);
      pairs.push_back(start_goal(where, j[i], at));
    }
    if (pairs.empty()) where.fail(field, "must list at least one pair");
    return pairs;
  }
  if (j.is_object() && j.contains("random")) return random_pairs(where, j, field, terrain_index);
  where.fail(field,
             "must be \"given\", a list of {start, goal} or {random: N, start_box, goal_box}");
}

}  // namespace footfall::bench::manifest
