// Links the installed footfall package: generates a terrain, samples it into
// footholds, learns briefly on it and walks. Exit 0 when the walk is stable.
#include <cstdio>
#include <memory>

#include "footfall/learning/trainer.hpp"
#include "footfall/learning/walker.hpp"
#include "footfall/planners/ompl_info.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"

int main() {
  using namespace footfall;
  terrain::GeneratorOptions g;
  g.kind = terrain::TerrainKind::kStairsUp;
  const terrain::Terrain t = terrain::Terrain::from_heights(terrain::generate_heights(g));
  StepModelConfig config;
  config.terrain = std::make_shared<FootholdMap>(t.sample());
  const StepModel model(config, ReferencePath({{0.4, 0.0}, {5.6, 0.0}}));
  const TrainResult trained = train_td0(model, TrainOptions{.trajectories = 5, .step_cap = 50});
  const WalkResult w = walk(model, HandTunedScorer(config.robot), {.max_steps = 400});
  std::printf("%s; %zu training episodes; hand-tuned walk: %d steps, ended by %s\n",
              planners::ompl_version().c_str(), trained.episode_steps.size(), w.steps,
              std::string(to_string(w.end)).c_str());
  return w.end == WalkEnd::kGoal ? 0 : 1;
}
