#pragma once
// A PNG read back by cairo, for the tests of the plan pictures and the suite
// charts.

#include <cairo.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "footfall/io/image.hpp"

namespace footfall::testing {

struct DecodedPng {
  cairo_status_t status{CAIRO_STATUS_READ_ERROR};
  int width{0}, height{0};
  cairo_format_t format{CAIRO_FORMAT_INVALID};
  std::vector<io::Rgb> pixels;  ///< row by row from the top, alpha dropped

  /// The pixel under picture coordinates `p` [px] (a test failure outside).
  io::Rgb at(const Eigen::Vector2d& p) const {
    const int x = static_cast<int>(std::floor(p.x())), y = static_cast<int>(std::floor(p.y()));
    const bool inside = x >= 0 && y >= 0 && x < width && y < height;
    EXPECT_TRUE(inside) << x << ", " << y;
    if (!inside) return {0, 0, 0};
    return pixels[static_cast<std::size_t>(y) * width + x];
  }
  int count(const io::Rgb& c) const {
    return static_cast<int>(std::count(pixels.begin(), pixels.end(), c));
  }
};

inline DecodedPng decode_png(const std::string& bytes) {
  struct Reader {
    const std::string* data;
    std::size_t pos;
  } reader{&bytes, 0};
  cairo_surface_t* s = cairo_image_surface_create_from_png_stream(
      [](void* closure, unsigned char* out, unsigned int n) {
        auto* r = static_cast<Reader*>(closure);
        if (r->pos + n > r->data->size()) return CAIRO_STATUS_READ_ERROR;
        std::copy_n(r->data->data() + r->pos, n, out);
        r->pos += n;
        return CAIRO_STATUS_SUCCESS;
      },
      &reader);
  DecodedPng d;
  d.status = cairo_surface_status(s);
  if (d.status == CAIRO_STATUS_SUCCESS) {
    cairo_surface_flush(s);
    d.width = cairo_image_surface_get_width(s);
    d.height = cairo_image_surface_get_height(s);
    d.format = cairo_image_surface_get_format(s);
    const int stride = cairo_image_surface_get_stride(s);
    const unsigned char* data = cairo_image_surface_get_data(s);
    for (int y = 0; y < d.height; ++y)
      for (int x = 0; x < d.width; ++x) {
        std::uint32_t v;
        std::copy_n(data + static_cast<std::ptrdiff_t>(y) * stride + 4 * x, 4,
                    reinterpret_cast<unsigned char*>(&v));
        d.pixels.push_back({static_cast<std::uint8_t>(v >> 16U), static_cast<std::uint8_t>(v >> 8U),
                            static_cast<std::uint8_t>(v)});
      }
  }
  cairo_surface_destroy(s);
  return d;
}

}  // namespace footfall::testing
