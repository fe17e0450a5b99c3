#include "report_table.hpp"

#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "footfall/io/atomic_file.hpp"

namespace footfall::cli {

namespace {

std::string format_row(const StrategyResult& r, int seeds) {
  std::string per_seed;
  for (const auto& w : r.walks) {
    per_seed += std::to_string(w.steps);
    per_seed += w.end == WalkEnd::kStepCap ? "" : (w.end == WalkEnd::kFall ? "f" : "s");
    per_seed += ' ';
  }
  char line[512];
  std::snprintf(line, sizeof line, "%-14s %-58s %5d %8.1f %4d/%d %8.1f %8.1f  ",
                r.strategy.name.c_str(), r.strategy.description.c_str(), r.max_steps, r.mean_steps,
                r.capped, seeds, 1000.0 * r.min_margin_m, 1000.0 * r.mean_margin_m);
  std::string s = std::string(line) + per_seed;
  if (r.diverged > 0) s += " (weights diverged in " + std::to_string(r.diverged) + " runs)";
  return s;
}

}  // namespace

void print_report_table(std::ostream& out, const std::vector<StrategyResult>& rows,
                        const ReportOptions& o, const std::string& title) {
  out << title << ": flat ground, " << o.trajectories
      << " training trajectories, greedy walk capped at " << o.step_cap << " steps, seeds "
      << o.first_seed << ".." << o.first_seed + static_cast<std::uint64_t>(o.seeds) - 1 << "\n";
  out << "Steps walked by the greedy policy after learning (max, mean over seeds; per seed, "
         "f = fell, s = stuck);\nmargins of the walks' states in mm (the smallest over all walks, "
         "the mean of each walk's mean).\n\n";
  char header[256];
  std::snprintf(header, sizeof header, "%-14s %-58s %5s %8s %6s %8s %8s  %s", "row", "strategy",
                "max", "mean", "capped", "min mm", "mean mm", "per seed");
  out << header << "\n";
  for (const auto& r : rows) out << format_row(r, o.seeds) << "\n";
  if (title == kReportTitle)
    out << "\nThe report (Table 1): 4-6 steps after learning, at best 9 (with a 1 cm COM shift per "
           "step).\n";
}

void write_report_json(const std::string& path, const std::vector<StrategyResult>& rows,
                       const ReportOptions& o) {
  nlohmann::json strategies = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json steps = nlohmann::json::array(), ends = nlohmann::json::array(),
                   min_margin = nlohmann::json::array();
    for (const auto& w : r.walks) {
      steps.push_back(w.steps);
      ends.push_back(std::string(to_string(w.end)));
      min_margin.push_back(w.min_margin_m);
    }
    strategies.push_back({{"name", r.strategy.name},
                          {"description", r.strategy.description},
                          {"com_rule", std::string(to_string(r.strategy.com_rule))},
                          {"max_steps", r.max_steps},
                          {"mean_steps", r.mean_steps},
                          {"capped", r.capped},
                          {"min_margin_m", r.min_margin_m},
                          {"mean_margin_m", r.mean_margin_m},
                          {"diverged", r.diverged},
                          {"seeds", r.seeds},
                          {"steps", steps},
                          {"ends", ends},
                          {"walk_min_margin_m", min_margin}});
  }
  const nlohmann::json j = {{"format", "footfall.report-experiment"},
                            {"version", 1},
                            {"trajectories", o.trajectories},
                            {"step_cap", o.step_cap},
                            {"report_table1", {{"typical_steps", {4, 6}}, {"best_steps", 9}}},
                            {"strategies", strategies}};
  io::write_file_atomic(path, j.dump(2) + "\n");
}

}  // namespace footfall::cli
