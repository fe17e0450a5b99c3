#pragma once
/// @file
/// A small RGB raster, written as PNG: the terrain pictures (`footfall terrain
/// ... --png`), and the height colour map the cairo pictures share. Pixel
/// (0, 0) is the top-left corner.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "footfall/model/foothold_map.hpp"

namespace footfall::io {

/// A colour: red, green, blue, 0–255 each.
using Rgb = std::array<std::uint8_t, 3>;

/// A width × height picture of 8-bit RGB pixels, filled with one colour at first.
class Image {
 public:
  /// @throws Error for a size that is not positive or above 16384 a side.
  Image(int width, int height, Rgb fill = {255, 255, 255});

  int width() const { return width_; }    ///< in pixels
  int height() const { return height_; }  ///< in pixels
  /// The colour of pixel (x, y). @throws Error outside the image.
  Rgb pixel(int x, int y) const;
  /// Sets a pixel; outside the image nothing happens.
  void set(int x, int y, Rgb colour);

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
  GridGeometry geometry{};   ///< the grid drawn; its min corner is the bottom-left pixel corner
  double pixels_per_m{1.0};  ///< scale [pixels/m]
  int width{1};              ///< picture width [pixels]
  int height{1};             ///< picture height [pixels]
  /// The pixel coordinates of a world point (fractional; y grows downwards).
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
