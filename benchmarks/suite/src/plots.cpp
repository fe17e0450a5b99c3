// The suite's charts: success rate, min margin, time per plan and steps per
// metre, per kind × scorer, drawn by charts.cpp.

#include <algorithm>
#include <array>
#include <cmath>
#include <functional>

#include "charts.hpp"
#include "footfall/bench/stats.hpp"
#include "output_files.hpp"
#include "summary_cells.hpp"

namespace footfall::bench {

namespace {

constexpr std::array<ChartFile, 4> kCharts{{
    {"success.png", "success rate", success_plot_png},
    {"margin.png", "min margin", margin_plot_png},
    {"time_per_plan.png", "time per plan", time_plot_png},
    {"steps_per_metre.png", "steps per metre", steps_per_metre_plot_png},
}};

/// A chart of one cell per kind (then "all") × scorer, from the summary's cells.
charts::Chart chart_of(const SuiteInfo& s, const std::vector<RunRow>& rows,
                       const std::function<charts::Range(const Cell&)>& range) {
  charts::Chart c;
  c.groups = kinds_of(rows);
  c.groups.push_back("all");
  c.series = labels_of(s);
  const auto m = cells(rows);
  const charts::Range none{NAN, NAN, NAN, NAN, NAN};
  for (const auto& kind : c.groups) {
    c.values.emplace_back();
    for (const auto& l : c.series) {
      const auto it = m.find({kind, l});
      c.values.back().push_back(it == m.end() ? none : range(it->second));
    }
  }
  return c;
}

/// Median, quartiles and range of `v` × `scale`; NaN for none.
charts::Range spread(const std::vector<double>& v, double scale) {
  if (v.empty()) return {NAN, NAN, NAN, NAN, NAN};
  return {scale * *std::min_element(v.begin(), v.end()), scale * quantile(v, 0.25),
          scale * median(v), scale * quantile(v, 0.75),
          scale * *std::max_element(v.begin(), v.end())};
}

constexpr const char* kBoxes = "box: quartiles; line: median; whiskers: smallest to largest";

}  // namespace

std::string success_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c = chart_of(s, rows, [](const Cell& cell) {
    if (cell.n == 0) return charts::Range{NAN, NAN, NAN, NAN, NAN};
    const Interval i = wilson_interval(cell.successes, cell.n);
    const double rate = 100.0 * cell.successes / cell.n;
    return charts::Range{100.0 * i.low, rate, rate, rate, 100.0 * i.high};
  });
  c.title = "Success rate per terrain kind and scorer, suite " + s.name;
  c.subtitle = "bar: runs that reached the goal; whisker: the 95 % Wilson score interval";
  c.y_label = "success [%]";
  c.style = charts::Style::kBars;
  c.y_min = 0.0;
  c.y_max = 100.0;
  return charts::chart_png(c);
}

std::string margin_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c =
      chart_of(s, rows, [](const Cell& cell) { return spread(cell.min_margin, 1e3); });
  c.title = "Smallest stability margin of each run, suite " + s.name;
  c.subtitle = std::string("runs that took a step; ") + kBoxes;
  c.y_label = "min margin [mm]";
  c.style = charts::Style::kBoxes;
  return charts::chart_png(c);
}

std::string time_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c = chart_of(s, rows, [](const Cell& cell) { return spread(cell.time_ms, 1.0); });
  c.title = "Planning time per run, suite " + s.name;
  c.subtitle = std::string("every run; ") + kBoxes + "; log scale";
  c.y_label = "time per plan [ms]";
  c.style = charts::Style::kBoxes;
  c.log_y = true;
  return charts::chart_png(c);
}

std::string steps_per_metre_plot_png(const SuiteInfo& s, const std::vector<RunRow>& rows) {
  charts::Chart c =
      chart_of(s, rows, [](const Cell& cell) { return spread(cell.steps_per_m, 1.0); });
  c.title = "Steps per metre of body path, suite " + s.name;
  c.subtitle = std::string("successful runs; ") + kBoxes;
  c.y_label = "steps per metre [1/m]";
  c.style = charts::Style::kBoxes;
  return charts::chart_png(c);
}

std::span<const ChartFile> chart_files() { return kCharts; }

}  // namespace footfall::bench
