// The rows grouped into (kind, scorer) cells, and the shared formatters.

#include "summary_cells.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "footfall/bench/stats.hpp"

namespace footfall::bench {

std::string fmt(double value, const char* format) {
  if (!std::isfinite(value)) return "";
  char buf[64];
  std::snprintf(buf, sizeof buf, format, value);
  return buf;
}

std::string or_dash(double value, const char* format) {
  const std::string text = fmt(value, format);
  return text.empty() ? "–" : text;
}

std::vector<std::string> kinds_of(const std::vector<RunRow>& rows) {
  std::vector<std::string> kinds;
  for (const RunRow& row : rows)
    if (std::find(kinds.begin(), kinds.end(), row.kind) == kinds.end()) kinds.push_back(row.kind);
  return kinds;
}

std::vector<std::string> labels_of(const SuiteInfo& suite) {
  std::vector<std::string> labels;
  for (const ScorerSpec& scorer : suite.scorers) labels.push_back(scorer.label);
  return labels;
}

std::map<CellKey, Cell> cells(const std::vector<RunRow>& rows) {
  std::map<CellKey, Cell> by_key;
  for (const RunRow& r : rows)
    for (const std::string& kind : {r.kind, std::string("all")}) {
      Cell& c = by_key[{kind, r.scorer}];
      ++c.n;
      if (succeeded(r)) {
        ++c.successes;
        c.steps.push_back(r.steps);
        if (r.body_path_m > 0.0) c.steps_per_m.push_back(r.steps / r.body_path_m);
      }
      if (r.steps > 0 && std::isfinite(r.min_margin_m)) {
        c.min_margin.push_back(r.min_margin_m);
        c.mean_margin.push_back(r.mean_margin_m);
      }
      c.time_ms.push_back(1e3 * r.time_total_s);
      if (r.steps > 0) c.per_step_ms.push_back(r.time_per_step_ms);
    }
  return by_key;
}

std::string percent_ci(const Cell& cell) {
  const Interval interval = wilson_interval(cell.successes, cell.n);
  char buf[80];
  std::snprintf(buf, sizeof buf, "%.0f %% [%.0f, %.0f]",
                cell.n ? 100.0 * cell.successes / cell.n : 0.0, 100.0 * interval.low,
                100.0 * interval.high);
  return buf;
}

}  // namespace footfall::bench
