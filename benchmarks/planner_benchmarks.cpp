// The footstep planner: a 10 m plan on rough terrain (difficulty 0.5),
// traversability grid and OMPL body path included.
// Run: footfall_microbench --benchmark_filter=Plan --benchmark_repetitions=5

#include <benchmark/benchmark.h>

#include <memory>

#include "footfall/planners/footstep_planner.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall {
namespace {

std::shared_ptr<FootholdMap> rough_strip() {
  terrain::GeneratorOptions g;
  g.kind = terrain::TerrainKind::kRough;
  g.difficulty = 0.5;
  g.length_m = 11.0;
  g.width_m = 3.0;
  return std::make_shared<FootholdMap>(
      terrain::Terrain::from_heights(terrain::generate_heights(g)).sample());
}

void BM_Plan10mRough(benchmark::State& state) {
  planners::PlanRequest q;
  q.map = rough_strip();
  q.start = {0.5, 0.0, 0.0};
  q.goal = {10.5, 0.0};
  const planners::FootstepPlanner planner;
  planners::PlanResult r;
  double path_s = 0.0, trav_s = 0.0, steps_s = 0.0;
  for (auto _ : state) {
    r = planner.plan(q);
    path_s += r.timings.body_path_s;
    trav_s += r.timings.traversability_s;
    steps_s += r.timings.footsteps_s;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["steps"] = r.steps;
  state.counters["us_per_step"] = 1e6 * steps_s / n / std::max(1, r.steps);
  state.counters["body_path_ms"] = 1e3 * path_s / n;
  state.counters["traversability_ms"] = 1e3 * trav_s / n;
  state.SetLabel(std::string(planners::to_string(r.status)));
}
BENCHMARK(BM_Plan10mRough)->Unit(benchmark::kMillisecond);

/// The body path alone around a wall (RRT-Connect, not the straight-line shortcut).
void BM_BodyPathAroundAWall(benchmark::State& state) {
  HeightGrid g;
  g.geometry.origin_W = {0.0, -3.0};
  g.geometry.cell_m = 0.02;
  g.geometry.nx = 500;
  g.geometry.ny = 300;
  g.height_m.assign(g.geometry.cell_count(), 0.0F);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d p = g.geometry.centre_W(i, j);
      if (std::abs(p.x() - 5.0) < 0.2 && p.y() < 1.5) g.at(i, j) = 1.0F;
    }
  const FootholdMap map = FootholdMap::from_heights(g);
  const planners::TraversabilityGrid grid =
      planners::TraversabilityGrid::from_footholds(map, RobotModel{});
  const planners::BodyPathPrior prior;
  for (auto _ : state) benchmark::DoNotOptimize(prior.plan(grid, {1.0, -1.0}, {9.0, -1.0}, 1));
}
BENCHMARK(BM_BodyPathAroundAWall)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footfall
