// footfall train --preset terrain-kinds: train on each generated terrain kind
// and difficulty, then walk it with the learned value and the baselines.

#include "terrain_walks.hpp"

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/learning/walker.hpp"
#include "footfall/parallel.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"
#include "progress.hpp"

namespace footfall::cli {

namespace {

constexpr double kInset_m = 0.4;  // start and goal distance from the x edges
constexpr int kMinSteps = 50;     // issue 3: walk this far (or to the goal) before any fall

struct Case {
  terrain::TerrainKind kind;
  double difficulty;
  std::uint64_t seed;
};

struct CaseResult {
  WalkResult learned, zero, hand;
  bool diverged{false};
};

/// The criterion: ≥ 50 stable steps, or the goal, before any fall
/// or Stuck. (A walk may still fall later; the table counts those too.)
bool passes(const WalkResult& w) { return w.end == WalkEnd::kGoal || w.steps >= kMinSteps; }

CaseResult run_case(const Case& c, const TerrainWalkOptions& o) {
  StepModelConfig config;
  config.grid = action_grid_preset("seed70", config.robot.grid_cell_m);
  config.com_rule = ComRule::kIncentre;
  config.terrain = generated_foothold_map(c.kind, c.difficulty, c.seed);
  const double length = terrain::GeneratorOptions{}.length_m;
  const StepModel model(config, ReferencePath({{kInset_m, 0.0}, {length - kInset_m, 0.0}}));
  TrainOptions train = o.train;
  train.step_cap = o.step_cap;
  train.seed = c.seed;
  const TrainResult r = train_td0(model, train);
  const WalkOptions walk_options{.max_steps = o.step_cap, .seed = c.seed};
  CaseResult out;
  out.diverged = r.diverged;
  out.learned = walk(model, LearnedScorer(r.value, train.gamma, train.target), walk_options);
  out.zero = walk(model, ZeroScorer(), walk_options);
  out.hand = walk(model, HandTunedScorer(config.robot), walk_options);
  return out;
}

std::string cell(const std::vector<const WalkResult*>& walks) {
  int pass = 0, falls = 0, goals = 0;
  std::vector<int> steps, fall_steps;
  for (const WalkResult* w : walks) {
    pass += passes(*w) ? 1 : 0;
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

std::shared_ptr<FootholdMap> generated_foothold_map(terrain::TerrainKind kind, double difficulty,
                                                    std::uint64_t seed) {
  terrain::GeneratorOptions g;
  g.kind = kind;
  g.difficulty = difficulty;
  g.seed = seed;
  // Through the octree and back, as a terrain file would be read.
  return std::make_shared<FootholdMap>(
      terrain::Terrain::from_heights(terrain::generate_heights(g)).sample());
}

TrainOptions terrain_training() {
  TrainOptions t;
  t.features = FeatureSet::kTerrain39;
  // terrain39 has a bias and more features than seed35: at α = 0.01 one seed
  // in three fell on the stairs, at 0.005 none did (docs/terrain.md).
  t.alpha = 0.005;
  return t;
}

int run_terrain_walks(const TerrainWalkOptions& o, bool quiet, const std::string& json_path) {
  FOOTFALL_CHECK(o.seeds > 0 && o.threads > 0 && !o.difficulties.empty(), o.seeds, o.threads);
  std::vector<Case> cases;
  for (std::string_view name : terrain::curriculum_kind_names())
    for (double d : o.difficulties)
      for (int k = 0; k < o.seeds; ++k)
        cases.push_back({terrain::terrain_kind_from_string(name), d, o.first_seed + k});
  std::vector<CaseResult> results(cases.size());
  Progress bar("terrain kinds", static_cast<int>(cases.size()), quiet);
  const auto t0 = std::chrono::steady_clock::now();
  parallel_for(
      cases.size(), o.threads, [&](std::size_t i) { results[i] = run_case(cases[i], o); },
      [&](int done, int) { bar.update(done); });
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf(
      "Walking on generated terrain: passes = the goal or >= %d steps before any fall or Stuck;\n"
      "falls counts every walk that fell, at any step (their steps before the fall)\n",
      kMinSteps);
  std::printf(
      "(small robot, incentre rule, %d-step walks; learned = %s, alpha %g, %d trajectories)\n\n",
      o.step_cap, std::string(to_string(o.train.features)).c_str(), o.train.alpha,
      o.train.trajectories);
  std::printf(
      "| kind | difficulty | learned | zero (W = 0) | hand-tuned |\n|---|---|---|---|---|\n");
  nlohmann::json rows = nlohmann::json::array();
  std::size_t i = 0;
  while (i < cases.size()) {
    std::vector<const WalkResult*> l, z, h;
    const Case& first = cases[i];
    for (int k = 0; k < o.seeds; ++k, ++i) {
      l.push_back(&results[i].learned);
      z.push_back(&results[i].zero);
      h.push_back(&results[i].hand);
      rows.push_back({{"kind", std::string(to_string(cases[i].kind))},
                      {"difficulty", cases[i].difficulty},
                      {"seed", cases[i].seed},
                      {"diverged", results[i].diverged},
                      {"learned", walk_json(results[i].learned)},
                      {"zero", walk_json(results[i].zero)},
                      {"hand", walk_json(results[i].hand)}});
    }
    std::printf("| %s | %.1f | %s | %s | %s |\n", std::string(to_string(first.kind)).c_str(),
                first.difficulty, cell(l).c_str(), cell(z).c_str(), cell(h).c_str());
  }
  std::printf("\n(%zu cases in %.1f s on %d threads)\n", cases.size(), seconds, o.threads);
  if (!json_path.empty()) {
    const nlohmann::json doc = {{"format", "footfall.terrain_walks"},
                                {"version", 1},
                                {"min_steps", kMinSteps},
                                {"step_cap", o.step_cap},
                                {"trajectories", o.train.trajectories},
                                {"features", std::string(to_string(o.train.features))},
                                {"alpha", o.train.alpha},
                                {"runs", rows}};
    io::write_file_atomic(json_path, doc.dump(2) + "\n");
  }
  return 0;
}

}  // namespace footfall::cli
