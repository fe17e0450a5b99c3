#pragma once
// The plan picture's parts (private to plan_drawing*.cpp): the layout
// measured before drawing, the legend, and the drawing steps.

#include <cairo.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "footfall/io/cairo_text.hpp"
#include "footfall/planners/plan_drawing.hpp"

namespace footfall::planners::drawing {

using namespace io::cairo;  // the look every picture shares

inline constexpr int kMaxCanvasSide = 16384;
inline constexpr double kLegendRow = 22.0;
inline constexpr double kSwatch = 22.0;

/// @throws Error naming `what` when cairo reports a failure.
void check(cairo_status_t status, const char* what);

/// The decimals a tick label needs for ticks `step` apart.
[[nodiscard]] int decimals_for(double step);

/// Cairo's coordinates are 24.8 fixed point: far-off points are pulled in.
[[nodiscard]] inline double safe(double v) { return std::clamp(v, -1e6, 1e6); }

enum class SwatchKind : std::uint8_t {
  kDisc,
  kLine,
  kTriangle,
  kStart,
  kRequestedStart,
  kGoal,
  kCell,
  kScaleBar
};

struct LegendEntry {
  SwatchKind kind;
  io::Rgb colour;
  std::string text;
  double swatch_width{kSwatch};
};

/// Everything measured before drawing: the canvas, the map's place, the legend's rows.
struct Layout {
  double ppm{1.0};                    // pixels per metre
  double mx{0}, my{0}, mw{1}, mh{1};  // the map rectangle
  double width{1}, height{1};
  double lo{0}, span{1};  // the colour bar's heights [m]
  double legend_top{0};
  std::vector<std::vector<std::size_t>> legend_rows;
  std::string title, subtitle;
  GridGeometry g{};

  PlanPictureFrame frame{};  // the same numbers, as the header gives them

  double px(double x) const { return safe(frame.to_pixel({x, g.origin_W.y()}).x()); }
  double py(double y) const { return safe(frame.to_pixel({g.origin_W.x(), y}).y()); }
};

/// The layout, measured on a scratch surface before anything is drawn
/// (plan_drawing_layout.cpp). @throws Error for options out of range, a
/// request without a map or a canvas over kMaxCanvasSide a side.
[[nodiscard]] Layout measure(const PlanRequest& q, const PlanResult& plan,
                             const PlanPictureOptions& o, std::vector<LegendEntry>& legend);

/// The map, the support triangles, paths, footsteps, start and goal, inside
/// the map rectangle (plan_drawing_world.cpp).
void draw_world(cairo_t* cr, const FootholdMap& map, const PlanRequest& q, const PlanResult& plan,
                const PlanPictureOptions& o, const Layout& L);

/// The start arrow (filled: where the walk began; dashed: the requested start).
void start_arrow(cairo_t* cr, double x, double y, double yaw, bool filled);
/// The goal disc and, when it shows, the tolerance circle.
void goal_marker(cairo_t* cr, double x, double y, double tolerance_px);

/// Around the map (plan_drawing_frame.cpp): the axes, the colour bar and the legend.
void draw_axes(cairo_t* cr, const Writer& w, const Layout& L);
void draw_colour_bar(cairo_t* cr, const Writer& w, const Layout& L);
void draw_legend(cairo_t* cr, const Writer& w, const Layout& L,
                 const std::vector<LegendEntry>& legend);

}  // namespace footfall::planners::drawing
