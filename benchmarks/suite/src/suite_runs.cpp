// A suite's runs: the expansion, each run's row, which runs are pictured,
// and the check of a resumed run's rows.

#include "suite_runs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "footfall/error.hpp"

namespace footfall::bench {

std::vector<Run> expand(const Suite& s) {
  check_run_count(s);
  std::vector<Run> runs;
  runs.reserve(s.run_count());
  std::size_t id = 0;
  for (std::size_t terrain = 0; terrain < s.terrains.size(); ++terrain)
    for (std::size_t pair = 0; pair < s.terrains[terrain].pairs.size(); ++pair)
      for (std::size_t com = 0; com < s.com_rules.size(); ++com)
        for (std::size_t seed = 0; seed < s.seeds.size(); ++seed)
          for (std::size_t scorer = 0; scorer < s.scorers.size(); ++scorer)
            runs.push_back({id++, terrain, pair, com, seed, scorer});
  return runs;
}

RunRow row_of(const Suite& s, const Run& r, const planners::PlanResult& p) {
  const TerrainCase& t = s.terrains[r.terrain];
  RunRow row;
  row.run_id = r.id;
  row.suite = s.name;
  row.terrain = t.name;
  row.kind = t.kind;
  row.difficulty = t.difficulty;
  row.robot = t.robot;
  row.feasible = t.feasible;
  row.pair = static_cast<int>(r.pair);
  row.start_goal = t.pairs[r.pair];
  row.scorer = s.scorers[r.scorer].label;
  row.com_rule = s.com_rules[r.com];
  row.seed = s.seeds[r.seed];
  row.status = p.status;
  row.cause = p.cause;
  row.steps = p.steps;
  row.search = s.scorers[r.scorer].search.value_or(s.search);
  row.expansions = p.expansions;
  row.distance_to_goal_m =
      p.com_track.empty() ? std::numeric_limits<double>::quiet_NaN() : p.distance_to_goal_m;
  row.body_path_m = p.path_length_m;
  for (std::size_t k = 1; k < p.com_track.size(); ++k)
    row.walked_m += (p.com_track[k] - p.com_track[k - 1]).head<2>().norm();
  if (!p.margins.empty()) {
    row.min_margin_m = *std::min_element(p.margins.begin(), p.margins.end());
    double sum = 0.0;
    for (double m : p.margins) sum += m;
    row.mean_margin_m = sum / static_cast<double>(p.margins.size());
  }
  row.time_total_s = p.timings.total_s;
  row.time_per_step_ms = p.steps > 0 ? 1e3 * p.timings.footsteps_s / p.steps : 0.0;
  return row;
}

std::string picture_file(const Suite& s, const Run& r) {
  return "plan_" + s.terrains[r.terrain].kind + "_" + s.scorers[r.scorer].label + ".png";
}

std::vector<std::size_t> pictured_runs(const Suite& s) {
  // For each kind: the hardest terrain (the last one of the highest difficulty).
  std::map<std::string, std::size_t> hardest;
  for (std::size_t t = 0; t < s.terrains.size(); ++t) {
    const TerrainCase& c = s.terrains[t];
    auto it = hardest.find(c.kind);
    if (it == hardest.end())
      hardest[c.kind] = t;
    else if (c.difficulty >= s.terrains[it->second].difficulty)
      it->second = t;
  }
  std::vector<std::size_t> scorers;
  for (std::size_t k = 0; k < s.scorers.size(); ++k)
    if (!s.compare || s.scorers[k].label == s.compare->first ||
        s.scorers[k].label == s.compare->second)
      scorers.push_back(k);
  std::vector<std::size_t> ids;
  for (const Run& r : expand(s))
    if (r.pair == 0 && r.com == 0 && r.seed == 0 &&
        hardest.at(s.terrains[r.terrain].kind) == r.terrain &&
        std::find(scorers.begin(), scorers.end(), r.scorer) != scorers.end())
      ids.push_back(r.id);
  return ids;
}

namespace {

/// Where a resumed row differs from the run the suite gives its id, or "".
std::string identity_mismatch(const RunRow& done, const RunRow& want) {
  const auto differs = [](double a, double b, double tolerance) {
    return std::isnan(a) != std::isnan(b) || (!std::isnan(a) && std::abs(a - b) > tolerance);
  };
  const auto field = [](const std::string& name, const std::string& got, const std::string& is) {
    return name + " '" + got + "' where the suite has '" + is + "'";
  };
  if (done.suite != want.suite) return field("suite", done.suite, want.suite);
  if (done.terrain != want.terrain) return field("terrain", done.terrain, want.terrain);
  if (done.kind != want.kind) return field("kind", done.kind, want.kind);
  if (done.robot != want.robot) return field("robot", done.robot, want.robot);
  if (done.feasible != want.feasible)
    return field("feasible", done.feasible ? "1" : "0", want.feasible ? "1" : "0");
  if (done.pair != want.pair)
    return field("pair", std::to_string(done.pair), std::to_string(want.pair));
  if (done.scorer != want.scorer) return field("scorer", done.scorer, want.scorer);
  if (done.com_rule != want.com_rule)
    return field("com_rule", std::string(to_string(done.com_rule)),
                 std::string(to_string(want.com_rule)));
  if (done.seed != want.seed)
    return field("seed", std::to_string(done.seed), std::to_string(want.seed));
  if (done.search != want.search)
    return field("search", std::string(planners::to_string(done.search)),
                 std::string(planners::to_string(want.search)));
  // runs.csv keeps 2 decimals of the difficulty and 4 of the poses.
  if (differs(done.difficulty, want.difficulty, 0.006)) return "another difficulty";
  for (int k = 0; k < 3; ++k)
    if (differs(done.start_goal.start[k], want.start_goal.start[k], 1e-4))
      return "another start pose";
  for (int k = 0; k < 2; ++k)
    if (differs(done.start_goal.goal[k], want.start_goal.goal[k], 1e-4)) return "another goal";
  return "";
}

}  // namespace

void check_done_rows(const Suite& s, const Shard& shard, const std::vector<RunRow>& rows) {
  if (rows.empty()) return;
  const std::vector<Run> all = expand(s);
  std::set<std::size_t> seen;
  for (const RunRow& row : rows) {
    const std::string run = "run " + std::to_string(row.run_id);
    if (row.run_id >= all.size())
      throw Error(run + " is not in suite '" + s.name + "' (" + std::to_string(all.size()) +
                  " runs)");
    if (!shard.contains(row.run_id))
      throw Error(run + " is not in shard " + std::to_string(shard.index) + "/" +
                  std::to_string(shard.count));
    const std::string why = identity_mismatch(row, row_of(s, all[row.run_id], {}));
    if (!why.empty()) throw Error(run + " is not the suite's run of that id: " + why);
    if (!seen.insert(row.run_id).second) throw Error(run + " is there twice");
  }
}

}  // namespace footfall::bench
