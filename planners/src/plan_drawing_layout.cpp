// The plan picture's layout: the canvas, the map's place, the title, the
// legend's entries and rows, measured before anything is drawn.

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "footfall/error.hpp"
#include "plan_drawing_layout.hpp"

namespace footfall::planners::drawing {

namespace {

/// 1, 2 or 5 × 10^k: the largest not above `raw`.
double nice_below(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(raw)));
  for (double mantissa : {5.0, 2.0, 1.0})
    if (mantissa * magnitude <= raw * (1.0 + 1e-9)) return mantissa * magnitude;
  return magnitude;
}

std::string point_text(const Eigen::Vector2d& p) {
  std::string text = "(";
  text += fixed(p.x(), 2);
  text += ", ";
  text += fixed(p.y(), 2);
  text += ")";
  return text;
}

std::string reason_label(FootholdReason reason) {
  std::string label(to_string(reason));
  std::replace(label.begin(), label.end(), '_', ' ');
  return label;
}

std::vector<LegendEntry> legend_entries(const PlanRequest& q, const PlanResult& plan,
                                        const PlanPictureOptions& o, double scale_m, double ppm) {
  std::vector<LegendEntry> entries;
  for (Leg leg : kLegs)
    entries.push_back({SwatchKind::kDisc, leg_colour(leg), std::string(to_string(leg))});
  const PictureColours& colours = kPictureColours;
  entries.push_back({SwatchKind::kLine, colours.body_path, "body path"});
  entries.push_back({SwatchKind::kLine, colours.com_track, "COM track"});
  if (o.triangles_every > 0)
    entries.push_back({SwatchKind::kTriangle, colours.support_triangle,
                       o.triangles_every == 1
                           ? std::string("support triangle")
                           : "support triangle (1 in " + std::to_string(o.triangles_every) + ")"});
  entries.push_back(
      {SwatchKind::kStart, colours.start, plan.start_replaced ? "start (moved)" : "start"});
  if (plan.start_replaced)
    entries.push_back({SwatchKind::kRequestedStart, colours.start, "requested start"});
  entries.push_back(
      {SwatchKind::kGoal, colours.goal, "goal (" + fixed(q.goal_tolerance_m, 2) + " m tolerance)"});
  // Every reason a cell is invalid: all of them but the first, kValid.
  for (std::size_t reason = 1; reason < foothold_reason_names().size(); ++reason) {
    const auto why = static_cast<FootholdReason>(reason);
    entries.push_back({SwatchKind::kCell, foothold_reason_colour(why), reason_label(why)});
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%g m", scale_m);
  entries.push_back({SwatchKind::kScaleBar, {0, 0, 0}, buf, scale_m * ppm});
  return entries;
}

std::string title_of(const PlanResult& plan, const PlanPictureOptions& o) {
  std::string title = o.label.empty() ? std::string() : o.label + ": ";
  title += to_string(plan.status);
  if (plan.cause != FailureCause::kNone) title += " (" + std::string(to_string(plan.cause)) + ")";
  title += ", " + std::to_string(plan.steps) + " steps";
  if (std::isfinite(plan.distance_to_goal_m))
    title += ", " + fixed(plan.distance_to_goal_m, 2) + " m to the goal";
  return title;
}

std::string subtitle_of(const PlanRequest& q, const PlanResult& plan, const GridGeometry& g) {
  const auto on_map = [&](const Eigen::Vector2d& p) {
    const Eigen::Vector2d hi = g.max_W();
    return p.x() >= g.origin_W.x() && p.y() >= g.origin_W.y() && p.x() <= hi.x() && p.y() <= hi.y();
  };
  const Eigen::Vector2d start = q.start.head<2>();
  std::string subtitle =
      "start " + point_text(start) + " yaw " + fixed(q.start.z() * 180.0 / M_PI, 0) + " deg";
  if (!on_map(start)) subtitle += " (off the map)";
  if (plan.start_replaced) subtitle += ", moved to " + point_text(plan.start.head<2>());
  subtitle += " -> goal " + point_text(q.goal);
  if (!on_map(q.goal)) subtitle += " (off the map)";
  if (!plan.message.empty()) subtitle += "; " + plan.message;
  return subtitle;
}

/// The map's size in pixels and the colour bar's height range.
void place_map(Layout& L, const FootholdMap& map, const PlanPictureOptions& o) {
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
}

/// The widest label of ticks `step` apart from `lo` to `hi`.
double widest_tick(const Writer& w, double lo, double hi, double step) {
  double widest = 0.0;
  for (double v = std::ceil(lo / step) * step; v <= hi + 1e-9; v += step)
    widest = std::max(widest, w.width(fixed(v, decimals_for(step)), kTickSize));
  return widest;
}

/// The margins: left for the y label and ticks, above for the titles, right
/// for the colour bar, its ticks and its label.
void place_margins(Layout& L, const Writer& w) {
  const double y_step =
      nice_step((L.g.max_W().y() - L.g.origin_W.y()) / std::max(2.0, L.mh / 60.0));
  const double y_tick_width = widest_tick(w, L.g.origin_W.y(), L.g.max_W().y(), y_step);
  L.mx = std::round(kPad + kTextSize + 8.0 + y_tick_width + 8.0);
  L.my = std::round(kPad + kTitleSize + 8.0 + kTextSize + 14.0);
  const double height_step = nice_step(L.span / std::max(2.0, L.mh / 50.0));
  const double height_tick_width = widest_tick(w, L.lo, L.lo + L.span, height_step);
  const double right = 24.0 + 18.0 + 8.0 + height_tick_width + 10.0 + kTextSize + kPad;
  L.width = std::max(640.0, std::round(L.mx + L.mw + right));
}

/// The legend flows in rows under the x axis.
void flow_legend(Layout& L, const Writer& w, const std::vector<LegendEntry>& legend) {
  L.legend_top = L.my + L.mh + 12.0 + kTickSize + 8.0 + kTextSize + 16.0;
  const double left = L.mx, right = L.width - kPad;
  double x = left;
  L.legend_rows.emplace_back();
  for (std::size_t k = 0; k < legend.size(); ++k) {
    const double entry_width =
        legend[k].swatch_width + 6.0 + w.width(legend[k].text, kTextSize) + 18.0;
    if (x > left && x + entry_width > right) {
      L.legend_rows.emplace_back();
      x = left;
    }
    L.legend_rows.back().push_back(k);
    x += entry_width;
  }
  L.height = std::round(L.legend_top + L.legend_rows.size() * kLegendRow + kPad);
}

Layout make_layout(const Writer& w, const FootholdMap& map, const PlanRequest& q,
                   const PlanResult& plan, const PlanPictureOptions& o,
                   std::vector<LegendEntry>& legend) {
  Layout L;
  place_map(L, map, o);
  place_margins(L, w);
  L.title = title_of(plan, o);
  L.subtitle = subtitle_of(q, plan, L.g);
  const double scale_m = nice_below(0.25 * L.mw / L.ppm);
  legend = legend_entries(q, plan, o, scale_m, L.ppm);
  flow_legend(L, w, legend);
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

}  // namespace

void check(cairo_status_t status, const char* what) {
  if (status != CAIRO_STATUS_SUCCESS)
    throw Error(std::string("plan picture: ") + what + ": " + cairo_status_to_string(status));
}

int decimals_for(double step) {
  return std::max(0, static_cast<int>(-std::floor(std::log10(step) + 1e-9)));
}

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

}  // namespace footfall::planners::drawing
