#include "scorer_comparison.hpp"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <vector>

#include "footfall/bench/suite.hpp"
#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "progress.hpp"

namespace footfall::cli {

namespace {

/// The manifest's text with the command's overrides written into it, so the
/// suite parser checks them as it checks the file.
std::string overridden_manifest(const std::string& text, const ScorerComparisonOptions& o) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (!j.is_object()) return text;  // the suite parser says what is wrong with it
  for (auto& t : j["terrains"])
    if (t.is_object() && t.contains("pairs") && t.at("pairs").is_object()) {
      t["pairs"]["random"] = o.pairs;
      t["pairs"]["seed"] = o.seed;
    }
  j["seeds"] = {o.seed};
  j["lookahead_steps"] = o.lookahead_steps;
  if (o.max_steps) j["budget"]["max_steps"] = *o.max_steps;
  if (!o.weights_path.empty())
    for (auto& s : j["scorers"])
      if (s.is_object() && s.value("name", "") == "learned")
        s["weights"] = std::filesystem::absolute(o.weights_path).string();
  return j.dump();
}

bench::Suite load_comparison_suite(const ScorerComparisonOptions& o) {
  const std::string text = io::read_file(o.suite_path, "suite", io::kMaxSmallInputBytes);
  bench::Suite suite = bench::parse_suite(
      overridden_manifest(text, o), std::filesystem::path(o.suite_path).parent_path().string(),
      "suite " + quote_name(o.suite_path));
  suite.path = o.suite_path;
  return suite;
}

/// The rows of one terrain (kind and difficulty), by scorer in the suite's order.
struct TerrainRows {
  const bench::RunRow* first{nullptr};
  std::vector<std::vector<const bench::RunRow*>> by_scorer;
};

std::vector<TerrainRows> group_rows(const bench::Suite& suite,
                                    const std::vector<bench::RunRow>& rows) {
  std::map<std::string, std::size_t> scorer_index;
  for (std::size_t s = 0; s < suite.scorers.size(); ++s) scorer_index[suite.scorers[s].label] = s;
  std::vector<TerrainRows> out;
  std::map<std::string, std::size_t> terrain_index;
  for (const bench::RunRow& r : rows) {
    const auto [it, added] = terrain_index.try_emplace(r.terrain, out.size());
    if (added)
      out.push_back({&r, std::vector<std::vector<const bench::RunRow*>>(suite.scorers.size())});
    out[it->second].by_scorer[scorer_index.at(r.scorer)].push_back(&r);
  }
  return out;
}

std::string weights_name(const bench::Suite& suite) {
  for (const auto& s : suite.scorers)
    if (s.kind == ScorerKind::kLearned)
      return std::filesystem::path(s.weights_path).filename().string();
  return "none";
}

void print_table(const bench::Suite& suite, const std::vector<TerrainRows>& terrains, int pairs) {
  std::printf(
      "Planning to a goal on generated terrain: success rate (median steps of the "
      "successes)\n%d start-goal pairs per terrain, %s robot, %s, %s, %d-step budget, lookahead "
      "%d; learned = %s\n\n",
      pairs, suite.terrains.empty() ? "small" : suite.terrains.front().robot.c_str(),
      std::string(to_string(suite.com_rules.front())).c_str(), suite.grid.c_str(), suite.max_steps,
      suite.lookahead_steps, weights_name(suite).c_str());
  std::printf("| kind | difficulty |");
  for (const auto& s : suite.scorers) std::printf(" %s |", s.label.c_str());
  std::printf("\n|---|---|");
  for (std::size_t s = 0; s < suite.scorers.size(); ++s) std::printf("---|");
  std::printf("\n");
  std::vector<int> total(suite.scorers.size(), 0);
  int runs_per_scorer = 0;
  for (const TerrainRows& t : terrains) {
    std::printf("| %s | %.1f |", t.first->kind.c_str(), t.first->difficulty);
    for (std::size_t s = 0; s < t.by_scorer.size(); ++s) {
      std::vector<int> steps;
      for (const bench::RunRow* r : t.by_scorer[s])
        if (r->status == planners::PlanStatus::kSuccess) steps.push_back(r->steps);
      const int n = static_cast<int>(t.by_scorer[s].size());
      const int ok = static_cast<int>(steps.size());
      total[s] += ok;
      std::sort(steps.begin(), steps.end());
      if (steps.empty())
        std::printf(" %d/%d |", ok, n);
      else
        std::printf(" %d/%d (%d) |", ok, n, steps[steps.size() / 2]);
    }
    runs_per_scorer += static_cast<int>(t.by_scorer.front().size());
    std::printf("\n");
  }
  std::printf("| all | |");
  for (const int t : total) std::printf(" %.0f %% |", 100.0 * t / std::max(1, runs_per_scorer));
  std::printf("\n");
}

void write_json(const std::string& path, const std::vector<TerrainRows>& terrains) {
  nlohmann::json rows = nlohmann::json::array();
  for (const TerrainRows& t : terrains)
    for (const auto& scorer_rows : t.by_scorer)
      for (const bench::RunRow* r : scorer_rows)
        rows.push_back({{"kind", r->kind},
                        {"difficulty", r->difficulty},
                        {"pair", r->pair},
                        {"scorer", r->scorer},
                        {"status", std::string(to_string(r->status))},
                        {"steps", r->steps}});
  io::write_file_atomic(
      path,
      nlohmann::json{{"format", "footfall.scorer_comparison"}, {"version", 1}, {"runs", rows}}.dump(
          1) +
          "\n");
}

}  // namespace

int compare_scorers(const ScorerComparisonOptions& o, bool quiet, const std::string& json_path) {
  if (!json_path.empty()) io::check_output_file(json_path, "option '--json'");
  const bench::Suite suite = load_comparison_suite(o);
  bench::check_run_count(suite);
  bench::BenchOptions options;
  options.threads = o.threads;
  options.pictures = false;
  Progress bar("suite " + suite.name, static_cast<int>(suite.run_count()), quiet);
  options.progress = [&](int done, int) { bar.update(done); };
  const bench::BenchResult result = bench::run_suite(suite, options);
  bar.finish();
  const std::vector<TerrainRows> terrains = group_rows(suite, result.rows);
  print_table(suite, terrains, o.pairs);
  std::printf("\n(%zu plans in %.1f s on %d threads)\n", result.rows.size(), result.seconds,
              o.threads);
  if (!json_path.empty()) write_json(json_path, terrains);
  return 0;
}

}  // namespace footfall::cli
