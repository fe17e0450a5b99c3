#pragma once
/// @file
/// A small RGB raster with the drawing footfall's pictures need, written as
/// PNG. Pixel (0, 0) is the top-left corner.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/model/foothold_map.hpp"

namespace footfall::io {

using Rgb = std::array<std::uint8_t, 3>;

class Image {
 public:
  /// @throws Error for a size that is not positive or above 16384 a side.
  Image(int width, int height, Rgb fill = {255, 255, 255});

  int width() const { return width_; }
  int height() const { return height_; }
  Rgb pixel(int x, int y) const;
  /// Sets a pixel; outside the image nothing happens.
  void set(int x, int y, Rgb colour);
  void line(double x0, double y0, double x1, double y1, Rgb colour, int thickness = 1);
  void disc(double cx, double cy, double radius, Rgb colour);
  /// Fills the rectangle [x0, x1) × [y0, y1), clipped to the image.
  void fill_rect(int x0, int y0, int x1, int y1, Rgb colour);
  /// Draws `text` in a 5×7 pixel font, each pixel `scale`² on screen, its
  /// top-left corner at (x, y). Letters print as capitals; characters
  /// outside the font print as '?'.
  void text(int x, int y, std::string_view text, Rgb colour, int scale = 1);
  /// The width `text` takes at `scale` [pixels].
  static int text_width(std::string_view text, int scale = 1);

  /// Writes a PNG (8-bit RGB) through a temporary file and a rename.
  /// @throws Error naming the path.
  void write_png(const std::string& path) const;
  /// The PNG file's bytes.
  std::string png_bytes() const;

 private:
  int width_, height_;
  std::vector<std::uint8_t> rgb_;
};

/// A perceptually ordered colour for t in [0, 1] (dark blue → yellow).
Rgb colour_map(double t);

/// Maps world x–y to pixels of a picture of a grid, +y up.
struct MapView {
  GridGeometry geometry{};
  double pixels_per_m{1.0};
  int width{1}, height{1};
  Eigen::Vector2d to_pixel(const Eigen::Vector2d& p_W) const;
  /// The world point at the centre of pixel (px, py).
  Eigen::Vector2d to_world(int px, int py) const;
};
/// A view of `geometry` whose longer side has `target_pixels` pixels.
MapView make_view(const GridGeometry& geometry, int target_pixels);

/// A top view of a foothold map: height as colour on valid cells, invalid
/// ones darkened, no support black. Scaled so the longer side has about
/// `target_pixels` pixels.
Image draw_foothold_map(const FootholdMap& map, int target_pixels, MapView* view = nullptr);

}  // namespace footfall::io
