#pragma once
// Pieces every cairo drawing in footfall shares (internal, not installed):
// the surface and context owners, PNG bytes into a string, colours, tick
// steps and numbers, font options and text in one font. Header-only, so
// cairo stays in the .cpp files that draw (the plan picture, the suite charts).

#include <cairo.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>

#include "footfall/io/image.hpp"

namespace footfall::io::cairo {

// The look every picture shares: one font family and text sizes [px],
// readable at 1:1.
inline constexpr const char* kFont = "sans-serif";
inline constexpr double kTitleSize = 18.0;
inline constexpr double kTextSize = 13.0;
inline constexpr double kTickSize = 12.0;
inline constexpr double kPad = 16.0;

struct SurfaceDeleter {
  void operator()(cairo_surface_t* s) const { cairo_surface_destroy(s); }
};
struct ContextDeleter {
  void operator()(cairo_t* c) const { cairo_destroy(c); }
};
using Surface = std::unique_ptr<cairo_surface_t, SurfaceDeleter>;
using Context = std::unique_ptr<cairo_t, ContextDeleter>;

/// A cairo write function that appends to the std::string `closure`.
inline cairo_status_t append_bytes(void* closure, const unsigned char* data, unsigned int length) {
  static_cast<std::string*>(closure)->append(reinterpret_cast<const char*>(data), length);
  return CAIRO_STATUS_SUCCESS;
}

inline void set_colour(cairo_t* cr, const Rgb& c, double alpha = 1.0) {
  cairo_set_source_rgba(cr, c[0] / 255.0, c[1] / 255.0, c[2] / 255.0, alpha);
}

/// 1, 2 or 5 × 10^k: the smallest not below `raw`.
inline double nice_step(double raw) {
  if (!(raw > 0.0) || !std::isfinite(raw)) return 1.0;
  const double mag = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * mag >= raw * (1.0 - 1e-9)) return m * mag;
  return 10.0 * mag;
}

/// `v` with `decimals` decimals, never "-0.00".
inline std::string fixed(double v, int decimals) {
  if (std::fabs(v) < 0.5 * std::pow(10.0, -decimals)) v = 0.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
  return buf;
}

/// Grey antialiasing, slight hinting and unhinted metrics: the same layout in
/// PNG and SVG.
inline void set_font_options(cairo_t* cr) {
  cairo_font_options_t* o = cairo_font_options_create();
  cairo_font_options_set_antialias(o, CAIRO_ANTIALIAS_GRAY);
  cairo_font_options_set_hint_style(o, CAIRO_HINT_STYLE_SLIGHT);
  cairo_font_options_set_hint_metrics(o, CAIRO_HINT_METRICS_OFF);
  cairo_set_font_options(cr, o);
  cairo_font_options_destroy(o);
}

/// Text in one font family, measured and drawn.
class Writer {
 public:
  explicit Writer(cairo_t* cr, const char* family = kFont) : cr_(cr), family_(family) {}

  double width(const std::string& s, double size, bool bold = false) const {
    font(size, bold);
    cairo_text_extents_t e;
    cairo_text_extents(cr_, s.c_str(), &e);
    return e.x_advance;
  }
  /// Draws `s` with its baseline at y; `align` 0 left, 0.5 centre, 1 right.
  /// Leaves no current point, so the next path starts afresh.
  void text(double x, double y, const std::string& s, double size, bool bold = false,
            double align = 0.0, const Rgb& colour = {0, 0, 0}) const {
    const double w = align != 0.0 ? width(s, size, bold) : 0.0;
    font(size, bold);
    set_colour(cr_, colour);
    cairo_move_to(cr_, x - align * w, y);
    cairo_show_text(cr_, s.c_str());
    cairo_new_path(cr_);
  }
  /// Text rotated a quarter turn anticlockwise, centred on (x, y).
  void vertical(double x, double y, const std::string& s, double size) const {
    const double w = width(s, size);
    cairo_save(cr_);
    cairo_translate(cr_, x, y);
    cairo_rotate(cr_, -M_PI / 2);
    text(-0.5 * w, 0.35 * size, s, size);
    cairo_restore(cr_);
  }
  /// `s` cut with an ellipsis to fit `max_width`.
  std::string fit(const std::string& s, double size, double max_width, bool bold = false) const {
    if (width(s, size, bold) <= max_width) return s;
    std::string cut = s;
    while (!cut.empty() && width(cut + "...", size, bold) > max_width) {
      // Drop one UTF-8 character: its continuation bytes, then its first byte.
      while (!cut.empty() && (static_cast<unsigned char>(cut.back()) & 0xC0U) == 0x80U)
        cut.pop_back();
      if (!cut.empty()) cut.pop_back();
    }
    return cut + "...";
  }

 private:
  void font(double size, bool bold) const {
    cairo_select_font_face(cr_, family_, CAIRO_FONT_SLANT_NORMAL,
                           bold ? CAIRO_FONT_WEIGHT_BOLD : CAIRO_FONT_WEIGHT_NORMAL);
    cairo_set_font_size(cr_, size);
  }
  cairo_t* cr_;
  const char* family_;
};

}  // namespace footfall::io::cairo
