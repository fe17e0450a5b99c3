#include "footfall/experiments/terrain_walks.hpp"

#include "footfall/error.hpp"
#include "footfall/parallel.hpp"

namespace footfall::experiments {

namespace {

constexpr double kInset_m = 0.4;  // start and goal distance from the x edges

TerrainWalkCase run_case(TerrainWalkCase c, const TerrainWalkOptions& o) {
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
  c.diverged = r.diverged;
  c.learned = walk(model, LearnedScorer(r.value, train.gamma, train.target), walk_options);
  c.zero = walk(model, ZeroScorer(), walk_options);
  c.hand = walk(model, HandTunedScorer(config.robot), walk_options);
  return c;
}

void check_options(const TerrainWalkOptions& o) {
  FOOTFALL_CHECK(o.seeds > 0 && o.threads > 0 && o.step_cap > 0, o.seeds, o.threads, o.step_cap);
  FOOTFALL_CHECK(!o.difficulties.empty(), o.difficulties.size());
  for (const double difficulty : o.difficulties)
    FOOTFALL_CHECK(difficulty >= 0.0 && difficulty <= 1.0, difficulty);
}

}  // namespace

bool passes_terrain_walk(const WalkResult& w) {
  return w.end == WalkEnd::kGoal || w.steps >= kTerrainWalkMinSteps;
}

std::vector<TerrainWalkCase> run_terrain_walks(const TerrainWalkOptions& o,
                                               const std::function<void(int, int)>& on_case) {
  check_options(o);
  std::vector<TerrainWalkCase> cases;
  for (std::string_view name : terrain::curriculum_kind_names())
    for (const double d : o.difficulties)
      for (int k = 0; k < o.seeds; ++k)
        cases.push_back({.kind = terrain::terrain_kind_from_string(name),
                         .difficulty = d,
                         .seed = o.first_seed + static_cast<std::uint64_t>(k),
                         .diverged = false,
                         .learned = {},
                         .zero = {},
                         .hand = {}});
  parallel_for(
      cases.size(), o.threads, [&](std::size_t i) { cases[i] = run_case(cases[i], o); }, on_case);
  return cases;
}

}  // namespace footfall::experiments
