// Links the installed footfall package and plans: generates stairs, samples
// them into footholds, learns briefly on them, then plans to a goal with the
// hand-tuned scorer. Exit 0 when the plan succeeds.
#include <cstdio>
#include <memory>

#include "footfall/learning/trainer.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/planners/ompl_info.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"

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
  std::printf("%s; %zu training episodes; plan: %s, %d steps (%s)\n",
              planners::ompl_version().c_str(), trained.episode_steps.size(),
              std::string(planners::to_string(plan.status)).c_str(), plan.steps,
              plan.message.c_str());
  return plan.status == planners::PlanStatus::kSuccess ? 0 : 1;
}
