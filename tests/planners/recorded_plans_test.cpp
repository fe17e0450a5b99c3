// Issue 15's promise: the greedy and lookahead step loops plan as they did
// before the footstep search came. Every footstep, leg and COM position of a
// few plans must equal the recorded one bit for bit. Re-recording is
// deliberate: FOOTFALL_RECORD_PLANS=FILE writes the fixture to FILE instead
// of comparing (docs/planning.md).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "footfall/learning/scorer.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/model/foothold_presets.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"
#include "test_support.hpp"

namespace footfall::planners {
namespace {

using terrain::TerrainKind;

constexpr const char* kFixture = FOOTFALL_TEST_DATA_DIR "/recorded_plans.json";
constexpr const char* kFormat = "footfall.recorded_plans";

/// One recorded request: a generated terrain (or a shipped map), a robot, a
/// scorer and a step loop, from the terrain's start pad toward its end pad.
struct Case {
  const char* robot;
  TerrainKind kind;
  double difficulty;
  const char* scorer;  ///< "hand-simple" or "learned" (data/weights/navigation.json)
  FootstepSearchKind search;
  double goal_y{0.0};
  const char* shipped{nullptr};  ///< a map under data/terrains/ instead of a generated one
  /// GeneratorOptions::step_height_m as a fraction of the robot's max_step_height_m; 0: none.
  double rise_x_max_step{0.0};
};

// Which of these the crouch (c3eba89) changed, and why: docs/planning.md.
const std::vector<Case> kCases{
    {"small", TerrainKind::kFlat, 0.3, "hand-simple", FootstepSearchKind::kGreedy, 0.5},
    {"small", TerrainKind::kRough, 0.5, "learned", FootstepSearchKind::kLookahead},
    {"small", TerrainKind::kStairsUp, 0.6, "hand-simple", FootstepSearchKind::kLookahead},
    {"small", TerrainKind::kStairsUp, 0.6, "learned", FootstepSearchKind::kGreedy},
    {"small", TerrainKind::kSteppingStones, 0.3, "learned", FootstepSearchKind::kLookahead},
    {"small", TerrainKind::kSteppingStones, 0.3, "hand-simple", FootstepSearchKind::kGreedy},
    {"small", TerrainKind::kGaps, 0.5, "hand-simple", FootstepSearchKind::kGreedy},
    {"small", TerrainKind::kRisers, 1.0, "hand-simple", FootstepSearchKind::kLookahead, 0.0,
     nullptr, 0.9},
    {"small", TerrainKind::kBlocks, 0.6, "hand-simple", FootstepSearchKind::kLookahead, 0.0,
     "terrains/generated/blocks_d06.bt"},
    {"medium", TerrainKind::kFlat, 0.3, "learned", FootstepSearchKind::kGreedy},
    {"medium", TerrainKind::kRough, 0.5, "hand-simple", FootstepSearchKind::kLookahead},
    {"medium", TerrainKind::kStairsUp, 0.4, "learned", FootstepSearchKind::kLookahead},
    {"medium", TerrainKind::kStairsDown, 0.6, "learned", FootstepSearchKind::kLookahead},
    {"medium", TerrainKind::kPlatforms, 0.5, "hand-simple", FootstepSearchKind::kLookahead, 0.0,
     nullptr, 0.9},
    {"medium", TerrainKind::kBlocks, 1.0, "hand-simple", FootstepSearchKind::kGreedy},
};

std::string name_of(const Case& c) {
  std::ostringstream s;
  s << c.robot << '/';
  if (c.shipped != nullptr) {
    s << c.shipped;
  } else {
    char d[8];
    std::snprintf(d, sizeof d, "%02d", static_cast<int>(c.difficulty * 10.0 + 0.5));
    s << to_string(c.kind) << "_d" << d;
  }
  s << '/' << c.scorer << '/' << to_string(c.search);
  if (c.rise_x_max_step != 0.0) s << "/rise_x" << c.rise_x_max_step;
  if (c.goal_y != 0.0) s << "/goal_y" << c.goal_y;
  return s.str();
}

/// The small robot's terrains are the generators' defaults shortened to 4 m;
/// the medium robot's are scaled by 2 (its body is twice as long), 7 m × 3 m.
struct Layout {
  double scale, length_m, width_m, start_pad_m, start_x, goal_x;
};
Layout layout(const Case& c) {
  if (c.shipped != nullptr) return {1.0, 6.0, 2.0, 0.8, 0.4, 5.6};  // the manifest's pair
  if (std::string(c.robot) == "medium") return {2.0, 7.0, 3.0, 1.0, 0.5, 6.5};
  return {1.0, 4.0, 2.0, 0.8, 0.4, 3.6};
}

std::shared_ptr<const FootholdMap> map_of(const Case& c, const RobotModel& robot) {
  if (c.shipped != nullptr) {
    terrain::SampleOptions o;
    o.cell_m = robot.grid_cell_m;
    o.foothold = foothold_options(robot);
    return std::make_shared<FootholdMap>(
        terrain::Terrain::load_any(std::string(FOOTFALL_DATA_DIR) + "/" + c.shipped).sample(o));
  }
  const Layout l = layout(c);
  terrain::GeneratorOptions g;
  g.kind = c.kind;
  g.difficulty = c.difficulty;
  g.seed = 1;
  g.scale = l.scale;
  g.length_m = l.length_m;
  g.width_m = l.width_m;
  g.start_pad_m = l.start_pad_m;
  g.step_height_m = c.rise_x_max_step * robot.max_step_height_m;
  return std::make_shared<FootholdMap>(
      FootholdMap::from_heights(terrain::generate_heights(g), foothold_options(robot)));
}

PlanResult plan_case(const Case& c) {
  static const auto weights = std::make_shared<const WeightsFile>(
      load_weights(std::string(FOOTFALL_DATA_DIR) + "/weights/navigation.json"));
  const Layout l = layout(c);
  PlanRequest q;
  q.robot = robot_preset(c.robot);
  q.map = map_of(c, q.robot);
  q.start = {l.start_x, 0.0, 0.0};
  q.goal = {l.goal_x, c.goal_y};
  const ScorerKind kind = scorer_kind_from_string(c.scorer);
  q.scorer = make_scorer(kind, kind == ScorerKind::kLearned ? weights : nullptr, q.robot);
  q.search = c.search;
  q.max_steps = 150;
  q.max_time_s = 600.0;  // the step budget binds, never the clock (sanitized builds are slow)
  q.seed = 1;
  return FootstepPlanner().plan(q);
}

/// What the fixture holds of a plan.
struct Recorded {
  std::string status, cause;
  int steps{0}, dead_ends_avoided{0};
  std::vector<std::string> legs;           ///< per footstep
  std::vector<Eigen::Vector3d> feet, com;  ///< footstep positions, the COM track
};

Recorded recorded_of(const PlanResult& p) {
  Recorded r;
  r.status = to_string(p.status);
  r.cause = to_string(p.cause);
  r.steps = p.steps;
  r.dead_ends_avoided = p.dead_ends_avoided;
  for (const Footstep& f : p.footsteps) {
    r.legs.emplace_back(to_string(f.leg));
    r.feet.push_back(f.position_W);
  }
  r.com = p.com_track;
  return r;
}

// nlohmann::json writes the shortest decimal that reads back to the same
// double and reads with strtod: doubles round-trip exactly (checked after
// each re-record below).
nlohmann::json points_json(const std::vector<Eigen::Vector3d>& points) {
  nlohmann::json a = nlohmann::json::array();
  for (const Eigen::Vector3d& p : points) {
    a.push_back(p.x());
    a.push_back(p.y());
    a.push_back(p.z());
  }
  return a;
}

std::vector<Eigen::Vector3d> points_from(const nlohmann::json& a) {
  std::vector<Eigen::Vector3d> points;
  for (std::size_t k = 0; k + 2 < a.size(); k += 3)
    points.emplace_back(a[k].get<double>(), a[k + 1].get<double>(), a[k + 2].get<double>());
  return points;
}

/// One plan per line, so that a re-record's diff names the requests it changed.
std::string fixture_text(const std::vector<std::pair<std::string, Recorded>>& plans) {
  std::string out = "{\"format\": \"" + std::string(kFormat) +
                    "\", \"version\": 1,\n"
                    " \"note\": \"tests/planners/recorded_plans_test.cpp; re-recording: "
                    "docs/planning.md\",\n \"plans\": [\n";
  for (std::size_t k = 0; k < plans.size(); ++k) {
    const Recorded& r = plans[k].second;
    std::string legs;
    for (const std::string& leg : r.legs) {
      if (!legs.empty()) legs += ' ';
      legs += leg;
    }
    const nlohmann::json j = {{"request", plans[k].first},
                              {"status", r.status},
                              {"cause", r.cause},
                              {"steps", r.steps},
                              {"dead_ends_avoided", r.dead_ends_avoided},
                              {"legs", legs},
                              {"feet", points_json(r.feet)},
                              {"com", points_json(r.com)}};
    out += "  " + j.dump() + (k + 1 < plans.size() ? ",\n" : "\n");
  }
  return out + " ]}\n";
}

std::map<std::string, Recorded> read_fixture(const std::string& path) {
  const std::string text = testing::read_text(path);
  if (text.empty()) throw std::runtime_error("no recorded plans in " + path);
  const nlohmann::json j = nlohmann::json::parse(text);
  EXPECT_EQ(j.at("format").get<std::string>(), kFormat);
  std::map<std::string, Recorded> plans;
  for (const nlohmann::json& p : j.at("plans")) {
    Recorded r;
    r.status = p.at("status").get<std::string>();
    r.cause = p.at("cause").get<std::string>();
    r.steps = p.at("steps").get<int>();
    r.dead_ends_avoided = p.at("dead_ends_avoided").get<int>();
    std::istringstream legs(p.at("legs").get<std::string>());
    for (std::string leg; legs >> leg;) r.legs.push_back(leg);
    r.feet = points_from(p.at("feet"));
    r.com = points_from(p.at("com"));
    plans[p.at("request").get<std::string>()] = r;
  }
  return plans;
}

std::string point_text(const Eigen::Vector3d& p) {
  char s[96];
  std::snprintf(s, sizeof s, "(%.17g, %.17g, %.17g)", p.x(), p.y(), p.z());
  return s;
}

/// Empty when `now` equals `was` bit for bit; otherwise the first differing
/// footstep and COM position and any differing status, cause or counts.
std::string differences(const Recorded& was, const Recorded& now) {
  std::ostringstream out;
  const std::size_t feet = std::min(was.feet.size(), now.feet.size());
  for (std::size_t k = 0; k < feet; ++k)
    if (was.legs[k] != now.legs[k] || was.feet[k] != now.feet[k]) {
      out << "\n  footstep " << k;
      if (k < 4)
        out << " (start stance)";
      else
        out << " (step " << k - 3 << ')';
      out << ": recorded " << was.legs[k] << ' ' << point_text(was.feet[k]) << ", planned "
          << now.legs[k] << ' ' << point_text(now.feet[k]);
      break;
    }
  if (was.feet.size() != now.feet.size())
    out << "\n  footsteps: recorded " << was.feet.size() << ", planned " << now.feet.size();
  const std::size_t com = std::min(was.com.size(), now.com.size());
  for (std::size_t k = 0; k < com; ++k)
    if (was.com[k] != now.com[k]) {
      out << "\n  COM after step " << k << ": recorded " << point_text(was.com[k]) << ", planned "
          << point_text(now.com[k]);
      break;
    }
  if (was.com.size() != now.com.size())
    out << "\n  COM track: recorded " << was.com.size() << ", planned " << now.com.size();
  if (was.status != now.status || was.cause != now.cause)
    out << "\n  status: recorded " << was.status << " (" << was.cause << "), planned " << now.status
        << " (" << now.cause << ")";
  if (was.steps != now.steps)
    out << "\n  steps: recorded " << was.steps << ", planned " << now.steps;
  if (was.dead_ends_avoided != now.dead_ends_avoided)
    out << "\n  dead ends avoided: recorded " << was.dead_ends_avoided << ", planned "
        << now.dead_ends_avoided;
  return out.str();
}

TEST(RecordedPlans, GreedyAndLookaheadPlanTheRecordedFootstepsBitForBit) {
  std::vector<std::pair<std::string, Recorded>> planned;
  for (const Case& c : kCases) {
    planned.emplace_back(name_of(c), recorded_of(plan_case(c)));
  }

  if (const char* path = std::getenv("FOOTFALL_RECORD_PLANS"); path != nullptr && *path != '\0') {
    testing::write_text(path, fixture_text(planned));
    const auto back = read_fixture(path);  // the file reads back to the same bits
    ASSERT_EQ(back.size(), planned.size()) << "two requests with one name";
    for (const auto& [name, now] : planned)
      ASSERT_TRUE(differences(back.at(name), now).empty()) << name << ": does not round-trip";
    GTEST_SKIP() << "re-recorded " << planned.size() << " plans to " << path
                 << " (nothing compared)";
  }

  const auto recorded = read_fixture(kFixture);
  for (const auto& [name, now] : planned) {
    const auto it = recorded.find(name);
    if (it == recorded.end()) {
      ADD_FAILURE() << name << ": no recorded plan (re-record: docs/planning.md)";
      continue;
    }
    const std::string diff = differences(it->second, now);
    EXPECT_TRUE(diff.empty()) << name << " differs from its recorded plan:" << diff;
  }
  for (const auto& [name, plan] : recorded)
    EXPECT_TRUE(
        std::any_of(planned.begin(), planned.end(), [&](const auto& p) { return p.first == name; }))
        << name << ": recorded but no longer planned (re-record: docs/planning.md)";
}

}  // namespace
}  // namespace footfall::planners
