// The runner: a suite's runs in one shard, planned in parallel.

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <mutex>

#include "footfall/error.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/model/foothold_presets.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/parallel.hpp"
#include "suite_runs.hpp"

namespace footfall::bench {

namespace {

std::shared_ptr<const FootholdMap> load_map(const TerrainCase& t, double cell_m) {
  terrain::SampleOptions o = t.sample;
  if (o.cell_m == 0.0) o.cell_m = cell_m;
  o.foothold = foothold_options(robot_preset(t.robot));
  if (t.generator)
    return std::make_shared<FootholdMap>(
        terrain::Terrain::from_heights(terrain::generate_heights(*t.generator)).sample(o));
  return std::make_shared<FootholdMap>(terrain::Terrain::load_any(t.file).sample(o));
}

/// Which run a picture shows; the picture's title adds the status and cause.
std::string picture_label(const RunRow& r) { return r.terrain + " " + r.scorer; }

/// The learned scorers, one per spec, each holding its weights (loaded once);
/// null for the others, which are tuned for a robot and so are built per
/// terrain (Terrains::scorers).
std::vector<std::shared_ptr<const Scorer>> make_scorers(const Suite& s) {
  std::vector<std::shared_ptr<const Scorer>> scorers;
  for (const ScorerSpec& spec : s.scorers)
    scorers.push_back(
        spec.kind == ScorerKind::kLearned
            ? make_scorer(spec.kind,
                          std::make_shared<const WeightsFile>(load_weights(spec.weights_path)),
                          RobotModel{})
            : nullptr);
  return scorers;
}

/// The terrains a shard needs, each read and sampled once, with its robot
/// and the scorers tuned for that robot (null for the learned ones); null
/// maps for the others (or after a stop).
struct Terrains {
  std::vector<std::shared_ptr<const FootholdMap>> maps;
  std::vector<RobotModel> robots;
  std::vector<std::vector<std::shared_ptr<const Scorer>>> scorers;  ///< [terrain][scorer spec]
};

Terrains load_terrains(const Suite& s, const std::vector<Run>& runs, int threads,
                       const std::function<bool()>& stopped) {
  std::vector<char> needed(s.terrains.size(), 0);
  for (const Run& r : runs) needed[r.terrain] = 1;
  std::vector<std::size_t> to_load;
  for (std::size_t t = 0; t < s.terrains.size(); ++t)
    if (needed[t]) to_load.push_back(t);
  Terrains terrains{std::vector<std::shared_ptr<const FootholdMap>>(s.terrains.size()),
                    std::vector<RobotModel>(s.terrains.size()),
                    std::vector<std::vector<std::shared_ptr<const Scorer>>>(s.terrains.size())};
  parallel_for(to_load.size(), threads, [&](std::size_t i) {
    if (stopped()) return;
    const std::size_t t = to_load[i];
    terrains.robots[t] = robot_preset(s.terrains[t].robot);
    for (const ScorerSpec& spec : s.scorers)
      terrains.scorers[t].push_back(spec.kind == ScorerKind::kLearned
                                        ? nullptr
                                        : make_scorer(spec.kind, nullptr, terrains.robots[t]));
    try {
      terrains.maps[t] = load_map(s.terrains[t], terrains.robots[t].grid_cell_m);
    } catch (const Error& e) {
      throw Error("terrain '" + s.terrains[t].name + "': " + e.what());
    }
  });
  return terrains;
}

planners::PlanRequest request_of(const Suite& s, const Run& r, const Terrains& terrains,
                                 const std::vector<std::shared_ptr<const Scorer>>& scorers) {
  const TerrainCase& t = s.terrains[r.terrain];
  planners::PlanRequest q;
  q.map = terrains.maps[r.terrain];
  q.start = t.pairs[r.pair].start;
  q.goal = t.pairs[r.pair].goal;
  q.goal_tolerance_m = s.goal_tolerance_m;
  q.robot = terrains.robots[r.terrain];
  q.scorer = scorers[r.scorer] ? scorers[r.scorer] : terrains.scorers[r.terrain][r.scorer];
  q.com_rule = s.com_rules[r.com];
  q.grid = s.grid;
  q.max_steps = s.max_steps;
  q.max_time_s = s.max_time_s;
  q.max_steps_without_progress = s.max_steps_without_progress;
  q.lookahead_steps = s.lookahead_steps;
  q.search = s.scorers[r.scorer].search.value_or(s.search);
  q.body_path.planner = s.body_path_planner;
  q.seed = s.seeds[r.seed];
  return q;
}

/// What a run of the suite works from: the expansion, the pictured runs and
/// what a resumed run brings.
struct RunPlan {
  std::vector<Run> all;
  std::vector<std::size_t> pictured;
  std::map<std::size_t, const RunRow*> done;
  std::map<std::string, const Picture*> done_pictures;
  std::vector<Run> to_run;  ///< this shard's runs not kept from `done`
  std::size_t kept{0};

  bool is_pictured(const BenchOptions& o, std::size_t id) const {
    return o.pictures && std::binary_search(pictured.begin(), pictured.end(), id);
  }
};

/// Runs already done (a resumed run) are checked against the suite and kept;
/// a pictured one without its picture is planned again.
RunPlan plan_runs(const Suite& s, const BenchOptions& o) {
  RunPlan plan{expand(s), pictured_runs(s), {}, {}, {}, 0};
  check_done_rows(s, o.shard, o.done);
  for (const Picture& p : o.done_pictures) plan.done_pictures[p.file] = &p;
  for (const RunRow& row : o.done) plan.done.emplace(row.run_id, &row);
  for (const Run& r : plan.all) {
    if (!o.shard.contains(r.id)) continue;
    const bool done = plan.done.contains(r.id);
    if (done && (!plan.is_pictured(o, r.id) || plan.done_pictures.contains(picture_file(s, r)))) {
      ++plan.kept;
      continue;
    }
    plan.to_run.push_back(r);
  }
  return plan;
}

/// The runs' outcomes, by position in RunPlan::to_run.
struct Outcomes {
  std::vector<RunRow> rows;
  std::vector<char> ran;
  std::vector<std::string> pngs;
};

/// The rows in run-id order (those kept from `done` and those run now) and
/// the pictures in run order.
BenchResult collect(const Suite& s, const BenchOptions& o, const RunPlan& plan,
                    Outcomes& outcomes) {
  BenchResult result;
  std::map<std::size_t, RunRow> by_id;
  for (std::size_t i = 0; i < plan.to_run.size(); ++i)
    if (outcomes.ran[i]) by_id[plan.to_run[i].id] = std::move(outcomes.rows[i]);
  for (const auto& [id, row] : plan.done) by_id.try_emplace(id, *row);
  result.complete =
      std::all_of(outcomes.ran.begin(), outcomes.ran.end(), [](char c) { return c != 0; });
  for (auto& [id, row] : by_id) result.rows.push_back(std::move(row));
  std::map<std::size_t, std::string> pictures_by_id;
  for (std::size_t i = 0; i < plan.to_run.size(); ++i)
    if (!outcomes.pngs[i].empty()) pictures_by_id[plan.to_run[i].id] = std::move(outcomes.pngs[i]);
  for (std::size_t id : plan.pictured)
    if (o.pictures && o.shard.contains(id) && !pictures_by_id.contains(id) &&
        plan.done.contains(id)) {
      const auto p = plan.done_pictures.find(picture_file(s, plan.all[id]));
      if (p != plan.done_pictures.end()) pictures_by_id[id] = p->second->png;
    }
  for (auto& [id, png] : pictures_by_id)
    result.pictures.push_back({picture_file(s, plan.all[id]), std::move(png)});
  return result;
}

}  // namespace

BenchResult run_suite(const Suite& s, const BenchOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  const std::function<bool()> stopped = [&] { return o.stop && o.stop(); };
  const RunPlan plan = plan_runs(s, o);
  const std::vector<std::shared_ptr<const Scorer>> scorers = make_scorers(s);
  const Terrains terrains = load_terrains(s, plan.to_run, o.threads, stopped);

  const std::size_t count = plan.to_run.size();
  Outcomes outcomes{std::vector<RunRow>(count), std::vector<char>(count, 0),
                    std::vector<std::string>(count)};
  const planners::FootstepPlanner planner;
  // Progress counts the runs done, not those skipped after a stop.
  const int total = static_cast<int>(plan.kept + count);
  int finished = static_cast<int>(plan.kept);
  std::mutex progress_mutex;
  parallel_for(count, o.threads, [&](std::size_t i) {
    const Run& r = plan.to_run[i];
    if (!terrains.maps[r.terrain] || stopped()) return;  // stopped: no new run starts
    const planners::PlanRequest request = request_of(s, r, terrains, scorers);
    const planners::PlanResult result = planner.plan(request);
    outcomes.rows[i] = row_of(s, r, result);
    if (plan.is_pictured(o, r.id)) {
      planners::PlanPictureOptions picture;
      picture.label = picture_label(outcomes.rows[i]);
      outcomes.pngs[i] =
          planners::draw_plan(request, result, planners::PictureFormat::kPng, picture);
    }
    outcomes.ran[i] = 1;
    const std::scoped_lock lock(progress_mutex);
    ++finished;
    if (o.progress) o.progress(finished, total);
  });

  BenchResult result = collect(s, o, plan, outcomes);
  result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return result;
}

}  // namespace footfall::bench
