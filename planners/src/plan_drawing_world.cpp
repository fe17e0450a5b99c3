// The plan picture's map rectangle: the terrain raster, support triangles,
// body path, COM track, footsteps, start and goal.

#include <algorithm>
#include <array>
#include <cmath>

#include "plan_drawing_layout.hpp"

namespace footfall::planners::drawing {

namespace {

// An invalid cell keeps this much of its height colour under the reason's tint.
constexpr double kHeightUnderTint = 0.3;

bool finite2(double x, double y) { return std::isfinite(x) && std::isfinite(y); }

/// The walk's start: where it began (moved within the re-place radius, or the request's).
Eigen::Vector3d walk_start(const PlanRequest& q, const PlanResult& plan) {
  return plan.start_replaced ? plan.start : q.start;
}

/// A cell's colour: its height's, under its reason's tint when it is invalid.
io::Rgb cell_colour(const FootholdCell* cell, const Layout& L) {
  if (cell == nullptr || cell->reason == FootholdReason::kNoSupport)
    return foothold_reason_colour(FootholdReason::kNoSupport);
  const io::Rgb height = std::isfinite(cell->height_m)
                             ? io::colour_map((cell->height_m - L.lo) / L.span)
                             : io::Rgb{0, 0, 0};
  if (cell->valid()) return height;
  const io::Rgb tint = foothold_reason_colour(cell->reason);
  io::Rgb colour;
  for (int i = 0; i < 3; ++i)
    colour[i] = static_cast<std::uint8_t>(
        std::lround(kHeightUnderTint * height[i] + (1.0 - kHeightUnderTint) * tint[i]));
  return colour;
}

/// The map as an image: one pixel per cell (fewer when cells are finer than pixels).
Surface map_raster(const FootholdMap& map, const Layout& L) {
  const GridGeometry& g = L.g;
  const int columns = std::min(g.nx, static_cast<int>(L.mw));
  const int rows = std::min(g.ny, static_cast<int>(L.mh));
  Surface surface(cairo_image_surface_create(CAIRO_FORMAT_RGB24, columns, rows));
  check(cairo_surface_status(surface.get()), "map raster");
  cairo_surface_flush(surface.get());
  unsigned char* data = cairo_image_surface_get_data(surface.get());
  const int stride = cairo_image_surface_get_stride(surface.get());
  const Eigen::Vector2d size = g.max_W() - g.origin_W;
  for (int r = 0; r < rows; ++r) {
    auto* row = reinterpret_cast<std::uint32_t*>(data + static_cast<std::ptrdiff_t>(r) * stride);
    const double y = g.origin_W.y() + (rows - r - 0.5) / rows * size.y();
    for (int c = 0; c < columns; ++c) {
      const double x = g.origin_W.x() + (c + 0.5) / columns * size.x();
      const io::Rgb colour = cell_colour(map.at(x, y), L);
      row[c] = (std::uint32_t{colour[0]} << 16U) | (std::uint32_t{colour[1]} << 8U) | colour[2];
    }
  }
  cairo_surface_mark_dirty(surface.get());
  return surface;
}

void paint_map(cairo_t* cr, const FootholdMap& map, const Layout& L) {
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

/// Adds the points' (x, y) to the path as lines; a non-finite point breaks the line.
template <typename Points>
void polyline(cairo_t* cr, const Layout& L, const Points& points) {
  bool open = false;
  for (const auto& p : points) {
    const double x = p.x(), y = p.y();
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
}

void draw_triangles(cairo_t* cr, const PlanResult& plan, const PlanPictureOptions& o,
                    const Layout& L) {
  if (o.triangles_every <= 0) return;
  for (std::size_t k = 0; k < plan.support_triangles.size();
       k += static_cast<std::size_t>(o.triangles_every)) {
    const auto& triangle = plan.support_triangles[k];
    polyline(cr, L,
             std::array<Eigen::Vector2d, 4>{triangle[0], triangle[1], triangle[2], triangle[0]});
  }
  cairo_set_line_width(cr, 1.0);
  set_colour(cr, kPictureColours.support_triangle);
  cairo_stroke(cr);
}

void draw_paths(cairo_t* cr, const PlanResult& plan, const Layout& L) {
  polyline(cr, L, plan.body_path);
  cairo_set_line_width(cr, 5.0);
  set_colour(cr, {0, 0, 0}, 0.6);
  cairo_stroke_preserve(cr);
  cairo_set_line_width(cr, 3.0);
  set_colour(cr, kPictureColours.body_path);
  cairo_stroke(cr);
  polyline(cr, L, plan.com_track);
  cairo_set_line_width(cr, 1.5);
  set_colour(cr, kPictureColours.com_track);
  cairo_stroke(cr);
}

void draw_footsteps(cairo_t* cr, const FootholdMap& map, const PlanResult& plan, const Layout& L) {
  const double radius = std::max(3.5, map.options().foot_radius_m * L.ppm);
  cairo_set_line_width(cr, 1.0);
  for (const Footstep& step : plan.footsteps) {
    if (!finite2(step.position_W.x(), step.position_W.y())) continue;
    cairo_new_sub_path(cr);
    cairo_arc(cr, L.px(step.position_W.x()), L.py(step.position_W.y()), radius, 0.0, 2 * M_PI);
    set_colour(cr, leg_colour(step.leg));
    cairo_fill_preserve(cr);
    set_colour(cr, {0, 0, 0});
    cairo_stroke(cr);
  }
}

void draw_start_and_goal(cairo_t* cr, const PlanRequest& q, const PlanResult& plan,
                         const Layout& L) {
  if (plan.start_replaced && finite2(q.start.x(), q.start.y()) && std::isfinite(q.start.z()))
    start_arrow(cr, L.px(q.start.x()), L.py(q.start.y()), q.start.z(), false);
  const Eigen::Vector3d start = walk_start(q, plan);
  if (finite2(start.x(), start.y()) && std::isfinite(start.z()))
    start_arrow(cr, L.px(start.x()), L.py(start.y()), start.z(), true);
  if (finite2(q.goal.x(), q.goal.y()))
    goal_marker(cr, L.px(q.goal.x()), L.py(q.goal.y()),
                std::isfinite(q.goal_tolerance_m) ? q.goal_tolerance_m * L.ppm : 0.0);
}

}  // namespace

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

void draw_world(cairo_t* cr, const FootholdMap& map, const PlanRequest& q, const PlanResult& plan,
                const PlanPictureOptions& o, const Layout& L) {
  cairo_save(cr);
  cairo_rectangle(cr, L.mx, L.my, L.mw, L.mh);
  cairo_clip(cr);
  paint_map(cr, map, L);
  cairo_set_line_join(cr, CAIRO_LINE_JOIN_ROUND);
  cairo_set_line_cap(cr, CAIRO_LINE_CAP_ROUND);
  draw_triangles(cr, plan, o, L);
  draw_paths(cr, plan, L);
  draw_footsteps(cr, map, plan, L);
  draw_start_and_goal(cr, q, plan, L);
  cairo_restore(cr);
}

}  // namespace footfall::planners::drawing
