// The plan picture, drawn with cairo: the only file that includes its headers.

#include "footfall/planners/plan_drawing.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/io/cairo_text.hpp"
#include "footfall/io/markup.hpp"
#include "footfall/name_table.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<PictureFormat, 2> kFormats{"picture format", {"png", "svg"}};

constexpr std::array<io::Rgb, 4> kLegColours{
    {{230, 40, 40}, {40, 90, 230}, {255, 150, 0}, {0, 200, 220}}};  // LF, RF, LH, RH

// Per FootholdReason: kValid (unused), no support, too steep, too rough, near edge.
constexpr std::array<io::Rgb, 5> kReasonColours{
    {{0, 0, 0}, {25, 25, 25}, {150, 10, 20}, {255, 130, 185}, {200, 200, 200}}};

// An invalid cell keeps this much of its height colour under the reason's tint.
constexpr double kHeightUnderTint = 0.3;

constexpr int kMaxCanvasSide = 16384;
using namespace io::cairo;  // the look every picture shares
constexpr double kLegendRow = 22.0;
constexpr double kSwatch = 22.0;

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error(std::string("plan picture: ") + what + ": " + cairo_status_to_string(status));
}

/// 1, 2 or 5 × 10^k: the largest not above `raw`.
double nice_below(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {5.0, 2.0, 1.0})
    if (m * mag <= raw * (1.0 + 1e-9)) return m * mag;
  return mag;
}

int decimals_for(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

// Cairo's coordinates are 24.8 fixed point: far-off points are pulled in.
double safe(double v) { return std::clamp(v, -1e6, 1e6); }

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

bool finite2(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

std::string point_text(const Eigen::Vector2d& p) {
  std::string s = "(";
  s += fixed(p.x(), 2);
  s += ", ";
  s += fixed(p.y(), 2);
  s += ")";
  return s;
}

std::string reason_label(FootholdReason r) {
  std::string s(to_string(r));
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

/// The walk's start: where it began (moved within the re-place radius, or the request's).
Eigen::Vector3d walk_start(const PlanRequest& q, const PlanResult& plan) {
  return plan.start_replaced ? plan.start : q.start;
}

std::vector<LegendEntry> legend_entries(const PlanRequest& q, const PlanResult& plan,
                                        const PlanPictureOptions& o, double scale_m, double ppm) {
  std::vector<LegendEntry> e;
  for (Leg leg : kLegs)
    e.push_back({SwatchKind::kDisc, leg_colour(leg), std::string(to_string(leg))});
  const PictureColours& c = kPictureColours;
  e.push_back({SwatchKind::kLine, c.body_path, "body path"});
  e.push_back({SwatchKind::kLine, c.com_track, "COM track"});
  if (o.triangles_every > 0)
    e.push_back({SwatchKind::kTriangle, c.support_triangle,
                 o.triangles_every == 1
                     ? std::string("support triangle")
                     : "support triangle (1 in " + std::to_string(o.triangles_every) + ")"});
  e.push_back({SwatchKind::kStart, c.start, plan.start_replaced ? "start (moved)" : "start"});
  if (plan.start_replaced) e.push_back({SwatchKind::kRequestedStart, c.start, "requested start"});
  e.push_back(
      {SwatchKind::kGoal, c.goal, "goal (" + fixed(q.goal_tolerance_m, 2) + " m tolerance)"});
  for (std::size_t r = 1; r < kReasonColours.size(); ++r) {
    const auto reason = static_cast<FootholdReason>(r);
    e.push_back({SwatchKind::kCell, foothold_reason_colour(reason), reason_label(reason)});
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g m", scale_m);
  e.push_back({SwatchKind::kScaleBar, {0, 0, 0}, buf, scale_m * ppm});
  return e;
}

std::string title_of(const PlanResult& plan, const PlanPictureOptions& o) {
  std::string t = o.label.empty() ? std::string() : o.label + ": ";
  t += to_string(plan.status);
  if (plan.cause != FailureCause::kNone) t += " (" + std::string(to_string(plan.cause)) + ")";
  t += ", " + std::to_string(plan.steps) + " steps";
  if (std::isfinite(plan.distance_to_goal_m))
    t += ", " + fixed(plan.distance_to_goal_m, 2) + " m to the goal";
  return t;
}

std::string subtitle_of(const PlanRequest& q, const PlanResult& plan, const GridGeometry& g) {
  const auto on_map = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d hi = g.max_W();
    return p.x() >= g.origin_W.x() && p.y() >= g.origin_W.y() && p.x() <= hi.x() && p.y() <= hi.y();
  };
  const Eigen::Vector2d start = q.start.head<2>();
  std::string s =
      "start " + point_text(start) + " yaw " + fixed(q.start.z() * 180.0 / M_PI, 0) + " deg";
  if (!on_map(start)) s += " (off the map)";
  if (plan.start_replaced) s += ", moved to " + point_text(plan.start.head<2>());
  s += " -> goal " + point_text(q.goal);
  if (!on_map(q.goal)) s += " (off the map)";
  if (!plan.message.empty()) s += "; " + plan.message;
  return s;
}

Layout make_layout(const Writer& w, const FootholdMap& map, const PlanRequest& q,
                   const PlanResult& plan, const PlanPictureOptions& o,
                   std::vector<LegendEntry>& legend) {
  Layout L;
  L.g = map.geometry();
  const Eigen::Vector2d size = L.g.max_W() - L.g.origin_W;
  L.ppm = o.map_pixels / std::max(size.x(), size.y());
  L.mw = std::max(1.0, std::round(size.x() * L.ppm));
  L.mh = std::max(1.0, std::round(size.y() * L.ppm));

  const Eigen::Vector2d range = map.height_range();
  L.lo = std::isfinite(range[0]) ? range[0] : 0.0;
  L.span = std::isfinite(range[1]) ? range[1] - L.lo : 0.0;
  if (!(L.span > 1e-6)) {  // flat: a band around the one height, its colour in the middle
    L.lo -= 0.05;
    L.span = 0.1;
  }

  // Left: the y label and the widest tick label.
  const double ystep = nice_step(size.y() / std::max(2.0, L.mh / 60.0));
  double tick_w = 0.0;
  for (double v = std::ceil(L.g.origin_W.y() / ystep) * ystep; v <= L.g.max_W().y() + 1e-9;
       v += ystep)
    tick_w = std::max(tick_w, w.width(fixed(v, decimals_for(ystep)), kTickSize));
  L.mx = std::round(kPad + kTextSize + 8.0 + tick_w + 8.0);
  L.my = std::round(kPad + kTitleSize + 8.0 + kTextSize + 14.0);

  // Right: the colour bar, its tick labels and its label.
  const double hstep = nice_step(L.span / std::max(2.0, L.mh / 50.0));
  double htick_w = 0.0;
  for (double v = std::ceil(L.lo / hstep) * hstep; v <= L.lo + L.span + 1e-9; v += hstep)
    htick_w = std::max(htick_w, w.width(fixed(v, decimals_for(hstep)), kTickSize));
  const double right = 24.0 + 18.0 + 8.0 + htick_w + 10.0 + kTextSize + kPad;
  L.width = std::max(640.0, std::round(L.mx + L.mw + right));

  L.title = title_of(plan, o);
  L.subtitle = subtitle_of(q, plan, L.g);

  // The legend flows in rows under the x axis.
  const double scale_m = nice_below(0.25 * L.mw / L.ppm);
  legend = legend_entries(q, plan, o, scale_m, L.ppm);
  L.legend_top = L.my + L.mh + 12.0 + kTickSize + 8.0 + kTextSize + 16.0;
  const double x0 = L.mx, x1 = L.width - kPad;
  double x = x0;
  L.legend_rows.emplace_back();
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const double ew = legend[k].swatch_width + 6.0 + w.width(legend[k].text, kTextSize) + 18.0;
    if (x > x0 && x + ew > x1) {
      L.legend_rows.emplace_back();
      x = x0;
    }
    L.legend_rows.back().push_back(k);
    x += ew;
  }
  L.height = std::round(L.legend_top + L.legend_rows.size() * kLegendRow + kPad);
  L.frame = {.width = static_cast<int>(L.width),
             .height = static_cast<int>(L.height),
             .map_left = L.mx,
             .map_top = L.my,
             .map_width = L.mw,
             .map_height = L.mh,
             .pixels_per_m = L.ppm,
             .origin_W = L.g.origin_W};
  if (L.width > kMaxCanvasSide || L.height > kMaxCanvasSide)
    throw Error("plan picture: " + fixed(L.width, 0) + " x " + fixed(L.height, 0) +
                " pixels is over the limit of " + std::to_string(kMaxCanvasSide) +
                " a side (map_pixels " + std::to_string(o.map_pixels) + ")");
  return L;
}

/// The map as an image: one pixel per cell (fewer when cells are finer than pixels).
Surface map_raster(const FootholdMap& map, const Layout& L) {
  const GridGeometry& g = L.g;
  const int rw = std::min(g.nx, static_cast<int>(L.mw)),
            rh = std::min(g.ny, static_cast<int>(L.mh));
  Surface s(cairo_image_surface_create(CAIRO_FORMAT_RGB24, rw, rh));
  check(cairo_surface_status(s.get()), "map raster");
  cairo_surface_flush(s.get());
  unsigned char* data = cairo_image_surface_get_data(s.get());
  const int stride = cairo_image_surface_get_stride(s.get());
  const Eigen::Vector2d size = g.max_W() - g.origin_W;
  for (int r = 0; r < rh; ++r) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
    const double y = g.origin_W.y() + (rh - r - 0.5) / rh * size.y();
    for (int c = 0; c < rw; ++c) {
      const double x = g.origin_W.x() + (c + 0.5) / rw * size.x();
      const FootholdCell* cell = map.at(x, y);
      io::Rgb colour = foothold_reason_colour(FootholdReason::kNoSupport);
      if (cell != nullptr && cell->reason != FootholdReason::kNoSupport) {
        const io::Rgb h = std::isfinite(cell->height_m)
                              ? io::colour_map((cell->height_m - L.lo) / L.span)
                              : io::Rgb{0, 0, 0};
        if (cell->valid()) {
          colour = h;
        } else {
          const io::Rgb tint = foothold_reason_colour(cell->reason);
          for (int i = 0; i < 3; ++i)
            colour[i] = static_cast<std::uint8_t>(
                std::lround(kHeightUnderTint * h[i] + (1.0 - kHeightUnderTint) * tint[i]));
        }
      }
      row[c] = (std::uint32_t{colour[0]} << 16U) | (std::uint32_t{colour[1]} << 8U) | colour[2];
    }
  }
  cairo_surface_mark_dirty(s.get());
  return s;
}

void start_arrow(cairo_t* cr, double x, double y, double yaw, bool filled) {
  const double len = 18.0, half = 7.0;
  const double c = std::cos(yaw), s = -std::sin(yaw);  // pixels: y down
  cairo_new_path(cr);
  cairo_move_to(cr, x + len * 0.6 * c, y + len * 0.6 * s);
  cairo_line_to(cr, x - len * 0.4 * c - half * s, y - len * 0.4 * s + half * c);
  cairo_line_to(cr, x - len * 0.4 * c + half * s, y - len * 0.4 * s - half * c);
  cairo_close_path(cr);
  if (filled) {
    set_colour(cr, kPictureColours.start);
    cairo_fill_preserve(cr);
    set_colour(cr, {0, 0, 0});
    cairo_set_line_width(cr, 1.5);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  } else {
    set_colour(cr, {0, 0, 0});
    cairo_set_line_width(cr, 1.5);
    const double dash[] = {3.0, 2.0};
    cairo_set_dash(cr, dash, 2, 0.0);
  }
  cairo_stroke(cr);
  cairo_set_dash(cr, nullptr, 0, 0.0);
}

void goal_marker(cairo_t* cr, double x, double y, double tolerance_px) {
  cairo_new_path(cr);
  if (tolerance_px > 8.0) {
    cairo_arc(cr, x, y, std::min(tolerance_px, 1e5), 0.0, 2 * M_PI);
    const double dash[] = {6.0, 4.0};
    cairo_set_dash(cr, dash, 2, 0.0);
    cairo_set_line_width(cr, 3.5);
    set_colour(cr, {0, 0, 0}, 0.5);
    cairo_stroke_preserve(cr);
    cairo_set_line_width(cr, 2.0);
    set_colour(cr, kPictureColours.goal);
    cairo_stroke(cr);
    cairo_set_dash(cr, nullptr, 0, 0.0);
  }
  cairo_new_sub_path(cr);
  cairo_arc(cr, x, y, 7.0, 0.0, 2 * M_PI);
  set_colour(cr, kPictureColours.goal);
  cairo_fill_preserve(cr);
  set_colour(cr, {0, 0, 0});
  cairo_set_line_width(cr, 1.5);
  cairo_stroke(cr);
}

void swatch(cairo_t* cr, const LegendEntry& e, double x, double cy) {
  cairo_new_path(cr);  // the text before leaves a current point
  cairo_set_line_width(cr, 1.0);
  switch (e.kind) {
    case SwatchKind::kDisc:
      cairo_arc(cr, x + 0.5 * kSwatch, cy, 5.0, 0.0, 2 * M_PI);
      set_colour(cr, e.colour);
      cairo_fill_preserve(cr);
      set_colour(cr, {0, 0, 0});
      cairo_stroke(cr);
      break;
    case SwatchKind::kLine:
      cairo_move_to(cr, x, cy);
      cairo_line_to(cr, x + kSwatch, cy);
      if (e.colour == kPictureColours.body_path) {  // a white line needs its dark casing
        cairo_set_line_width(cr, 5.0);
        set_colour(cr, {0, 0, 0}, 0.6);
        cairo_stroke_preserve(cr);
        cairo_set_line_width(cr, 3.0);
      } else {
        cairo_set_line_width(cr, 1.5);
      }
      set_colour(cr, e.colour);
      cairo_stroke(cr);
      break;
    case SwatchKind::kTriangle:
      cairo_move_to(cr, x + 2, cy + 6);
      cairo_line_to(cr, x + kSwatch - 2, cy + 6);
      cairo_line_to(cr, x + 0.5 * kSwatch, cy - 7);
      cairo_close_path(cr);
      set_colour(cr, {120, 120, 120});
      cairo_stroke(cr);
      break;
    case SwatchKind::kStart:
    case SwatchKind::kRequestedStart:
      start_arrow(cr, x + 0.5 * kSwatch, cy, 0.0, e.kind == SwatchKind::kStart);
      break;
    case SwatchKind::kGoal:
      goal_marker(cr, x + 0.5 * kSwatch, cy, 0.0);
      break;
    case SwatchKind::kCell:
      cairo_rectangle(cr, x + 3, cy - 7, kSwatch - 6, 14);
      set_colour(cr, e.colour);
      cairo_fill_preserve(cr);
      set_colour(cr, {0, 0, 0});
      cairo_stroke(cr);
      break;
    case SwatchKind::kScaleBar:
      cairo_rectangle(cr, x, cy - 2, e.swatch_width, 4);
      set_colour(cr, {0, 0, 0});
      cairo_fill(cr);
      cairo_move_to(cr, x + 0.5, cy - 6);
      cairo_line_to(cr, x + 0.5, cy + 6);
      cairo_move_to(cr, x + e.swatch_width - 0.5, cy - 6);
      cairo_line_to(cr, x + e.swatch_width - 0.5, cy + 6);
      cairo_stroke(cr);
      break;
  }
}

void draw_world(cairo_t* cr, const FootholdMap& map, const PlanRequest& q, const PlanResult& plan,
                const PlanPictureOptions& o, const Layout& L) {
  cairo_save(cr);
  cairo_rectangle(cr, L.mx, L.my, L.mw, L.mh);
  cairo_clip(cr);
  {
    const Surface raster = map_raster(map, L);
    cairo_save(cr);
    cairo_translate(cr, L.mx, L.my);
    cairo_scale(cr, L.mw / cairo_image_surface_get_width(raster.get()),
                L.mh / cairo_image_surface_get_height(raster.get()));
    cairo_set_source_surface(cr, raster.get(), 0, 0);
    cairo_pattern_set_filter(cairo_get_source(cr), CAIRO_FILTER_NEAREST);
    cairo_paint(cr);
    cairo_restore(cr);
  }
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  const auto polyline = [&](const auto& points, auto xy) {
    bool open = false;
    for (const auto& p : points) {
      const auto [x, y] = xy(p);
      if (!finite2(x, y)) {
        open = false;
        continue;
      }
      if (open)
        cairo_line_to(cr, L.px(x), L.py(y));
      else
        cairo_move_to(cr, L.px(x), L.py(y));
      open = true;
    }
  };
  if (o.triangles_every > 0) {
    for (std::size_t k = 0; k < plan.support_triangles.size();
         k += static_cast<std::size_t>(o.triangles_every)) {
      const auto& t = plan.support_triangles[k];
      polyline(std::array<Eigen::Vector2d, 4>{t[0], t[1], t[2], t[0]},
               [](const Eigen::Vector2d& p) {
                 return std::pair{p.x(), p.y()};
               });
    }
    cairo_set_line_width(cr, 1.0);
    set_colour(cr, kPictureColours.support_triangle);
    cairo_stroke(cr);
  }
  polyline(plan.body_path, [](const Eigen::Vector2d& p) { return std::pair{p.x(), p.y()}; });
  cairo_set_line_width(cr, 5.0);
  set_colour(cr, {0, 0, 0}, 0.6);
  cairo_stroke_preserve(cr);
  cairo_set_line_width(cr, 3.0);
  set_colour(cr, kPictureColours.body_path);
  cairo_stroke(cr);
  polyline(plan.com_track, [](const Eigen::Vector3d& p) { return std::pair{p.x(), p.y()}; });
  cairo_set_line_width(cr, 1.5);
  set_colour(cr, kPictureColours.com_track);
  cairo_stroke(cr);

  const double r = std::max(3.5, map.options().foot_radius_m * L.ppm);
  cairo_set_line_width(cr, 1.0);
  for (const Footstep& f : plan.footsteps) {
    if (!finite2(f.position_W.x(), f.position_W.y())) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, L.px(f.position_W.x()), L.py(f.position_W.y()), r, 0.0, 2 * M_PI);
    set_colour(cr, leg_colour(f.leg));
    cairo_fill_preserve(cr);
    set_colour(cr, {0, 0, 0});
    cairo_stroke(cr);
  }

  if (plan.start_replaced && finite2(q.start.x(), q.start.y()) && std::isfinite(q.start.z()))
    start_arrow(cr, L.px(q.start.x()), L.py(q.start.y()), q.start.z(), false);
  const Eigen::Vector3d s = walk_start(q, plan);
  if (finite2(s.x(), s.y()) && std::isfinite(s.z()))
    start_arrow(cr, L.px(s.x()), L.py(s.y()), s.z(), true);
  if (finite2(q.goal.x(), q.goal.y()))
    goal_marker(cr, L.px(q.goal.x()), L.py(q.goal.y()),
                std::isfinite(q.goal_tolerance_m) ? q.goal_tolerance_m * L.ppm : 0.0);
  cairo_restore(cr);
}

void draw_axes(cairo_t* cr, const Writer& w, const Layout& L) {
  set_colour(cr, {0, 0, 0});
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, L.mx - 0.5, L.my - 0.5, L.mw + 1.0, L.mh + 1.0);
  cairo_stroke(cr);
  const GridGeometry& g = L.g;
  const double xstep = nice_step((g.max_W().x() - g.origin_W.x()) / std::max(2.0, L.mw / 90.0));
  const double ystep = nice_step((g.max_W().y() - g.origin_W.y()) / std::max(2.0, L.mh / 60.0));
  for (double v = std::ceil(g.origin_W.x() / xstep) * xstep; v <= g.max_W().x() + 1e-9;
       v += xstep) {
    const double x = std::round(L.px(v)) + 0.5;
    cairo_move_to(cr, x, L.my + L.mh);
    cairo_line_to(cr, x, L.my + L.mh + 6.0);
    w.text(x, L.my + L.mh + 8.0 + kTickSize, fixed(v, decimals_for(xstep)), kTickSize, false, 0.5);
  }
  for (double v = std::ceil(g.origin_W.y() / ystep) * ystep; v <= g.max_W().y() + 1e-9;
       v += ystep) {
    const double y = std::round(L.py(v)) + 0.5;
    cairo_move_to(cr, L.mx, y);
    cairo_line_to(cr, L.mx - 6.0, y);
    w.text(L.mx - 9.0, y + 0.35 * kTickSize, fixed(v, decimals_for(ystep)), kTickSize, false, 1.0);
  }
  cairo_stroke(cr);
  w.text(L.mx + 0.5 * L.mw, L.my + L.mh + 12.0 + kTickSize + 6.0 + kTextSize, "x [m]", kTextSize,
         false, 0.5);
  w.vertical(kPad + 0.5 * kTextSize, L.my + 0.5 * L.mh, "y [m]", kTextSize);
}

void draw_colour_bar(cairo_t* cr, const Writer& w, const Layout& L) {
  const double x = L.mx + L.mw + 24.0, bw = 18.0;
  cairo_pattern_t* grad = cairo_pattern_create_linear(0.0, L.my + L.mh, 0.0, L.my);
  for (int k = 0; k <= 16; ++k) {
    const io::Rgb c = io::colour_map(k / 16.0);
    cairo_pattern_add_color_stop_rgb(grad, k / 16.0, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0);
  }
  cairo_rectangle(cr, x, L.my, bw, L.mh);
  cairo_set_source(cr, grad);
  cairo_fill(cr);
  cairo_pattern_destroy(grad);
  set_colour(cr, {0, 0, 0});
  cairo_set_line_width(cr, 1.0);
  cairo_rectangle(cr, x - 0.5, L.my - 0.5, bw + 1.0, L.mh + 1.0);
  const double step = nice_step(L.span / std::max(2.0, L.mh / 50.0));
  double label_w = 0.0;
  for (double v = std::ceil(L.lo / step) * step; v <= L.lo + L.span + 1e-9; v += step) {
    const double y = std::round(L.my + L.mh - (v - L.lo) / L.span * L.mh) + 0.5;
    cairo_move_to(cr, x + bw, y);
    cairo_line_to(cr, x + bw + 5.0, y);
    const std::string s = fixed(v, decimals_for(step));
    label_w = std::max(label_w, w.width(s, kTickSize));
    w.text(x + bw + 8.0, y + 0.35 * kTickSize, s, kTickSize);
  }
  cairo_stroke(cr);
  w.vertical(x + bw + 8.0 + label_w + 10.0 + 0.5 * kTextSize, L.my + 0.5 * L.mh, "height [m]",
             kTextSize);
}

void draw_legend(cairo_t* cr, const Writer& w, const Layout& L,
                 const std::vector<LegendEntry>& legend) {
  double y = L.legend_top + 0.5 * kLegendRow;
  for (const auto& row : L.legend_rows) {
    double x = L.mx;
    for (std::size_t k : row) {
      const LegendEntry& e = legend[k];
      swatch(cr, e, x, y);
      w.text(x + e.swatch_width + 6.0, y + 0.35 * kTextSize, e.text, kTextSize);
      x += e.swatch_width + 6.0 + w.width(e.text, kTextSize) + 18.0;
    }
    y += kLegendRow;
  }
}

/// Cairo draws SVG text as glyph outlines: the words go into <title> and
/// <desc> right after the opening <svg> tag, for search, screen readers and
/// tests. The map image is marked to be scaled without smoothing.
void add_svg_words(std::string& svg, const Layout& L, const std::vector<LegendEntry>& legend) {
  const std::size_t open = svg.find("<svg");
  const std::size_t end = open == std::string::npos ? open : svg.find('>', open);
  if (end == std::string::npos) throw Error("plan picture: cairo wrote no <svg> element");
  std::string desc = L.subtitle + "\nx [m], y [m]; height [m] from " + fixed(L.lo, 3) + " to " +
                     fixed(L.lo + L.span, 3) + "\nlegend:";
  for (const LegendEntry& e : legend)
    desc += (e.kind == SwatchKind::kScaleBar ? "\nscale bar: " : "\n  ") + e.text;
  // The map's cells are data: a viewer must not blur them when it scales the image.
  for (std::size_t k = svg.find("<image "); k != std::string::npos; k = svg.find("<image ", k + 1))
    svg.insert(k + 7, "style=\"image-rendering:optimizeSpeed;image-rendering:pixelated\" ");
  svg.insert(end + 1, "\n<title>" + io::markup_escaped(L.title) + "</title>\n<desc>" +
                          io::markup_escaped(desc) + "</desc>");
}

/// The layout, measured on a scratch surface before anything is drawn.
Layout measure(const PlanRequest& q, const PlanResult& plan, const PlanPictureOptions& o,
               std::vector<LegendEntry>& legend) {
  o.validate();
  if (!q.map || q.map->empty()) throw Error("plan picture: the request has no map");
  Surface scratch(cairo_image_surface_create(CAIRO_FORMAT_RGB24, 1, 1));
  check(cairo_surface_status(scratch.get()), "scratch surface");
  Context cr(cairo_create(scratch.get()));
  set_font_options(cr.get());
  return make_layout(Writer(cr.get()), *q.map, q, plan, o, legend);
}

}  // namespace

PlanPictureFrame plan_picture_frame(const PlanRequest& request, const PlanResult& plan,
                                    const PlanPictureOptions& options) {
  std::vector<LegendEntry> legend;
  return measure(request, plan, options, legend).frame;
}

std::string_view to_string(PictureFormat format) { return kFormats.name(format); }

PictureFormat picture_format_from_path(std::string_view path) {
  const std::size_t dot = path.rfind('.');
  const std::size_t slash = path.find_last_of('/');
  std::string ext =
      dot == std::string_view::npos || (slash != std::string_view::npos && dot < slash)
          ? std::string()
          : std::string(path.substr(dot + 1));
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (std::size_t k = 0; k < kFormats.names.size(); ++k)
    if (ext == kFormats.names[k]) return static_cast<PictureFormat>(k);
  throw Error("picture '" + printable(path) + "': the name must end in .png or .svg");
}

io::Rgb leg_colour(Leg leg) { return kLegColours[static_cast<std::size_t>(index(leg))]; }

io::Rgb foothold_reason_colour(FootholdReason reason) {
  return kReasonColours[static_cast<std::size_t>(reason)];
}

void PlanPictureOptions::validate() const {
  if (map_pixels < 64 || map_pixels > 8000)
    throw Error("plan picture: map_pixels " + std::to_string(map_pixels) + " is outside 64..8000");
  if (triangles_every < 0)
    throw Error("plan picture: triangles_every " + std::to_string(triangles_every) +
                " is negative");
}

std::string draw_plan(const PlanRequest& q, const PlanResult& plan, PictureFormat format,
                      const PlanPictureOptions& o) {
  std::vector<LegendEntry> legend;
  const Layout L = measure(q, plan, o, legend);
  const FootholdMap& map = *q.map;

  std::string svg;
  Surface surface(format == PictureFormat::kPng
                      ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(L.width),
                                                   static_cast<int>(L.height))
                      : cairo_svg_surface_create_for_stream(append_bytes, &svg, L.width, L.height));
  check(cairo_surface_status(surface.get()), "surface");
  if (format == PictureFormat::kSvg)
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
  {
    Context cr(cairo_create(surface.get()));
    cairo_t* c = cr.get();
    set_font_options(c);
    const Writer w(c);
    cairo_set_source_rgb(c, 1.0, 1.0, 1.0);
    cairo_paint(c);
    draw_world(c, map, q, plan, o, L);
    draw_axes(c, w, L);
    draw_colour_bar(c, w, L);
    draw_legend(c, w, L, legend);
    w.text(kPad, kPad + kTitleSize, w.fit(L.title, kTitleSize, L.width - 2 * kPad, true),
           kTitleSize, true);
    w.text(kPad, kPad + kTitleSize + 8.0 + kTextSize,
           w.fit(L.subtitle, kTextSize, L.width - 2 * kPad), kTextSize, false, 0.0, {60, 60, 60});
    check(cairo_status(c), "drawing");
  }
  if (format == PictureFormat::kSvg) {
    cairo_surface_finish(surface.get());
    check(cairo_surface_status(surface.get()), "SVG");
    add_svg_words(svg, L, legend);
    return svg;
  }
  std::string png;
  check(cairo_surface_write_to_png_stream(surface.get(), append_bytes, &png), "PNG");
  return png;
}

void write_plan_picture(const std::string& path, PictureFormat format, const PlanRequest& request,
                        const PlanResult& plan, const PlanPictureOptions& options) {
  io::write_file_atomic(path, draw_plan(request, plan, format, options));
}

}  // namespace footfall::planners
