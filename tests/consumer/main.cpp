// Links the whole installed package through the umbrella header: generates
// stairs, samples them into footholds, learns briefly on them, then plans to
// a goal with the hand-tuned scorer. Prints one line and exits 0 when the
// plan succeeds.
#include <cstdio>
#include <memory>
#include <string>

#include "footfall/footfall.hpp"

int main() {
  using namespace footfall;
  terrain::GeneratorOptions g;
  g.kind = terrain::TerrainKind::kStairsUp;
  const terrain::Terrain t = terrain::Terrain::from_heights(terrain::generate_heights(g));
  auto map = std::make_shared<FootholdMap>(t.sample());

  StepModelConfig config;
  config.terrain = map;
  const StepModel model(config, ReferencePath({{0.4, 0.0}, {5.6, 0.0}}));
  const TrainResult trained = train_td0(model, TrainOptions{.trajectories = 5, .step_cap = 50});

  planners::PlanRequest request;
  request.map = map;
  request.start = {0.5, 0.0, 0.0};
  request.goal = {5.5, 0.0};
  const planners::PlanResult plan = planners::FootstepPlanner().plan(request);
  std::printf("footfall %s, %s; %zu training episodes; plan: %s, %d steps (%s)\n",
              version().c_str(), planners::ompl_version().c_str(), trained.episode_steps.size(),
              std::string(planners::to_string(plan.status)).c_str(), plan.steps,
              plan.message.c_str());
  return plan.ok() ? 0 : 1;
}
