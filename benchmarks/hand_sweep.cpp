// The sweep that chose the `hand` scorer's terrain weights
// (terrain_hand_weights(), docs/learning.md):
//
//   footfall_hand_sweep data/suites/validation.json [threads]
//
// plans every run of the suite's terrains, pairs, COM rules and seeds with
// the hand-tuned cost under each weight setting below, and prints a
// Markdown table of success per kind. The planner settings (grid, budget,
// dead-end check, search) are the suite's own, so a row here is what `hand`
// would score in `footfall bench` with those weights. The suite's scorers
// are ignored. Deterministic: the same suite gives the same table.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "footfall/bench/suite.hpp"
#include "footfall/learning/scorer.hpp"
#include "footfall/model/foothold_presets.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/parallel.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"

namespace {

using namespace footfall;

struct Setting {
  std::string name;
  HandTunedWeights w;
};

/// The handful of settings, in two stages. Stage 1: no terrain term, each
/// term alone at a first guess of its scale (each about as large as the
/// margin term of a 5 cm margin), all together at half, one and two times
/// that. Stage 2 (written after stage 1's table): the terms that helped
/// alone (edge distance, reach slack, roughness), together and at twice the
/// weight, and the others added back small. The best overall is shipped;
/// of a tie, the setting with the most terrain terms (docs/learning.md says
/// why). Its row is the last one.
std::vector<Setting> settings() {
  const HandTunedWeights simple{};
  HandTunedWeights unit = simple;
  unit.slope = 1.0;        // 0.5 rad → 0.5
  unit.roughness = 20.0;   // 1 cm → 0.2
  unit.edge = 5.0;         // up to 8 cm → 0.4
  unit.edge_cap_m = 0.08;  //
  unit.step_height = 0.5;  // a full step → 0.5
  unit.reach_slack = 1.0;  // slack 0.3 → 0.3
  auto with = [&](const char* name, auto set) {
    HandTunedWeights w = simple;
    set(w);
    return Setting{name, w};
  };
  auto scaled = [&](const char* name, double k) {
    HandTunedWeights w = unit;
    w.slope *= k;
    w.roughness *= k;
    w.edge *= k;
    w.step_height *= k;
    w.reach_slack *= k;
    return Setting{name, w};
  };
  auto edge_reach = [&](HandTunedWeights& w, double k) {
    w.edge = k * unit.edge;
    w.edge_cap_m = unit.edge_cap_m;
    w.reach_slack = k * unit.reach_slack;
  };
  return {
      {"1: none (hand-simple)", simple},
      with("1: slope 1", [&](HandTunedWeights& w) { w.slope = unit.slope; }),
      with("1: roughness 20", [&](HandTunedWeights& w) { w.roughness = unit.roughness; }),
      with("1: edge 5, cap 0.08 m",
           [&](HandTunedWeights& w) {
             w.edge = unit.edge;
             w.edge_cap_m = unit.edge_cap_m;
           }),
      with("1: step height 0.5", [&](HandTunedWeights& w) { w.step_height = unit.step_height; }),
      with("1: reach slack 1", [&](HandTunedWeights& w) { w.reach_slack = unit.reach_slack; }),
      scaled("1: all x 0.5", 0.5),
      scaled("1: all x 1", 1.0),
      scaled("1: all x 2", 2.0),
      with("2: edge 5 + reach slack 1", [&](HandTunedWeights& w) { edge_reach(w, 1.0); }),
      with("2: edge 5 + reach slack 1 + roughness 20",
           [&](HandTunedWeights& w) {
             edge_reach(w, 1.0);
             w.roughness = unit.roughness;
           }),
      with("2: edge 10 + reach slack 2", [&](HandTunedWeights& w) { edge_reach(w, 2.0); }),
      with("2: edge 10 + reach slack 2 + roughness 20",
           [&](HandTunedWeights& w) {
             edge_reach(w, 2.0);
             w.roughness = unit.roughness;
           }),
      with("2: edge 5 + reach slack 1 + roughness 20 + slope 0.25 + step height 0.1",
           [&](HandTunedWeights& w) {
             edge_reach(w, 1.0);
             w.roughness = unit.roughness;
             w.slope = 0.25;
             w.step_height = 0.1;
           }),
      {"shipped (terrain_hand_weights)", terrain_hand_weights()},
  };
}

std::shared_ptr<const FootholdMap> load_map(const bench::TerrainCase& t, const RobotModel& robot) {
  terrain::SampleOptions o = t.sample;
  if (o.cell_m == 0.0) o.cell_m = robot.grid_cell_m;
  o.foothold = foothold_options(robot);
  if (t.generator)
    return std::make_shared<FootholdMap>(
        terrain::Terrain::from_heights(terrain::generate_heights(*t.generator)).sample(o));
  return std::make_shared<FootholdMap>(terrain::Terrain::load_any(t.file).sample(o));
}

int run(const std::string& suite_path, int threads) {
  const bench::Suite s = bench::load_suite(suite_path);
  std::vector<RobotModel> robots;
  std::vector<std::shared_ptr<const FootholdMap>> maps(s.terrains.size());
  for (const bench::TerrainCase& t : s.terrains) robots.push_back(robot_preset(t.robot));
  parallel_for(s.terrains.size(), threads,
               [&](std::size_t i) { maps[i] = load_map(s.terrains[i], robots[i]); });

  struct Run {
    std::size_t terrain, pair, com, seed;
  };
  std::vector<Run> runs;
  std::vector<std::string> kinds;
  for (std::size_t t = 0; t < s.terrains.size(); ++t) {
    if (std::find(kinds.begin(), kinds.end(), s.terrains[t].kind) == kinds.end())
      kinds.push_back(s.terrains[t].kind);
    for (std::size_t p = 0; p < s.terrains[t].pairs.size(); ++p)
      for (std::size_t c = 0; c < s.com_rules.size(); ++c)
        for (std::size_t e = 0; e < s.seeds.size(); ++e) runs.push_back({t, p, c, e});
  }

  std::printf("suite %s: %zu runs per setting\n\n| setting |", s.name.c_str(), runs.size());
  for (const std::string& k : kinds) std::printf(" %s |", k.c_str());
  std::printf(" **all** |\n|---|");
  for (std::size_t k = 0; k <= kinds.size(); ++k) std::printf("---|");
  std::printf("\n");

  const planners::FootstepPlanner planner;
  for (const Setting& setting : settings()) {
    std::vector<std::shared_ptr<const Scorer>> hand;
    for (const RobotModel& robot : robots)
      hand.push_back(std::make_shared<HandTunedScorer>(robot, setting.w, ScorerKind::kHand));
    std::vector<char> success(runs.size(), 0);
    parallel_for(runs.size(), threads, [&](std::size_t i) {
      const Run& r = runs[i];
      const bench::TerrainCase& t = s.terrains[r.terrain];
      planners::PlanRequest q;
      q.map = maps[r.terrain];
      q.start = t.pairs[r.pair].start;
      q.goal = t.pairs[r.pair].goal;
      q.goal_tolerance_m = s.goal_tolerance_m;
      q.robot = robots[r.terrain];
      q.scorer = hand[r.terrain];
      q.com_rule = s.com_rules[r.com];
      q.grid = s.grid;
      q.max_steps = s.max_steps;
      q.max_time_s = s.max_time_s;
      q.max_steps_without_progress = s.max_steps_without_progress;
      q.lookahead_steps = s.lookahead_steps;
      q.search = s.search;
      q.body_path.planner = s.body_path_planner;
      q.seed = s.seeds[r.seed];
      success[i] = planner.plan(q).status == planners::PlanStatus::kSuccess ? 1 : 0;
    });
    std::map<std::string, std::pair<int, int>> by_kind;  // successes, runs
    int all = 0;
    for (std::size_t i = 0; i < runs.size(); ++i) {
      auto& [ok, n] = by_kind[s.terrains[runs[i].terrain].kind];
      ok += success[i];
      ++n;
      all += success[i];
    }
    std::printf("| %s |", setting.name.c_str());
    for (const std::string& k : kinds)
      std::printf(" %.0f %% |", 100.0 * by_kind[k].first / by_kind[k].second);
    std::printf(" **%.1f %%** |\n", 100.0 * all / static_cast<double>(runs.size()));
    std::fflush(stdout);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || argc > 3) {
    std::fprintf(stderr, "usage: footfall_hand_sweep SUITE.json [THREADS]\n");
    return 2;
  }
  try {
    return run(argv[1], argc == 3 ? std::atoi(argv[2]) : 2);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "footfall_hand_sweep: %s\n", e.what());
    return 1;
  }
}
