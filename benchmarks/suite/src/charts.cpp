// The suite's charts, drawn with cairo: the only file of footfall::bench that
// includes it. Text sizes, font and padding are the plan pictures'
// (footfall/io/cairo_text.hpp).

#include "charts.hpp"

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>

#include "footfall/error.hpp"
#include "footfall/io/cairo_text.hpp"

namespace footfall::bench::charts {

namespace {

// One colour per scorer, in the suite's order (Tableau's ten, which stay
// apart for the common colour-vision deficiencies in their first four).
constexpr std::array<io::Rgb, 10> kScorerColours{{{31, 119, 180},
                                                  {255, 127, 14},
                                                  {44, 160, 44},
                                                  {214, 39, 40},
                                                  {148, 103, 189},
                                                  {140, 86, 75},
                                                  {227, 119, 194},
                                                  {127, 127, 127},
                                                  {188, 189, 34},
                                                  {23, 190, 207}}};

using namespace io::cairo;  // the look every picture shares

// The layout [px]: fixed, so every chart of a suite has one size.
constexpr int kHeight = 440;
constexpr int kMinWidth = 720;
constexpr int kLeft = 84;                  // y label and tick labels
constexpr int kPlotTop = 72;               // title and subtitle above
constexpr int kPlotBottom = kHeight - 60;  // kind labels and the x label below
constexpr int kMinGroupWidth = 110;        // room for a kind's name
constexpr int kSlot = 20;                  // one scorer's mark and its gap
constexpr int kMark = 16;                  // a bar's or box's width
constexpr int kLegendGap = 24;
constexpr int kLegendWidth = 180;
constexpr double kLegendRow = 22.0;
constexpr int kSwatch = 14;
constexpr int kMinBox = 8;  // a box never thinner, so its colour shows

constexpr io::Rgb kBlack{0, 0, 0};
constexpr io::Rgb kGrid{225, 225, 225};
constexpr io::Rgb kGrey{60, 60, 60};

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error(std::string("suite chart: ") + what + ": " + cairo_status_to_string(status));
}

int group_width(std::size_t series) {
  return std::max(kMinGroupWidth, kSlot * static_cast<int>(series) + 30);
}

std::string general(double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

/// The y axis: its ends, the map from values to pixels and its ticks.
struct Axis {
  bool log{false};
  double lo{0.0}, hi{1.0};                            // in axis units: the value, or its log10
  std::vector<std::pair<double, std::string>> ticks;  // (value, label)

  double unit(double v) const {
    if (!log) return v;
    return v > 0.0 ? std::log10(v) : lo;
  }
  double pixel(double v) const {
    const double t = std::clamp((unit(v) - lo) / (hi - lo), 0.0, 1.0);
    return kPlotBottom - t * (kPlotBottom - kPlotTop);
  }
};

Axis make_axis(const Chart& c, bool& any) {
  double lo = INFINITY, hi = -INFINITY;
  any = false;
  for (const auto& group : c.values)
    for (const Range& r : group) {
      if (!std::isfinite(r.mid)) continue;
      any = true;
      for (double v : {r.low, r.q1, r.mid, r.q3, r.high})
        if (std::isfinite(v) && (!c.log_y || v > 0.0)) {
          lo = std::min(lo, v);
          hi = std::max(hi, v);
        }
    }
  Axis a;
  a.log = c.log_y;
  if (c.log_y) {
    if (!std::isfinite(lo)) lo = hi = 1.0;
    if (c.y_min) lo = *c.y_min;
    if (c.y_max) hi = *c.y_max;
    a.lo = std::floor(std::log10(lo) + 1e-9);
    a.hi = std::ceil(std::log10(hi) - 1e-9);
    if (a.hi <= a.lo) a.hi = a.lo + 1.0;
    const bool fine = a.hi - a.lo <= 2.0;
    for (double k = a.lo; k <= a.hi + 1e-9; k += 1.0)
      for (double m : {1.0, 2.0, 5.0}) {
        if (m != 1.0 && (!fine || k >= a.hi - 1e-9)) continue;
        const double v = m * std::pow(10.0, k);
        a.ticks.emplace_back(v, general(v));
      }
    return a;
  }
  if (!std::isfinite(lo)) lo = hi = 0.0;
  lo = c.y_min.value_or(std::min(lo, 0.0));
  hi = c.y_max.value_or(hi);
  if (!(hi - lo > 1e-12)) hi = lo + 1.0;
  const double step = nice_step((hi - lo) / 5.0);
  a.lo = c.y_min ? lo : std::floor(lo / step + 1e-9) * step;
  a.hi = c.y_max ? hi : std::ceil(hi / step - 1e-9) * step;
  const int decimals = std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
  for (double v = std::ceil(a.lo / step - 1e-9) * step; v <= a.hi + 1e-9 * step; v += step)
    a.ticks.emplace_back(v, fixed(v, decimals));
  return a;
}

/// A filled rectangle on whole pixels with a dark edge inside it.
void mark_rect(cairo_t* cr, double x0, double y0, double x1, double y1, const io::Rgb& colour) {
  x0 = std::round(x0);
  x1 = std::round(x1);
  y0 = std::round(y0);
  y1 = std::round(y1);
  if (y1 < y0) std::swap(y0, y1);
  cairo_rectangle(cr, x0, y0, x1 - x0, y1 - y0);
  set_colour(cr, colour);
  cairo_fill(cr);
  if (y1 - y0 >= 2.0) {
    cairo_rectangle(cr, x0 + 0.5, y0 + 0.5, x1 - x0 - 1.0, y1 - y0 - 1.0);
    set_colour(cr, kBlack);
    cairo_set_line_width(cr, 1.0);
    cairo_stroke(cr);
  }
}

/// A whisker from y0 to y1 at x, with caps.
void whisker(cairo_t* cr, double x, double y0, double y1) {
  if (!std::isfinite(y0) || !std::isfinite(y1)) return;
  x = std::round(x) + 0.5;
  y0 = std::round(y0) + 0.5;
  y1 = std::round(y1) + 0.5;
  cairo_move_to(cr, x, y0);
  cairo_line_to(cr, x, y1);
  for (double y : {y0, y1}) {
    cairo_move_to(cr, x - 4.0, y);
    cairo_line_to(cr, x + 4.0, y);
  }
  set_colour(cr, kBlack);
  cairo_set_line_width(cr, 1.0);
  cairo_stroke(cr);
}

void draw_mark(cairo_t* cr, const Chart& c, const Axis& a, const Range& r, double cx,
               const io::Rgb& colour) {
  const double x0 = cx - 0.5 * kMark, x1 = cx + 0.5 * kMark;
  if (c.style == Style::kBars) {
    const double base = a.pixel(a.log ? std::pow(10.0, a.lo) : std::clamp(0.0, a.lo, a.hi));
    mark_rect(cr, x0, base, x1, a.pixel(r.mid), colour);
    if (std::isfinite(r.low) && std::isfinite(r.high))
      whisker(cr, cx, a.pixel(r.low), a.pixel(r.high));
    return;
  }
  const double mid = std::round(a.pixel(r.mid));
  double top = a.pixel(std::isfinite(r.q3) ? r.q3 : r.mid);
  double bottom = a.pixel(std::isfinite(r.q1) ? r.q1 : r.mid);
  top = std::min(top, mid - 0.5 * kMinBox);
  bottom = std::max(bottom, mid + 0.5 * kMinBox);
  if (bottom > kPlotBottom) {  // a thin box at the axis' end stays inside the plot
    top -= bottom - kPlotBottom;
    bottom = kPlotBottom;
  }
  if (top < kPlotTop) {
    bottom += kPlotTop - top;
    top = kPlotTop;
  }
  if (std::isfinite(r.high)) whisker(cr, cx, a.pixel(r.high), top);
  if (std::isfinite(r.low)) whisker(cr, cx, bottom, a.pixel(r.low));
  mark_rect(cr, x0, top, x1, bottom, colour);
  cairo_move_to(cr, std::round(x0), mid);
  cairo_line_to(cr, std::round(x1), mid);
  set_colour(cr, kBlack);
  cairo_set_line_width(cr, 2.0);
  cairo_stroke(cr);
}

}  // namespace

Size chart_size(std::size_t groups, std::size_t series) {
  const int plot_w = static_cast<int>(groups) * group_width(series);
  return {std::max(kMinWidth, kLeft + plot_w + kLegendGap + kLegendWidth + static_cast<int>(kPad)),
          kHeight};
}

io::Rgb scorer_colour(std::size_t index) { return kScorerColours[index % kScorerColours.size()]; }

namespace {

/// Where the plot area ends on the right, and each group's width [px].
struct PlotArea {
  double right;
  int group_width;
};

void draw_titles(const Writer& w, const Chart& c, const Size& size) {
  w.text(kPad, kPad + kTitleSize, w.fit(c.title, kTitleSize, size.width - 2 * kPad, true),
         kTitleSize, true);
  w.text(kPad, kPad + kTitleSize + 8.0 + kTextSize,
         w.fit(c.subtitle, kTextSize, size.width - 2 * kPad), kTextSize, false, 0.0, kGrey);
}

/// The y ticks with their grid lines and labels, the zero line, and the
/// dashed line that sets "all" (the last group) apart from the kinds.
void draw_grid(cairo_t* cr, const Writer& w, const Chart& c, const Axis& axis,
               const PlotArea& plot) {
  cairo_set_line_width(cr, 1.0);
  for (const auto& [value, label] : axis.ticks) {
    const double y = std::round(axis.pixel(value)) + 0.5;
    cairo_move_to(cr, kLeft, y);
    cairo_line_to(cr, plot.right, y);
    set_colour(cr, kGrid);
    cairo_stroke(cr);
    cairo_move_to(cr, kLeft - 5.0, y);
    cairo_line_to(cr, kLeft, y);
    set_colour(cr, kBlack);
    cairo_stroke(cr);
    w.text(kLeft - 8.0, y + 0.35 * kTickSize, label, kTickSize, false, 1.0);
  }
  if (!axis.log && axis.lo < 0.0 && axis.hi > 0.0) {  // the zero line
    const double y = std::round(axis.pixel(0.0)) + 0.5;
    cairo_move_to(cr, kLeft, y);
    cairo_line_to(cr, plot.right, y);
    set_colour(cr, kGrey);
    cairo_stroke(cr);
  }
  if (c.groups.size() > 1 && c.groups.back() == "all") {
    const double x = plot.right - plot.group_width + 0.5;
    const double dash[] = {4.0, 3.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_move_to(cr, x, kPlotTop);
    cairo_line_to(cr, x, kPlotBottom);
    set_colour(cr, kGrey);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
}

/// Each group's marks, one slot per series, and the group's name under them.
void draw_groups(cairo_t* cr, const Writer& w, const Chart& c, const Axis& axis,
                 const PlotArea& plot) {
  const int gw = plot.group_width;
  const double slots = kSlot * static_cast<double>(c.series.size());
  for (std::size_t group = 0; group < c.groups.size(); ++group) {
    const double gx = kLeft + static_cast<double>(group) * gw;
    for (std::size_t series = 0; series < c.series.size(); ++series) {
      const Range& range = c.values[group][series];
      if (!std::isfinite(range.mid)) continue;
      const double cx = std::round(gx + 0.5 * (gw - slots) + (series + 0.5) * kSlot);
      draw_mark(cr, c, axis, range, cx, scorer_colour(series));
    }
    w.text(gx + 0.5 * gw, kPlotBottom + 8.0 + kTickSize,
           w.fit(c.groups[group], kTickSize, gw - 6.0), kTickSize, false, 0.5);
  }
}

/// The axes' lines and labels.
void draw_axes(cairo_t* cr, const Writer& w, const Chart& c, const PlotArea& plot) {
  cairo_set_line_width(cr, 1.0);
  set_colour(cr, kBlack);
  cairo_move_to(cr, kLeft - 0.5, kPlotTop);
  cairo_line_to(cr, kLeft - 0.5, kPlotBottom + 0.5);
  cairo_line_to(cr, plot.right, kPlotBottom + 0.5);
  cairo_stroke(cr);
  w.text(0.5 * (kLeft + plot.right), kHeight - kPad, "terrain kind", kTextSize, false, 0.5);
  w.vertical(kPad + 0.5 * kTextSize, 0.5 * (kPlotTop + kPlotBottom), c.y_label, kTextSize);
}

/// The legend: one colour per scorer.
void draw_legend(cairo_t* cr, const Writer& w, const Chart& c, const PlotArea& plot) {
  const double lx = plot.right + kLegendGap;
  w.text(lx, kPlotTop + kTextSize, "scorer", kTextSize, true);
  for (std::size_t series = 0; series < c.series.size(); ++series) {
    const double cy = kPlotTop + kTextSize + 8.0 + (series + 0.5) * kLegendRow;
    const double sy = std::round(cy - 0.5 * kSwatch);
    mark_rect(cr, lx, sy, lx + kSwatch, sy + kSwatch, scorer_colour(series));
    w.text(lx + kSwatch + 8.0, cy + 0.35 * kTextSize,
           w.fit(c.series[series], kTextSize, kLegendWidth - kSwatch - 8.0), kTextSize);
  }
}

}  // namespace

std::string chart_png(const Chart& c) {
  FOOTFALL_CHECK(c.values.size() == c.groups.size(), c.values.size(), c.groups.size());
  for (const auto& g : c.values) FOOTFALL_CHECK(g.size() == c.series.size(), g.size());
  const Size size = chart_size(c.groups.size(), c.series.size());
  const int gw = group_width(c.series.size());
  const PlotArea plot{kLeft + static_cast<double>(c.groups.size()) * gw, gw};

  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, size.width, size.height));
  check(cairo_surface_status(surface.get()), "surface");
  {
    Context context(cairo_create(surface.get()));
    cairo_t* cr = context.get();
    set_font_options(cr);
    const Writer w(cr);
    cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
    cairo_paint(cr);
    draw_titles(w, c, size);
    bool any = false;
    const Axis axis = make_axis(c, any);
    draw_grid(cr, w, c, axis, plot);
    draw_groups(cr, w, c, axis, plot);
    if (!any)
      w.text(0.5 * (kLeft + plot.right), 0.5 * (kPlotTop + kPlotBottom), "no runs with a value",
             kTextSize, false, 0.5, kGrey);
    draw_axes(cr, w, c, plot);
    draw_legend(cr, w, c, plot);
    check(cairo_status(cr), "drawing");
  }
  std::string png;
  check(cairo_surface_write_to_png_stream(surface.get(), append_bytes, &png), "PNG");
  return png;
}

}  // namespace footfall::bench::charts
