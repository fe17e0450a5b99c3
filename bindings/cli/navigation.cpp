// Navigation training (footfall train --preset navigation) and the first look
// at learned against hand-tuned scoring (footfall plan --preset scorers).

#include "navigation.hpp"

#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <nlohmann/json.hpp>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/parallel.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"
#include "progress.hpp"
#include "terrain_walks.hpp"

namespace footfall::cli {

namespace {

/// A start pose and goal on a generated 6 m × 2 m strip, drawn from `rng`.
struct Pair {
  Eigen::Vector3d start;
  Eigen::Vector2d goal;
};

Pair draw_pair(Rng& rng) {
  Pair p;
  p.start = {0.4 + 0.1 * rng.uniform01(), 0.5 * (rng.uniform01() - 0.5),
             0.5 * (rng.uniform01() - 0.5)};
  p.goal = {5.55 + 0.1 * rng.uniform01(), 1.0 * (rng.uniform01() - 0.5)};  // on the end pad
  return p;
}

}  // namespace

std::string data_file(const std::string& relative) {
  if (const char* dir = std::getenv("FOOTFALL_DATA_DIR")) return std::string(dir) + "/" + relative;
  // Installed: <prefix>/bin/footfall and <prefix>/share/footfall/.
  char exe[4096];
  const ssize_t n = ::readlink("/proc/self/exe", exe, sizeof exe - 1);
  if (n > 0) {
    exe[n] = '\0';
    const auto installed =
        std::filesystem::path(exe).parent_path().parent_path() / "share" / "footfall" / relative;
    std::error_code ec;
    if (std::filesystem::exists(installed, ec)) return installed.string();
  }
  return std::string(FOOTFALL_SOURCE_DATA_DIR) + "/" + relative;
}

std::string default_weights_path() { return data_file("weights/navigation.json"); }

WeightsFile train_navigation(const NavigationOptions& o, bool quiet) {
  const std::vector<double> stages{0.0, 0.3, 0.6};  // the curriculum: easy to hard
  const auto kinds = terrain::curriculum_kind_names();
  TrainOptions t = terrain_training();
  t.trajectories = o.trajectories_per_terrain;
  t.step_cap = o.step_cap;
  t.gamma = o.gamma;
  t.alpha = o.alpha;
  StepModelConfig config;
  config.grid = action_grid_preset("nav144", config.robot.grid_cell_m);
  config.keep_feet_on_their_side = true;
  config.reward.progress_per_m = o.progress_per_m;
  config.reward.step_cost = o.step_cost;
  config.reward.fall_reward = config.reward.stuck_reward = o.fall_reward;
  ValueFunction value = ValueFunction::zero(t.features, t.scaling, config.robot);
  Rng rng(o.seed);
  long long transitions = 0;
  bool diverged = false;
  Progress bar("navigation training", static_cast<int>(stages.size() * kinds.size()), quiet);
  int done = 0;
  for (double d : stages) {
    for (std::string_view name : kinds) {
      config.terrain =
          generated_foothold_map(terrain::terrain_kind_from_string(name), d, rng.next());
      const Pair p = draw_pair(rng);
      const StepModel model(config, ReferencePath({p.start.head<2>(), p.goal}));
      t.seed = rng.next();
      TrainResult r = train_td0(model, t, value);
      value = std::move(r.value);
      transitions += r.transitions;
      diverged = diverged || r.diverged;
      bar.update(++done);
    }
  }
  bar.finish();
  t.seed = o.seed;
  return WeightsFile{value, config.robot, config.grid, config.com_rule,
                     t,     transitions,  diverged,    config.reward};
}

int compare_scorers(const CompareOptions& o, bool quiet, const std::string& json_path) {
  const auto weights = std::make_shared<const WeightsFile>(load_weights(o.weights_path));
  const RobotModel robot;
  std::vector<std::pair<std::string, std::shared_ptr<const Scorer>>> scorers;
  for (std::string_view name : scorer_kind_names())
    scorers.emplace_back(name, make_scorer(scorer_kind_from_string(name), weights, robot));
  struct Case {
    terrain::TerrainKind kind;
    double difficulty;
    std::shared_ptr<FootholdMap> map;
    std::vector<Pair> pairs;
  };
  std::vector<Case> cases;
  Rng rng(o.seed);
  for (std::string_view name : terrain::curriculum_kind_names())
    for (double d : o.difficulties) {
      Case c{terrain::terrain_kind_from_string(name), d, nullptr, {}};
      for (int k = 0; k < o.pairs; ++k) c.pairs.push_back(draw_pair(rng));
      cases.push_back(std::move(c));
    }
  Progress maps("terrains", static_cast<int>(cases.size()), quiet);
  parallel_for(
      cases.size(), o.threads,
      [&](std::size_t i) {
        cases[i].map = generated_foothold_map(cases[i].kind, cases[i].difficulty, 1);
      },
      [&](int done, int) { maps.update(done); });
  maps.finish();
  // One job per (case, pair, scorer); results land in their own slot.
  struct Run {
    planners::PlanStatus status;
    int steps;
    double seconds;
  };
  const std::size_t per_case = static_cast<std::size_t>(o.pairs) * scorers.size();
  std::vector<Run> runs(cases.size() * per_case);
  Progress bar("plans", static_cast<int>(runs.size()), quiet);
  const auto t0 = std::chrono::steady_clock::now();
  parallel_for(
      runs.size(), o.threads,
      [&](std::size_t i) {
        const Case& c = cases[i / per_case];
        const std::size_t pair = (i % per_case) / scorers.size();
        const std::size_t s = i % scorers.size();
        planners::PlanRequest q;
        q.map = c.map;
        q.start = c.pairs[pair].start;
        q.goal = c.pairs[pair].goal;
        q.scorer = scorers[s].second;
        q.max_steps = o.max_steps;
        q.lookahead_steps = o.lookahead_steps;
        q.seed = o.seed + pair;
        const planners::PlanResult r = planners::FootstepPlanner().plan(q);
        runs[i] = {r.status, r.steps, r.timings.total_s};
      },
      [&](int done, int) { bar.update(done); });
  bar.finish();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::printf(
      "Planning to a goal on generated terrain: success rate (median steps of the "
      "successes)\n%d start-goal pairs per terrain, small robot, incentre, nav144, "
      "%d-step budget, lookahead %d; learned = %s\n\n",
      o.pairs, o.max_steps, o.lookahead_steps,
      std::filesystem::path(o.weights_path).filename().string().c_str());
  std::printf("| kind | difficulty |");
  for (const auto& s : scorers) std::printf(" %s |", s.first.c_str());
  std::printf("\n|---|---|");
  for (std::size_t s = 0; s < scorers.size(); ++s) std::printf("---|");
  std::printf("\n");
  std::vector<int> total(scorers.size(), 0);
  nlohmann::json rows = nlohmann::json::array();
  for (std::size_t c = 0; c < cases.size(); ++c) {
    std::printf("| %s | %.1f |", std::string(to_string(cases[c].kind)).c_str(),
                cases[c].difficulty);
    for (std::size_t s = 0; s < scorers.size(); ++s) {
      int ok = 0;
      std::vector<int> steps;
      for (int p = 0; p < o.pairs; ++p) {
        const Run& r = runs[c * per_case + static_cast<std::size_t>(p) * scorers.size() + s];
        if (r.status == planners::PlanStatus::kSuccess) {
          ++ok;
          steps.push_back(r.steps);
        }
        rows.push_back({{"kind", std::string(to_string(cases[c].kind))},
                        {"difficulty", cases[c].difficulty},
                        {"pair", p},
                        {"scorer", scorers[s].first},
                        {"status", std::string(to_string(r.status))},
                        {"steps", r.steps}});
      }
      total[s] += ok;
      std::sort(steps.begin(), steps.end());
      if (steps.empty())
        std::printf(" %d/%d |", ok, o.pairs);
      else
        std::printf(" %d/%d (%d) |", ok, o.pairs, steps[steps.size() / 2]);
    }
    std::printf("\n");
  }
  std::printf("| all | |");
  const int n = static_cast<int>(cases.size()) * o.pairs;
  for (int t : total) std::printf(" %.0f %% |", 100.0 * t / n);
  std::printf("\n\n(%zu plans in %.1f s on %d threads)\n", runs.size(), seconds, o.threads);
  if (!json_path.empty())
    io::write_file_atomic(
        json_path,
        nlohmann::json{{"format", "footfall.scorer_comparison"}, {"version", 1}, {"runs", rows}}
                .dump(1) +
            "\n");
  return 0;
}

}  // namespace footfall::cli
