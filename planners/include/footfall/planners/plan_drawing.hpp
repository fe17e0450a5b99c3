#pragma once
/// @file
/// A top view of a plan over its terrain that explains itself: axes in
/// metres, a scale bar, a height colour bar, the invalid foothold cells
/// tinted by reason, the body path, the footsteps by leg, the COM track, a
/// few support triangles, the start pose and the goal (also when the plan
/// failed), a legend naming all of these, and a title with the status and
/// the cause. Written as PNG or SVG.

#include <cstdint>
#include <string>
#include <string_view>

#include "footfall/io/image.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/model/leg.hpp"
#include "footfall/planners/plan_request.hpp"

namespace footfall::planners {

/// The file format of a plan picture.
enum class PictureFormat : std::uint8_t {
  kPng,  ///< "png": 8-bit RGB, the same bytes for the same inputs
  kSvg,  ///< "svg": vector, text drawn as outlines; its `title` and `desc` elements hold the words
};
/// The format's name ("png", "svg").
[[nodiscard]] std::string_view to_string(PictureFormat format);
/// The format a file name asks for by its extension (.png or .svg, any case).
/// @throws Error naming the path when the extension is neither.
[[nodiscard]] PictureFormat picture_format_from_path(std::string_view path);

/// The colours of a plan picture, each defined once here; footfall.plot
/// (matplotlib) reads the same values through the Python module.
[[nodiscard]] io::Rgb leg_colour(Leg leg);
/// The tint of a cell a foot may not stand on, one per reason; kValid has
/// none (its cells show their height) and gives black.
[[nodiscard]] io::Rgb foothold_reason_colour(FootholdReason reason);
/// Every colour of the picture that is not a leg's or a reason's.
struct PictureColours {
  io::Rgb body_path{255, 255, 255};         ///< the body path's line: white
  io::Rgb com_track{0, 0, 0};               ///< the COM track's line: black
  io::Rgb support_triangle{215, 215, 215};  ///< the support triangles drawn: light grey
  io::Rgb start{255, 255, 255};             ///< the start marker (and a requested start's): white
  io::Rgb goal{230, 0, 230};                ///< the goal and its tolerance circle: magenta
};
/// The colours every plan picture uses (footfall.plot reads them too).
inline constexpr PictureColours kPictureColours{};

/// How a plan picture is laid out.
struct PlanPictureOptions {
  /// The map's longer side [pixels at 1:1; SVG units]. The picture adds
  /// margins for the title, axes, colour bar and legend.
  int map_pixels{900};
  /// Put before the status in the title (e.g. "stairs_up hand"); may be empty.
  std::string label;
  /// Every n-th support triangle is drawn; 0 = none.
  int triangles_every{10};

  /// @throws Error naming the field that is out of range.
  void validate() const;
};

/// Where the map lies in a plan picture, to annotate or check one: pixels
/// (SVG units) from the picture's top-left corner, x right, y down.
struct PlanPictureFrame {
  int width{0};              ///< the whole picture's width
  int height{0};             ///< the whole picture's height
  double map_left{0.0};      ///< the map's left edge
  double map_top{0.0};       ///< the map's top edge
  double map_width{0.0};     ///< the map's width
  double map_height{0.0};    ///< the map's height
  double pixels_per_m{1.0};  ///< the map's scale, the same along x and y [pixels/m]
  Eigen::Vector2d origin_W{Eigen::Vector2d::Zero()};  ///< the map's min corner [m]

  /// The picture point of the world point `p_W` (x, y [m]).
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& p_W) const {
    return {map_left + (p_W.x() - origin_W.x()) * pixels_per_m,
            map_top + map_height - (p_W.y() - origin_W.y()) * pixels_per_m};
  }
};
/// The frame draw_plan(request, plan, format, options) draws in.
/// @throws Error as draw_plan does.
[[nodiscard]] PlanPictureFrame plan_picture_frame(const PlanRequest& request,
                                                  const PlanResult& plan,
                                                  const PlanPictureOptions& options = {});

/// The picture of `plan` over `*request.map`, from `request.start` to
/// `request.goal` (marked with its tolerance), as the bytes of a `format` file.
/// @throws Error when the request has no map or the options are out of range.
[[nodiscard]] std::string draw_plan(const PlanRequest& request, const PlanResult& plan,
                                    PictureFormat format, const PlanPictureOptions& options = {});

/// draw_plan written to `path` through a temporary file and a rename.
/// @throws Error naming the path when it cannot be written.
void write_plan_picture(const std::string& path, PictureFormat format, const PlanRequest& request,
                        const PlanResult& plan, const PlanPictureOptions& options = {});

}  // namespace footfall::planners
