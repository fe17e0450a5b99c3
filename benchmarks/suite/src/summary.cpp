// summary.md: success rates with Wilson intervals, medians, the paired
// comparison, failure causes and the pictures.

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <sstream>
#include <tuple>

#include "footfall/bench/stats.hpp"
#include "footfall/versions.hpp"
#include "output_files.hpp"
#include "summary_cells.hpp"

namespace footfall::bench {

namespace {

using planners::FailureCause;

/// The table's name for a kind: "all" in bold.
std::string kind_cell(const std::string& kind) { return kind == "all" ? "**all**" : kind; }

/// The kinds in order of first appearance, then "all".
std::vector<std::string> kinds_and_all(const std::vector<RunRow>& rows) {
  std::vector<std::string> kinds = kinds_of(rows);
  kinds.push_back("all");
  return kinds;
}

/// Runs on terrains that are infeasible by construction, per kind and scorer:
/// how many the planner refused (any status but success) and how many it
/// wrongly planned. Empty when every terrain is feasible.
std::string refused_table(const SuiteInfo& suite, const std::vector<RunRow>& rows) {
  struct Count {
    int runs{0}, refused{0};
  };
  std::map<CellKey, Count> counts;
  std::vector<std::string> kinds;
  for (const RunRow& row : rows) {
    if (row.feasible) continue;
    if (std::find(kinds.begin(), kinds.end(), row.kind) == kinds.end()) kinds.push_back(row.kind);
    Count& count = counts[{row.kind, row.scorer}];
    ++count.runs;
    count.refused += !succeeded(row);
  }
  if (counts.empty()) return "";
  std::ostringstream o;
  o << "## Infeasible by construction: refused\n\n"
       "No plan exists on these terrains (docs/terrain.md); each run should be refused. "
       "Refused / runs, and the runs that wrongly reached the goal.\n\n"
       "| kind | scorer | refused | wrongly planned |\n|---|---|---|---|\n";
  for (const auto& kind : kinds)
    for (const auto& label : labels_of(suite))
      if (auto it = counts.find({kind, label}); it != counts.end())
        o << "| " << kind << " | " << label << " | " << it->second.refused << "/" << it->second.runs
          << " | " << it->second.runs - it->second.refused << " |\n";
  o << "\n";
  return o.str();
}

void write_heading(std::ostringstream& o, const SuiteInfo& suite, const std::vector<RunRow>& rows,
                   double seconds, int threads) {
  o << "# Suite `" << suite.name << "`: " << rows.size() << " runs\n\n";
  o << "footfall " << footfall::version() << "; " << suite.scorers.size() << " scorers";
  if (!suite.path.empty())
    o << "; suite file `" << std::filesystem::path(suite.path).filename().string() << "`";
  char buf[200];
  std::snprintf(buf, sizeof buf,
                "; step budget %d; lookahead %d; body paths %s; %.1f s on %d thread%s.\n\n",
                suite.max_steps, suite.lookahead_steps,
                std::string(planners::to_string(suite.body_path_planner)).c_str(), seconds, threads,
                threads == 1 ? "" : "s");
  o << buf;
}

void write_success_rates(std::ostringstream& o, const SuiteInfo& suite,
                         const std::vector<RunRow>& rows) {
  o << "## Success rate per terrain kind and scorer\n\n"
       "Success: the COM ends within the goal tolerance. In brackets: the 95 % Wilson score "
       "interval.\n\n"
    << success_table(suite, rows) << "\n"
    << refused_table(suite, rows);
}

void write_medians(std::ostringstream& o, const SuiteInfo& suite, const std::vector<RunRow>& rows) {
  o << "## Medians per kind and scorer\n\n"
       "Steps: of the successful runs. Margins: the smallest and the mean margin of each run "
       "that took a step [mm]. Time: planning time per run [ms] and per step [ms].\n\n"
       "| kind | scorer | success | median steps | min margin | mean margin | time per run | "
       "time per step |\n|---|---|---|---|---|---|---|---|\n";
  const auto by_key = cells(rows);
  for (const auto& kind : kinds_and_all(rows))
    for (const auto& label : labels_of(suite)) {
      const auto it = by_key.find({kind, label});
      if (it == by_key.end()) continue;
      const Cell& c = it->second;
      o << "| " << kind << " | " << label << " | " << c.successes << "/" << c.n << " | "
        << or_dash(median(c.steps), "%.0f") << " | " << or_dash(1e3 * median(c.min_margin), "%.1f")
        << " | " << or_dash(1e3 * median(c.mean_margin), "%.1f") << " | "
        << or_dash(median(c.time_ms), "%.1f") << " | " << or_dash(median(c.per_step_ms), "%.3f")
        << " |\n";
    }
  o << "\n";
}

/// The runs of scorers a and b paired by (terrain, pair, COM rule, seed).
using RunPairs = std::map<std::tuple<std::string, int, int, std::uint64_t>,
                          std::pair<const RunRow*, const RunRow*>>;

RunPairs pair_runs(const std::vector<RunRow>& rows, const std::string& a, const std::string& b) {
  RunPairs pairs;
  for (const RunRow& row : rows) {
    auto& pair = pairs[{row.terrain, row.pair, static_cast<int>(row.com_rule), row.seed}];
    if (row.scorer == a) pair.first = &row;
    if (row.scorer == b) pair.second = &row;
  }
  return pairs;
}

/// One kind's line of the paired comparison; "" when no pair is complete.
std::string paired_line(const RunPairs& pairs, const std::string& kind) {
  int n = 0, only_a = 0, only_b = 0, a_succeeded = 0, b_succeeded = 0, a_wider = 0, b_wider = 0;
  std::vector<double> margin_differences;
  for (const auto& [key, pair] : pairs) {
    const auto& [a, b] = pair;
    if (!a || !b) continue;
    if (kind != "all" && a->kind != kind) continue;
    ++n;
    a_succeeded += succeeded(*a);
    b_succeeded += succeeded(*b);
    if (succeeded(*a) && !succeeded(*b)) ++only_a;
    if (!succeeded(*a) && succeeded(*b)) ++only_b;
    if (succeeded(*a) && succeeded(*b)) {
      const double difference = a->mean_margin_m - b->mean_margin_m;
      margin_differences.push_back(difference);
      a_wider += difference > 0.0;
      b_wider += difference < 0.0;
    }
  }
  if (n == 0) return "";
  char buf[200];
  std::snprintf(buf, sizeof buf, "| %s | %d | %d | %d | %+.0f | %.3g | %zu | %s | %s |\n",
                kind_cell(kind).c_str(), n, only_a, only_b, 100.0 * (a_succeeded - b_succeeded) / n,
                binomial_two_sided_p(only_a, only_a + only_b), margin_differences.size(),
                or_dash(1e3 * median(margin_differences), "%+.1f").c_str(),
                margin_differences.empty()
                    ? "–"
                    : fmt(binomial_two_sided_p(a_wider, a_wider + b_wider), "%.3g").c_str());
  return buf;
}

void write_paired_comparison(std::ostringstream& o, const SuiteInfo& suite,
                             const std::vector<RunRow>& rows) {
  if (!suite.compare) return;
  const auto& [a, b] = *suite.compare;
  o << "## " << a << " − " << b << ", paired\n\n"
    << "Runs are paired by terrain, start–goal pair, COM rule and seed. Success: the "
       "difference in success rate [percentage points] with the exact McNemar test on the "
       "pairs where one succeeded and the other did not. Margin: the median difference of the "
       "mean margin where both succeeded [mm], with the sign test.\n\n"
       "| kind | pairs | only "
    << a << " | only " << b
    << " | Δ success | McNemar p | both succeed | median Δ mean margin | sign test p |\n"
       "|---|---|---|---|---|---|---|---|---|\n";
  const RunPairs pairs = pair_runs(rows, a, b);
  for (const auto& kind : kinds_and_all(rows)) o << paired_line(pairs, kind);
  o << "\n";
}

void write_failure_causes(std::ostringstream& o, const SuiteInfo& suite,
                          const std::vector<RunRow>& rows) {
  o << "## Why runs did not succeed\n\n| scorer |";
  std::vector<FailureCause> causes;  // every cause but the first, kNone
  for (int cause = 1; cause < planners::kFailureCauseCount; ++cause)
    causes.push_back(static_cast<FailureCause>(cause));
  for (FailureCause cause : causes) o << " " << planners::to_string(cause) << " |";
  o << "\n|---|";
  for (std::size_t k = 0; k < causes.size(); ++k) o << "---|";
  o << "\n";
  for (const auto& label : labels_of(suite)) {
    o << "| " << label << " |";
    for (FailureCause cause : causes) {
      int n = 0;
      for (const RunRow& row : rows) n += row.scorer == label && row.cause == cause;
      o << " " << n << " |";
    }
    o << "\n";
  }
  o << "\nno_progress is the planner's \"stuck\" without a masked leg: the body did not move "
       "1 cm further along its path in the suite's max_steps_without_progress steps.\n\n";
}

void write_pictures(std::ostringstream& o, const std::vector<std::string>& pictures) {
  o << "## Pictures\n\n";
  for (const ChartFile& chart : chart_files())
    o << "![" << chart.alt << "](" << chart.file << ")\n\n";
  for (const std::string& picture : pictures) o << "![" << picture << "](" << picture << ")\n";
  o << "\nThe plans show terrain height (colour), the body path (white), footsteps per leg "
       "(LF red, RF blue, LH orange, RH cyan), the COM track (black) and every tenth support "
       "triangle (grey).\n";
}

}  // namespace

std::string success_table(const SuiteInfo& suite, const std::vector<RunRow>& rows) {
  const auto by_key = cells(rows);
  const auto labels = labels_of(suite);
  std::string out = "| kind | runs per scorer |";
  for (const auto& label : labels) out += " " + label + " |";
  out += "\n|---|---|";
  for (std::size_t k = 0; k < labels.size(); ++k) out += "---|";
  out += "\n";
  for (const auto& kind : kinds_and_all(rows)) {
    out += "| " + kind_cell(kind) + " |";
    int runs = 0;
    for (const auto& label : labels)
      if (auto it = by_key.find({kind, label}); it != by_key.end())
        runs = std::max(runs, it->second.n);
    out.append(" ").append(std::to_string(runs)).append(" |");
    for (const auto& label : labels) {
      const auto it = by_key.find({kind, label});
      out.append(" ")
          .append(it == by_key.end() ? std::string("–") : percent_ci(it->second))
          .append(" |");
    }
    out += "\n";
  }
  return out;
}

std::string summary_markdown(const SuiteInfo& suite, const std::vector<RunRow>& rows,
                             const std::vector<std::string>& pictures, double seconds,
                             int threads) {
  std::ostringstream o;
  write_heading(o, suite, rows, seconds, threads);
  write_success_rates(o, suite, rows);
  write_medians(o, suite, rows);
  write_paired_comparison(o, suite, rows);
  write_failure_causes(o, suite, rows);
  write_pictures(o, pictures);
  return o.str();
}

}  // namespace footfall::bench
