#include "footfall/viewer/plan_page.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/io/image.hpp"
#include "footfall/planners/plan_drawing.hpp"
#include "footfall/planners/plan_status.hpp"

namespace footfall::viewer {

namespace {

using nlohmann::json;

// The page shows millimetres at best: coordinates are rounded to 0.1 mm,
// which keeps the embedded JSON short.
double rounded(double v) { return std::round(v * 1e4) / 1e4; }

json number_or_null(double v) { return std::isfinite(v) ? json(rounded(v)) : json(nullptr); }

std::string hex(const io::Rgb& c) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
  return buf;
}

// How many height-colour stops the page interpolates between.
constexpr int kColourMapStops = 33;

json colours() {
  json legs = json::object();
  for (Leg leg : kLegs) legs[std::string(to_string(leg))] = hex(planners::leg_colour(leg));
  json reasons = json::object();
  const auto names = foothold_reason_names();
  for (std::size_t k = 1; k < names.size(); ++k)  // 0 is "valid": no tint
    reasons[std::string(names[k])] =
        hex(planners::foothold_reason_colour(static_cast<FootholdReason>(k)));
  json height_map = json::array();
  for (int k = 0; k < kColourMapStops; ++k)
    height_map.push_back(hex(io::colour_map(static_cast<double>(k) / (kColourMapStops - 1))));
  const planners::PictureColours& c = planners::kPictureColours;
  return {{"legs", legs},
          {"reasons", reasons},
          {"height_map", height_map},
          {"body_path", hex(c.body_path)},
          {"com_track", hex(c.com_track)},
          {"support_triangle", hex(c.support_triangle)},
          {"start", hex(c.start)},
          {"goal", hex(c.goal)}};
}

// The sampled grid: every `stride`-th cell each way from the first, the
// smallest stride whose grid has at most max_vertices vertices.
int sampling_stride(const GridGeometry& g, int max_vertices) {
  const auto count = [&](long s) { return ((g.nx + s - 1) / s) * ((g.ny + s - 1) / s); };
  long s = std::max<long>(
      1,
      static_cast<long>(std::floor(std::sqrt(static_cast<double>(g.cell_count()) / max_vertices))));
  while (count(s) > max_vertices) ++s;
  return static_cast<int>(s);
}

json terrain(const FootholdMap& map, int max_vertices) {
  const GridGeometry& g = map.geometry();
  const int s = sampling_stride(g, max_vertices);
  const int nx = (g.nx + s - 1) / s, ny = (g.ny + s - 1) / s;
  json heights = json::array(), reasons = json::array();
  for (int b = 0; b < ny; ++b)
    for (int a = 0; a < nx; ++a) {
      const FootholdCell& c = map.cell(a * s, b * s);
      heights.push_back(number_or_null(c.height_m));
      reasons.push_back(static_cast<int>(c.reason));
    }
  const Eigen::Vector2d range = map.height_range();
  json reason_names = json::array();
  for (std::string_view n : foothold_reason_names()) reason_names.push_back(n);
  return {{"nx", nx},
          {"ny", ny},
          {"stride", s},
          // vertex (a, b) is the centre of cell (a·stride, b·stride)
          {"first_vertex", {rounded(g.centre_W(0, 0).x()), rounded(g.centre_W(0, 0).y())}},
          {"spacing_m", rounded(s * g.cell_m)},
          {"map_cells", {g.nx, g.ny}},
          {"map_cell_m", g.cell_m},
          {"min_corner", {rounded(g.origin_W.x()), rounded(g.origin_W.y())}},
          {"max_corner", {rounded(g.max_W().x()), rounded(g.max_W().y())}},
          {"height_range", {number_or_null(range.x()), number_or_null(range.y())}},
          {"valid_fraction", rounded(map.valid_fraction())},
          {"reason_names", reason_names},
          {"heights", heights},
          {"reasons", reasons}};
}

// A 2-D point of the plan lifted onto the terrain (the lowest supported
// height where the map has none there).
json on_terrain(const FootholdMap& map, const Eigen::Vector2d& p) {
  const FootholdCell* c = map.at(p.x(), p.y());
  double z = c != nullptr ? c->height_m : std::nan("");
  if (!std::isfinite(z)) z = map.height_range().x();
  if (!std::isfinite(z)) z = 0.0;
  return {rounded(p.x()), rounded(p.y()), rounded(z)};
}

json point(const Eigen::Vector3d& p) { return {rounded(p.x()), rounded(p.y()), rounded(p.z())}; }

}  // namespace

void PlanPageOptions::validate() const {
  if (max_vertices < 4)
    throw Error("plan page: max_vertices must be at least 4, not " + std::to_string(max_vertices));
}

std::string plan_page_data(const planners::PlanRequest& request, const planners::PlanResult& plan,
                           const PlanPageOptions& options) {
  options.validate();
  if (!request.map) throw Error("plan page: the request has no foothold map");
  const FootholdMap& map = *request.map;
  if (map.empty()) throw Error("plan page: the request's foothold map is empty");

  json steps = json::array();
  for (const planners::Footstep& f : plan.footsteps)
    steps.push_back(
        {{"leg", to_string(f.leg)}, {"step", f.step_index}, {"position", point(f.position_W)}});
  json com = json::array();
  for (const Eigen::Vector3d& p : plan.com_track) com.push_back(point(p));
  json body = json::array();
  for (const Eigen::Vector2d& p : plan.body_path) body.push_back(on_terrain(map, p));
  json triangles = json::array();
  for (const auto& t : plan.support_triangles)
    triangles.push_back({on_terrain(map, t[0]), on_terrain(map, t[1]), on_terrain(map, t[2])});
  json legs = json::array();
  for (Leg leg : kLegs) legs.push_back(to_string(leg));

  // The start the walk began from (perhaps moved), or the request's when it was refused.
  const Eigen::Vector3d start =
      plan.status == planners::PlanStatus::kInvalidRequest ? request.start : plan.start;
  json start_pose = on_terrain(map, start.head<2>());
  start_pose.push_back(rounded(start.z()));  // x, y, z, yaw

  const json data = {{"format", "footfall plan page"},
                     {"version", 1},
                     {"label", options.label},
                     {"status", planners::to_string(plan.status)},
                     {"cause", planners::to_string(plan.cause)},
                     {"message", plan.message},
                     {"steps", plan.steps},
                     {"distance_to_goal_m", rounded(plan.distance_to_goal_m)},
                     {"start", start_pose},
                     {"start_replaced", plan.start_replaced},
                     {"goal", on_terrain(map, request.goal)},
                     {"goal_tolerance_m", request.goal_tolerance_m},
                     {"legs", legs},
                     {"footsteps", steps},
                     {"com_track", com},
                     {"body_path", body},
                     {"support_triangles", triangles},
                     {"terrain", terrain(map, options.max_vertices)},
                     {"colours", colours()}};
  // Invalid UTF-8 in a message is replaced rather than thrown on.
  return data.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string plan_page(const planners::PlanRequest& request, const planners::PlanResult& plan,
                      const PlanPageOptions& options) {
  std::string data = plan_page_data(request, plan, options);
  // Inside <script>, "</script" would end the element and "<!--" change how
  // it is parsed: no '<' goes in as it is (JSON has it only in strings, where
  // "\u003c" means the same).
  for (std::size_t k = data.find('<'); k != std::string::npos; k = data.find('<', k))
    data.replace(k, 1, "\\u003c");
  const std::string page = options.template_path.empty()
                               ? std::string(builtin_page_template())
                               : io::read_file(options.template_path, "plan page template");
  const std::string_view marker = kPlanDataMarker;
  const std::size_t at = page.find(marker);
  const std::string what = options.template_path.empty()
                               ? std::string("the built-in plan page template")
                               : "plan page template " + quote_name(options.template_path);
  if (at == std::string::npos)
    throw Error(what + " has no marker " + std::string(marker) + " for the plan");
  if (page.find(marker, at + 1) != std::string::npos)
    throw Error(what + " has the marker " + std::string(marker) + " more than once");
  std::string out;
  out.reserve(page.size() + data.size());
  out.append(page, 0, at).append(data).append(page, at + marker.size());
  return out;
}

void write_plan_page(const std::string& path, const planners::PlanRequest& request,
                     const planners::PlanResult& plan, const PlanPageOptions& options) {
  io::write_file_atomic(path, plan_page(request, plan, options));
}

}  // namespace footfall::viewer
