// The footstep planner: a 10 m plan on rough terrain (difficulty 0.5),
// traversability grid and OMPL body path included.
// Run: footfall_microbench --benchmark_filter=Plan --benchmark_repetitions=5
// Also the body feasibility map and connectivity check on a 5 m × 3 m map:
// footfall_microbench --benchmark_filter='BodyFeas|Connectivity' --benchmark_repetitions=5
// The footstep search alone (no body path): 5 m on flat, rough and gapped
// ground, and the receding-horizon driver over 40 m of flat ground.
// Run: footfall_microbench --benchmark_filter=Search --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>
#include <string>

#include "footfall/learning/scorer.hpp"
#include "footfall/planners/body_feasibility.hpp"
#include "footfall/planners/connectivity.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/planners/footstep_search.hpp"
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
  double path_s = 0.0, trav_s = 0.0, steps_s = 0.0, expansions = 0.0;
  for (auto _ : state) {
    r = planner.plan(q);
    path_s += r.timings.body_path_s;
    trav_s += r.timings.traversability_s;
    steps_s += r.timings.footsteps_s;
    expansions += r.expansions;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["steps"] = r.steps;
  state.counters["search_ms"] = 1e3 * steps_s / n;
  state.counters["expansions"] = expansions / n;
  state.counters["expansions_per_s"] = steps_s > 0.0 ? expansions / steps_s : 0.0;
  state.counters["us_per_step"] = 1e6 * steps_s / n / std::max(1, r.steps);
  state.counters["body_path_ms"] = 1e3 * path_s / n;
  state.counters["traversability_ms"] = 1e3 * trav_s / n;
  state.SetLabel(std::string(planners::to_string(r.status)));
}
BENCHMARK(BM_Plan10mRough)->Unit(benchmark::kMillisecond);

/// A flat 10 m × 6 m map with walls across x: one (a wall from y = −3 to
/// 1.5 at x = 5), or a slalom of three alternating from either side.
const planners::TraversabilityGrid& walls_grid(int slalom) {
  static const auto make = [](bool three) {
    HeightGrid g = HeightGrid::flat({0.0, -3.0}, 500, 300, 0.02);
    for (int j = 0; j < g.geometry.ny; ++j)
      for (int i = 0; i < g.geometry.nx; ++i) {
        const Eigen::Vector2d p = g.geometry.centre_W(i, j);
        const bool one = std::abs(p.x() - 5.0) < 0.2 && p.y() < 1.5;
        const bool left = std::abs(p.x() - 3.0) < 0.2 && p.y() < 1.5;
        const bool mid = std::abs(p.x() - 5.0) < 0.2 && p.y() > -1.5;
        const bool right = std::abs(p.x() - 7.0) < 0.2 && p.y() < 1.5;
        if (three ? (left || mid || right) : one) g.at(i, j) = 1.0F;
      }
    return planners::TraversabilityGrid::from_footholds(FootholdMap::from_heights(g), RobotModel{});
  };
  static const planners::TraversabilityGrid one = make(false), three = make(true);
  return slalom != 0 ? three : one;
}

/// The body path alone (not the straight-line shortcut) with each OMPL
/// planner and optimizing budget: time, how often a path was found, and the length of the path
/// after footfall's shortcut pass, averaged over seeds 1, 2, … (one per iteration).
void BM_BodyPath(benchmark::State& state) {
  const auto planner = static_cast<planners::BodyPathPlanner>(state.range(0));
  const planners::TraversabilityGrid& grid = walls_grid(static_cast<int>(state.range(1)));
  planners::BodyPathOptions o;
  o.planner = planner;
  o.optimize_time_s = 1e-3 * static_cast<double>(state.range(2));
  const planners::BodyPathPrior prior(o);
  double length = 0.0;
  int found = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const planners::BodyPath p = prior.plan(grid, {1.0, -1.0}, {9.0, -1.0}, ++seed);
    found += p.found;
    for (std::size_t k = 1; k < p.points.size(); ++k)
      length += (p.points[k] - p.points[k - 1]).norm();
  }
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(state.iterations());
  state.counters["length_m"] = length / std::max(1, found);
  state.SetLabel(std::string(planners::to_string(planner)) +
                 (state.range(1) != 0 ? " slalom" : " wall"));
}
// Arguments: planner (rrt_connect, rrt_star, bit_star, prm_star), map (wall,
// slalom), optimize_time_s [ms] (RRT-Connect ignores it).
BENCHMARK(BM_BodyPath)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}, {50, 250}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(20);

/// The walls maps of BM_BodyPath as body feasibility maps.
const planners::BodyFeasibilityMap& walls_feasibility(int slalom) {
  static const auto make = [](bool three) {
    HeightGrid g = HeightGrid::flat({0.0, -3.0}, 500, 300, 0.02);
    for (int j = 0; j < g.geometry.ny; ++j)
      for (int i = 0; i < g.geometry.nx; ++i) {
        const Eigen::Vector2d p = g.geometry.centre_W(i, j);
        const bool one = std::abs(p.x() - 5.0) < 0.2 && p.y() < 1.5;
        const bool left = std::abs(p.x() - 3.0) < 0.2 && p.y() < 1.5;
        const bool mid = std::abs(p.x() - 5.0) < 0.2 && p.y() > -1.5;
        const bool right = std::abs(p.x() - 7.0) < 0.2 && p.y() < 1.5;
        if (three ? (left || mid || right) : one) g.at(i, j) = 1.0F;
      }
    return planners::BodyFeasibilityMap::build(FootholdMap::from_heights(g), RobotModel{});
  };
  static const planners::BodyFeasibilityMap one = make(false), three = make(true);
  return slalom != 0 ? three : one;
}

/// The SE(2) body path over the feasibility map (the planner's own), after
/// the single turns fail: time, how often a path was found, its objective
/// (length + weighted feasibility cost) and length, over seeds 1, 2, ….
void BM_BodyPathSe2(benchmark::State& state) {
  const auto planner = static_cast<planners::BodyPathPlanner>(state.range(0));
  const planners::BodyFeasibilityMap& map = walls_feasibility(static_cast<int>(state.range(1)));
  planners::BodyPathOptions o;
  o.planner = planner;
  o.optimize_time_s = 1e-3 * static_cast<double>(state.range(2));
  o.turning_radius_m = 2.5 * RobotModel{}.body_length_m;
  const planners::BodyPathPrior prior(o);
  double length = 0.0, cost = 0.0;
  int found = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    const planners::BodyPath p = prior.plan(map, {1.0, -1.0, 0.0}, {9.0, -1.0}, ++seed);
    found += p.found;
    cost += p.cost;
    for (std::size_t k = 1; k < p.points.size(); ++k)
      length += (p.points[k] - p.points[k - 1]).norm();
  }
  state.counters["found"] = static_cast<double>(found) / static_cast<double>(state.iterations());
  state.counters["length_m"] = length / std::max(1, found);
  state.counters["cost_m"] = cost / std::max(1, found);
  state.SetLabel(std::string(planners::to_string(planner)) +
                 (state.range(1) != 0 ? " slalom" : " wall"));
}
BENCHMARK(BM_BodyPathSe2)
    ->ArgsProduct({{0, 1, 2, 3}, {0, 1}, {50, 250}})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(10);

/// A flat 5 m × 3 m map at 2 cm for the robot (`medium` != 0: the medium
/// preset, else small), optionally with a wall of twice its step height across
/// x ∈ [2.4, 2.7) that disconnects x = 1 from x = 4.2.
const FootholdMap& feasibility_map(int medium, int blocked) {
  static const auto make = [](int m, int b) {
    const RobotModel robot = robot_preset(m != 0 ? "medium" : "small");
    HeightGrid g = HeightGrid::flat({0.0, -1.5}, 250, 150, 0.02);
    for (int j = 0; j < g.geometry.ny && b != 0; ++j)
      for (int i = 0; i < g.geometry.nx; ++i) {
        const double x = g.geometry.centre_W(i, j).x();
        if (x >= 2.4 && x < 2.7) g.at(i, j) = static_cast<float>(2.0 * robot.max_step_height_m);
      }
    return FootholdMap::from_heights(g);
  };
  static const FootholdMap maps[2][2] = {{make(0, 0), make(0, 1)}, {make(1, 0), make(1, 1)}};
  return maps[medium != 0][blocked != 0];
}

/// Building the body-pose grid (5 m × 3 m, 8 cm cells, 16 yaw bins).
void BM_BodyFeasibilityBuild(benchmark::State& state) {
  const RobotModel robot = robot_preset(state.range(0) != 0 ? "medium" : "small");
  const FootholdMap& map =
      feasibility_map(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  for (auto _ : state) {
    const planners::BodyFeasibilityMap m = planners::BodyFeasibilityMap::build(map, robot);
    benchmark::DoNotOptimize(m.bytes());
  }
  state.SetLabel(robot.name);
}
BENCHMARK(BM_BodyFeasibilityBuild)
    ->ArgNames({"medium", "blocked"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);

/// The connectivity flood fill from (1, 0) to (4.2, 0): across the flat map
/// (stops at the goal) or up to the wall (visits everything reachable).
void BM_Connectivity(benchmark::State& state) {
  const RobotModel robot = robot_preset(state.range(0) != 0 ? "medium" : "small");
  const planners::BodyFeasibilityMap m = planners::BodyFeasibilityMap::build(
      feasibility_map(static_cast<int>(state.range(0)), static_cast<int>(state.range(1))), robot);
  planners::ConnectivityResult r;
  for (auto _ : state) {
    r = planners::check_connectivity(m, {1.0, 0.0, 0.0}, {4.2, 0.0}, 0.1);
    benchmark::DoNotOptimize(r.reached_poses);
  }
  state.counters["reached_poses"] = static_cast<double>(r.reached_poses);
  state.SetLabel(robot.name + " " + std::string(planners::to_string(r.status)));
}
BENCHMARK(BM_Connectivity)
    ->ArgNames({"medium", "blocked"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->Unit(benchmark::kMillisecond);
/// The whole planner refusing a goal behind the wall of feasibility_map (a
/// wall of twice the step height across a 5 m × 3 m map): feasibility map,
/// connectivity check, the retry over the whole map, and the message.
void BM_PlanRefusal(benchmark::State& state) {
  const int medium = static_cast<int>(state.range(0));
  planners::PlanRequest q;
  q.map = std::shared_ptr<const FootholdMap>(&feasibility_map(medium, 1), [](const auto*) {});
  q.robot = robot_preset(medium != 0 ? "medium" : "small");
  q.start = {1.0, 0.0, 0.0};
  q.goal = {4.2, 0.0};
  const planners::FootstepPlanner planner;
  planners::PlanResult r;
  for (auto _ : state) benchmark::DoNotOptimize(r = planner.plan(q));
  state.SetLabel(std::string(planners::to_string(r.cause)));
}
BENCHMARK(BM_PlanRefusal)->ArgName("medium")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

/// The step model as FootstepPlanner::plan makes it for the hand-tuned
/// scorer (no joint angles), on `map`, along +x from `start` for `length_m`;
/// `joint_angles` as a learned value would need them.
StepModel search_model(std::shared_ptr<const FootholdMap> map, const Eigen::Vector2d& start,
                       double length_m, bool joint_angles = false) {
  const RobotModel robot;
  StepModelConfig config;
  config.robot = robot;
  config.grid = action_grid_preset("nav144", robot.grid_cell_m);
  config.terrain = std::move(map);
  config.goal_tolerance_m = 0.0;
  config.keep_feet_on_their_side = true;
  config.reward.progress_per_m = kNavigationProgressReward;
  config.joint_angles = joint_angles;
  return StepModel(config, ReferencePath::straight(start, 0.0, length_m));
}

std::shared_ptr<FootholdMap> strip(terrain::TerrainKind kind, double difficulty, double length_m) {
  terrain::GeneratorOptions g;
  g.kind = kind;
  g.difficulty = difficulty;
  g.length_m = length_m;
  g.width_m = 2.0;
  return std::make_shared<FootholdMap>(
      terrain::Terrain::from_heights(terrain::generate_heights(g)).sample());
}

void search_counters(benchmark::State& state, const planners::SearchResult& r, double expansions,
                     double seconds) {
  const double n = static_cast<double>(state.iterations());
  state.counters["expansions"] = expansions / n;
  state.counters["expansions_per_s"] = seconds > 0.0 ? expansions / seconds : 0.0;
  state.counters["steps"] = static_cast<double>(r.transitions.size());
  state.counters["success"] = r.status == planners::SearchStatus::kSuccess ? 1.0 : 0.0;
  state.SetLabel(std::string(planners::to_string(r.status)));
}

/// One pass of weighted A* (weight 5) over 5 m: flat, rough (difficulty
/// 0.5) or gaps (difficulty 0.3); the second argument 1: with the joint
/// angles computed for every transition (what the planner did before it
/// skipped them for the scorers that do not read them).
void BM_FootstepSearch(benchmark::State& state) {
  static const std::array<std::shared_ptr<FootholdMap>, 3> maps{
      strip(terrain::TerrainKind::kFlat, 0.0, 6.5), strip(terrain::TerrainKind::kRough, 0.5, 6.5),
      strip(terrain::TerrainKind::kGaps, 0.3, 6.5)};
  const auto& map = maps[static_cast<std::size_t>(state.range(0))];
  const Eigen::Vector2d start(0.5, 0.0), goal(5.5, 0.0);
  const StepModel model = search_model(map, start, 5.5, state.range(1) != 0);
  const State s0 = model.start(start, 0.0).next;
  const HandTunedScorer scorer{RobotModel{}};
  planners::SearchOptions o;
  o.final_weight = o.initial_weight;
  o.max_time_s = 10.0;
  planners::SearchResult r;
  double expansions = 0.0, seconds = 0.0;
  for (auto _ : state) {
    r = planners::search_footsteps(model, s0, goal, 0.15, scorer, 1, o);
    expansions += r.expansions;
    seconds += r.seconds;
  }
  search_counters(state, r, expansions, seconds);
  state.SetLabel(std::string(std::array{"flat", "rough", "gaps"}[state.range(0)]) + " " +
                 std::string(planners::to_string(r.status)) +
                 (state.range(1) != 0 ? " +angles" : ""));
}
BENCHMARK(BM_FootstepSearch)->ArgsProduct({{0, 1, 2}, {0, 1}})->Unit(benchmark::kMillisecond);

/// The receding-horizon driver (its defaults) over 40 m of flat ground.
void BM_SearchReceding40mFlat(benchmark::State& state) {
  static const auto map =
      std::make_shared<FootholdMap>(flat_foothold_map({-0.6, -1.0}, {41.0, 1.0}, 0.02));
  const StepModel model = search_model(map, {0.0, 0.0}, 40.5);
  const State s0 = model.start({0.0, 0.0}, 0.0).next;
  const HandTunedScorer scorer{RobotModel{}};
  planners::SearchResult r;
  double expansions = 0.0, seconds = 0.0;
  for (auto _ : state) {
    r = planners::search_receding(model, s0, {40.0, 0.0}, 0.1, scorer, 1);
    expansions += r.expansions;
    seconds += r.seconds;
  }
  search_counters(state, r, expansions, seconds);
  state.counters["windows"] = r.windows;
  state.counters["steps_per_m"] = static_cast<double>(r.transitions.size()) / 40.0;
}
BENCHMARK(BM_SearchReceding40mFlat)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace footfall
