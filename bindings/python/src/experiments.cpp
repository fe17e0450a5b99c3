// The experiments on generated terrain: the terrain-kinds table's runs and
// navigation training, as `footfall train --preset terrain-kinds|navigation`.
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "footfall/experiments/navigation_training.hpp"
#include "footfall/experiments/terrain_walks.hpp"

namespace footfall::python {

namespace {

py::dict walk_dict(const WalkResult& w) {
  py::dict d;
  d["steps"] = w.steps;
  d["end"] = std::string(to_string(w.end));
  d["progress"] = w.progress_m;
  d["min_margin"] = w.min_margin_m;
  d["mean_margin"] = w.mean_margin_m;
  return d;
}

/// A progress callback that takes the GIL for each call (or none).
std::function<void(int, int)> with_gil(const std::function<void(int, int)>& progress) {
  if (!progress) return {};
  return [progress](int done, int total) {
    py::gil_scoped_acquire acquire;
    progress(done, total);
  };
}

}  // namespace

void define_experiments(py::module_& m) {
  m.attr("terrain_walk_min_steps") = experiments::kTerrainWalkMinSteps;
  m.def(
      "run_terrain_walks",
      [](const std::vector<double>& difficulties, int seeds, std::uint64_t first_seed,
         int trajectories, int step_cap, int threads,
         const std::function<void(int, int)>& progress) {
        experiments::TerrainWalkOptions o;
        o.difficulties = difficulties;
        o.seeds = seeds;
        o.first_seed = first_seed;
        o.train.trajectories = trajectories;
        o.step_cap = step_cap;
        o.threads = threads;
        std::vector<experiments::TerrainWalkCase> cases;
        {
          py::gil_scoped_release release;
          cases = experiments::run_terrain_walks(o, with_gil(progress));
        }
        py::list out;
        for (const auto& c : cases) {
          py::dict d;
          d["kind"] = std::string(to_string(c.kind));
          d["difficulty"] = c.difficulty;
          d["seed"] = c.seed;
          d["diverged"] = c.diverged;
          d["learned"] = walk_dict(c.learned);
          d["zero"] = walk_dict(c.zero);
          d["hand"] = walk_dict(c.hand);
          out.append(d);
        }
        return out;
      },
      py::arg("difficulties") = std::vector<double>{0.3, 0.6, 1.0}, py::arg("seeds") = 3,
      py::arg("first_seed") = 1, py::arg("trajectories") = 100, py::arg("step_cap") = 300,
      py::arg("threads") = 2, py::arg("progress") = nullptr,
      "The terrain-kinds experiment: on every curriculum kind x difficulty x seed, TD(0) "
      "(terrain39 features, alpha 0.005), then walks with the learned value, W = 0 and the "
      "hand-tuned scorer. One dict per case (kind, difficulty, seed, diverged, learned, zero, "
      "hand); progress(done, total) after each case. The GIL is released while it runs.");

  m.def(
      "train_navigation",
      [](int trajectories_per_terrain, int step_cap, std::uint64_t seed, double fall_reward,
         double step_cost, const std::function<void(int, int)>& progress) {
        experiments::NavigationOptions o;
        o.trajectories_per_terrain = trajectories_per_terrain;
        o.step_cap = step_cap;
        o.seed = seed;
        o.fall_reward = fall_reward;
        o.step_cost = step_cost;
        py::gil_scoped_release release;
        return std::make_shared<WeightsFile>(experiments::train_navigation(o, with_gil(progress)));
      },
      py::arg("trajectories_per_terrain") =
          experiments::NavigationOptions{}.trajectories_per_terrain,
      py::arg("step_cap") = experiments::NavigationOptions{}.step_cap, py::arg("seed") = 1,
      py::arg("fall_reward") = experiments::NavigationOptions{}.fall_reward,
      py::arg("step_cost") = experiments::NavigationOptions{}.step_cost,
      py::arg("progress") = nullptr,
      "Navigation training (the planner's learned scorer): a curriculum over every generated "
      "kind at difficulties 0, 0.3, 0.6 with random start-goal pairs; returns Weights. "
      "progress(done, total) after each terrain. The GIL is released while it runs.");
}

}  // namespace footfall::python
