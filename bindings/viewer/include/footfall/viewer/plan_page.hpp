#pragma once
/// @file
/// A plan in 3-D: one self-contained HTML page (three.js inlined, no network
/// needed) that shows the terrain as a mesh coloured by height or by foothold
/// validity, the footsteps by leg, the support triangles, the COM track, the
/// body path, the start pose and the goal, with orbit controls and a legend.

#include <string>

#include "footfall/planners/plan_request.hpp"

namespace footfall::viewer {

/// The terrain mesh's largest vertex count by default: a larger map is
/// sampled every n-th cell each way (the smallest n that fits).
inline constexpr int kDefaultMaxVertices = 40000;

struct PlanPageOptions {
  /// The terrain mesh has at most this many vertices (at least 4).
  int max_vertices{kDefaultMaxVertices};
  /// Put before the status in the page's title (e.g. "stairs_up hand"); may be empty.
  std::string label;
  /// A page template to use instead of the built-in one (tests, experiments):
  /// an HTML file holding the marker kPlanDataMarker once. Empty = built in.
  std::string template_path;

  /// @throws Error naming the field that is out of range.
  void validate() const;
};

/// Where a template takes the plan's JSON (inside a
/// `<script type="application/json">` element).
inline constexpr const char* kPlanDataMarker = "@FOOTFALL_PLAN_DATA@";

/// The plan and its terrain as the page embeds them (JSON): status, cause,
/// message, label, start, goal and its tolerance, every footstep (leg, step
/// index, position), the support triangles, the COM track and the body path
/// (2-D points at the terrain's height), the terrain's heights and foothold
/// reasons on the sampled grid, and the colours (those of the plan pictures).
/// @throws Error when the request has no map (or an empty one) or the
/// options are out of range.
[[nodiscard]] std::string plan_page_data(const planners::PlanRequest& request,
                                         const planners::PlanResult& plan,
                                         const PlanPageOptions& options = {});

/// The whole page: the template with plan_page_data in it.
/// @throws Error as plan_page_data does, and naming the template when it
/// cannot be read or has no (or more than one) marker.
[[nodiscard]] std::string plan_page(const planners::PlanRequest& request,
                                    const planners::PlanResult& plan,
                                    const PlanPageOptions& options = {});

/// plan_page written to `path` atomically (a temporary file, then a rename).
/// @throws Error as plan_page does, and naming the path when it cannot be written.
void write_plan_page(const std::string& path, const planners::PlanRequest& request,
                     const planners::PlanResult& plan, const PlanPageOptions& options = {});

/// The built-in page template (three.js inlined at build time).
[[nodiscard]] std::string_view builtin_page_template();

}  // namespace footfall::viewer
