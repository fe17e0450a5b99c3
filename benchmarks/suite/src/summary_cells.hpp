#pragma once
// What the summary, the OMPL log and the charts compute from the rows: each
// (kind, scorer) cell's runs, and the small formatters they share.

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "footfall/bench/outputs.hpp"

namespace footfall::bench {

/// `value` printed with `format`; "" when it is not finite.
[[nodiscard]] std::string fmt(double value, const char* format);
/// `fmt`, or "–" for none.
[[nodiscard]] std::string or_dash(double value, const char* format);

/// Whether the run reached the goal.
[[nodiscard]] inline bool succeeded(const RunRow& row) {
  return row.status == planners::PlanStatus::kSuccess;
}

/// Kinds in the order they first appear.
[[nodiscard]] std::vector<std::string> kinds_of(const std::vector<RunRow>& rows);
/// The scorers' labels in the suite's order.
[[nodiscard]] std::vector<std::string> labels_of(const SuiteInfo& suite);

struct Cell {
  int n{0}, successes{0};
  std::vector<double> steps, min_margin, mean_margin, time_ms, per_step_ms;
  std::vector<double> steps_per_m;  ///< of the successes: steps per metre of body path
};

using CellKey = std::pair<std::string, std::string>;  ///< (kind, scorer label)

/// Rows grouped by (kind, scorer); kind "all" collects every row.
[[nodiscard]] std::map<CellKey, Cell> cells(const std::vector<RunRow>& rows);

/// The success rate with its 95 % Wilson interval, e.g. "80 % [49, 94]".
[[nodiscard]] std::string percent_ci(const Cell& cell);

}  // namespace footfall::bench
