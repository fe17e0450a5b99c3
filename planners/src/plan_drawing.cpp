// The plan picture, drawn with cairo: the formats and colours, the SVG's
// words and the drawing's order. The layout is measured in
// plan_drawing_layout.cpp, the map rectangle drawn in plan_drawing_world.cpp
// and what surrounds it in plan_drawing_frame.cpp.

#include "footfall/planners/plan_drawing.hpp"

#include <cairo-svg.h>
#include <cairo.h>

#include <algorithm>
#include <array>
#include <string>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/io/markup.hpp"
#include "footfall/name_table.hpp"
#include "plan_drawing_layout.hpp"

namespace footfall::planners {

namespace {

using namespace drawing;

constexpr NameTable<PictureFormat, 2> kFormats{"picture format", {"png", "svg"}};

constexpr std::array<io::Rgb, 4> kLegColours{
    {{230, 40, 40}, {40, 90, 230}, {255, 150, 0}, {0, 200, 220}}};  // LF, RF, LH, RH

// Per FootholdReason: kValid (unused), no support, too steep, too rough, near edge.
constexpr std::array<io::Rgb, 5> kReasonColours{
    {{0, 0, 0}, {25, 25, 25}, {150, 10, 20}, {255, 130, 185}, {200, 200, 200}}};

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

/// A PNG image surface, or an SVG surface that appends to `svg`.
Surface make_surface(PictureFormat format, const Layout& L, std::string& svg) {
  Surface surface(format == PictureFormat::kPng
                      ? cairo_image_surface_create(CAIRO_FORMAT_RGB24, static_cast<int>(L.width),
                                                   static_cast<int>(L.height))
                      : cairo_svg_surface_create_for_stream(append_bytes, &svg, L.width, L.height));
  check(cairo_surface_status(surface.get()), "surface");
  if (format == PictureFormat::kSvg)
    cairo_svg_surface_restrict_to_version(surface.get(), CAIRO_SVG_VERSION_1_1);
  return surface;
}

/// Everything, onto a white canvas: the map, the axes, the colour bar, the legend and the titles.
void draw_picture(cairo_surface_t* surface, const PlanRequest& q, const PlanResult& plan,
                  const PlanPictureOptions& o, const Layout& L,
                  const std::vector<LegendEntry>& legend) {
  Context context(cairo_create(surface));
  cairo_t* cr = context.get();
  set_font_options(cr);
  const Writer w(cr);
  cairo_set_source_rgb(cr, 1.0, 1.0, 1.0);
  cairo_paint(cr);
  draw_world(cr, *q.map, q, plan, o, L);
  draw_axes(cr, w, L);
  draw_colour_bar(cr, w, L);
  draw_legend(cr, w, L, legend);
  w.text(kPad, kPad + kTitleSize, w.fit(L.title, kTitleSize, L.width - 2 * kPad, true), kTitleSize,
         true);
  w.text(kPad, kPad + kTitleSize + 8.0 + kTextSize,
         w.fit(L.subtitle, kTextSize, L.width - 2 * kPad), kTextSize, false, 0.0, {60, 60, 60});
  check(cairo_status(cr), "drawing");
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
  std::string svg;
  const Surface surface = make_surface(format, L, svg);
  draw_picture(surface.get(), q, plan, o, L, legend);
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
