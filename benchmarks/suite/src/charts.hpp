#pragma once
// The suite's charts, drawn with cairo (charts.cpp is the suite library's only
// file that includes it): one chart per measure, groups (terrain kinds, then
// "all") × series (scorers), each series in its scorer's colour.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "footfall/io/image.hpp"

namespace footfall::bench::charts {

/// One cell of a chart. Bars: `mid` is the bar, `low`–`high` its whisker.
/// Boxes: `q1`–`q3` the box, `mid` the median line, `low`–`high` the
/// whiskers. A NaN `mid` draws nothing (no run had a value).
struct Range {
  double low, q1, mid, q3, high;
};

enum class Style : std::uint8_t { kBars, kBoxes };

struct Chart {
  std::string title;                       ///< first line, bold
  std::string subtitle;                    ///< second line: what the marks mean
  std::string y_label;                     ///< with its unit, e.g. "time per plan [ms]"
  std::vector<std::string> groups;         ///< terrain kinds, then "all"
  std::vector<std::string> series;         ///< scorers, in the suite's order
  std::vector<std::vector<Range>> values;  ///< [group][series]
  Style style{Style::kBars};
  bool log_y{false};            ///< a logarithmic y axis (positive values only)
  std::optional<double> y_min;  ///< a fixed axis end; otherwise from the data
  std::optional<double> y_max;
};

struct Size {
  int width, height;
};

/// The canvas of a chart of `groups` groups and `series` series: every chart
/// of a suite has the same size.
Size chart_size(std::size_t groups, std::size_t series);

/// The colour of the suite's `index`-th scorer, the same in every chart.
io::Rgb scorer_colour(std::size_t index);

/// The chart as PNG (8-bit RGB); the same chart gives the same bytes.
/// @throws Error when cairo fails.
std::string chart_png(const Chart& chart);

}  // namespace footfall::bench::charts
