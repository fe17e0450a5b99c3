#include "terrain_walks_table.hpp"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "footfall/io/atomic_file.hpp"

namespace footfall::cli {

namespace {

using experiments::TerrainWalkCase;

std::string cell(const std::vector<const WalkResult*>& walks) {
  int pass = 0, falls = 0, goals = 0;
  std::vector<int> steps, fall_steps;
  for (const WalkResult* w : walks) {
    pass += experiments::passes_terrain_walk(*w) ? 1 : 0;
    falls += w->end == WalkEnd::kFall ? 1 : 0;
    if (w->end == WalkEnd::kFall) fall_steps.push_back(w->steps);
    goals += w->end == WalkEnd::kGoal ? 1 : 0;
    steps.push_back(w->steps);
  }
  std::sort(steps.begin(), steps.end());
  std::string fell;
  for (int f : fall_steps) fell += (fell.empty() ? " after " : ", ") + std::to_string(f);
  char buf[160];
  std::snprintf(buf, sizeof buf, "%d/%zu (goal %d, median %d; falls %d%s)", pass, walks.size(),
                goals, steps[steps.size() / 2], falls, fell.c_str());
  return buf;
}

nlohmann::json walk_json(const WalkResult& w) {
  return {{"steps", w.steps},
          {"end", std::string(to_string(w.end))},
          {"progress", w.progress_m},
          {"min_margin", w.min_margin_m},
          {"mean_margin", w.mean_margin_m}};
}

}  // namespace

void print_terrain_walks_table(const std::vector<TerrainWalkCase>& cases,
                               const experiments::TerrainWalkOptions& o, double seconds) {
  std::printf(
      "Walking on generated terrain: passes = the goal or >= %d steps before any fall or Stuck;\n"
      "falls counts every walk that fell, at any step (their steps before the fall)\n",
      experiments::kTerrainWalkMinSteps);
  std::printf(
      "(small robot, incentre rule, %d-step walks; learned = %s, alpha %g, %d trajectories)\n\n",
      o.step_cap, std::string(to_string(o.train.features)).c_str(), o.train.alpha,
      o.train.trajectories);
  std::printf(
      "| kind | difficulty | learned | zero (W = 0) | hand-tuned |\n|---|---|---|---|---|\n");
  // The seeds of one kind and difficulty are adjacent: one row each.
  for (std::size_t first = 0; first < cases.size(); first += static_cast<std::size_t>(o.seeds)) {
    std::vector<const WalkResult*> learned, zero, hand;
    for (std::size_t i = first; i < first + static_cast<std::size_t>(o.seeds); ++i) {
      learned.push_back(&cases[i].learned);
      zero.push_back(&cases[i].zero);
      hand.push_back(&cases[i].hand);
    }
    std::printf("| %s | %.1f | %s | %s | %s |\n", std::string(to_string(cases[first].kind)).c_str(),
                cases[first].difficulty, cell(learned).c_str(), cell(zero).c_str(),
                cell(hand).c_str());
  }
  std::printf("\n(%zu cases in %.1f s on %d threads)\n", cases.size(), seconds, o.threads);
}

void write_terrain_walks_json(const std::string& path, const std::vector<TerrainWalkCase>& cases,
                              const experiments::TerrainWalkOptions& o) {
  nlohmann::json rows = nlohmann::json::array();
  for (const TerrainWalkCase& c : cases)
    rows.push_back({{"kind", std::string(to_string(c.kind))},
                    {"difficulty", c.difficulty},
                    {"seed", c.seed},
                    {"diverged", c.diverged},
                    {"learned", walk_json(c.learned)},
                    {"zero", walk_json(c.zero)},
                    {"hand", walk_json(c.hand)}});
  const nlohmann::json doc = {{"format", "footfall.terrain_walks"},
                              {"version", 1},
                              {"min_steps", experiments::kTerrainWalkMinSteps},
                              {"step_cap", o.step_cap},
                              {"trajectories", o.train.trajectories},
                              {"features", std::string(to_string(o.train.features))},
                              {"alpha", o.train.alpha},
                              {"runs", rows}};
  io::write_file_atomic(path, doc.dump(2) + "\n");
}

}  // namespace footfall::cli
