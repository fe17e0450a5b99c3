// Around the plan picture's map: the axes, the colour bar and the legend.

#include <algorithm>
#include <cmath>

#include "plan_drawing_layout.hpp"

namespace footfall::planners::drawing {

namespace {

void disc_swatch(cairo_t* cr, const LegendEntry& e, double x, double cy) {
  cairo_arc(cr, x + 0.5 * kSwatch, cy, 5.0, 0.0, 2 * M_PI);
  set_colour(cr, e.colour);
  cairo_fill_preserve(cr);
  set_colour(cr, {0, 0, 0});
  cairo_stroke(cr);
}

void line_swatch(cairo_t* cr, const LegendEntry& e, double x, double cy) {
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
}

void triangle_swatch(cairo_t* cr, double x, double cy) {
  cairo_move_to(cr, x + 2, cy + 6);
  cairo_line_to(cr, x + kSwatch - 2, cy + 6);
  cairo_line_to(cr, x + 0.5 * kSwatch, cy - 7);
  cairo_close_path(cr);
  set_colour(cr, {120, 120, 120});
  cairo_stroke(cr);
}

void cell_swatch(cairo_t* cr, const LegendEntry& e, double x, double cy) {
  cairo_rectangle(cr, x + 3, cy - 7, kSwatch - 6, 14);
  set_colour(cr, e.colour);
  cairo_fill_preserve(cr);
  set_colour(cr, {0, 0, 0});
  cairo_stroke(cr);
}

void scale_bar_swatch(cairo_t* cr, const LegendEntry& e, double x, double cy) {
  cairo_rectangle(cr, x, cy - 2, e.swatch_width, 4);
  set_colour(cr, {0, 0, 0});
  cairo_fill(cr);
  cairo_move_to(cr, x + 0.5, cy - 6);
  cairo_line_to(cr, x + 0.5, cy + 6);
  cairo_move_to(cr, x + e.swatch_width - 0.5, cy - 6);
  cairo_line_to(cr, x + e.swatch_width - 0.5, cy + 6);
  cairo_stroke(cr);
}

/// The legend entry's mark, its left edge at x, centred on cy.
void swatch(cairo_t* cr, const LegendEntry& e, double x, double cy) {
  cairo_new_path(cr);  // the text before leaves a current point
  cairo_set_line_width(cr, 1.0);
  switch (e.kind) {
    case SwatchKind::kDisc:
      return disc_swatch(cr, e, x, cy);
    case SwatchKind::kLine:
      return line_swatch(cr, e, x, cy);
    case SwatchKind::kTriangle:
      return triangle_swatch(cr, x, cy);
    case SwatchKind::kStart:
    case SwatchKind::kRequestedStart:
      return start_arrow(cr, x + 0.5 * kSwatch, cy, 0.0, e.kind == SwatchKind::kStart);
    case SwatchKind::kGoal:
      return goal_marker(cr, x + 0.5 * kSwatch, cy, 0.0);
    case SwatchKind::kCell:
      return cell_swatch(cr, e, x, cy);
    case SwatchKind::kScaleBar:
      return scale_bar_swatch(cr, e, x, cy);
  }
}

}  // namespace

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

}  // namespace footfall::planners::drawing
