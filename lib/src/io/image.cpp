#include "footfall/io/image.hpp"

#include <zlib.h>

#include <algorithm>
#include <cmath>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"

namespace footfall::io {

namespace {

constexpr int kMaxSide = 16384;

void put_u32(std::string& out, std::uint32_t v) {
  for (int shift = 24; shift >= 0; shift -= 8)
    out.push_back(static_cast<char>((v >> shift) & 0xFFU));
}

void put_chunk(std::string& out, const char* type, const std::string& data) {
  put_u32(out, static_cast<std::uint32_t>(data.size()));
  const std::size_t start = out.size();
  out.append(type, 4);
  out += data;
  const auto crc = crc32(0L, reinterpret_cast<const Bytef*>(out.data() + start),
                         static_cast<uInt>(out.size() - start));
  put_u32(out, static_cast<std::uint32_t>(crc));
}

}  // namespace

Image::Image(int width, int height, Rgb fill) : width_(width), height_(height) {
  if (width <= 0 || height <= 0 || width > kMaxSide || height > kMaxSide)
    throw Error("image: size " + std::to_string(width) + " x " + std::to_string(height) +
                " is outside 1.." + std::to_string(kMaxSide));
  rgb_.resize(static_cast<std::size_t>(width) * height * 3);
  for (std::size_t k = 0; k < rgb_.size(); k += 3) std::copy(fill.begin(), fill.end(), &rgb_[k]);
}

Rgb Image::pixel(int x, int y) const {
  FOOTFALL_CHECK(x >= 0 && y >= 0 && x < width_ && y < height_, x, y);
  const std::size_t k = (static_cast<std::size_t>(y) * width_ + x) * 3;
  return {rgb_[k], rgb_[k + 1], rgb_[k + 2]};
}

void Image::set(int x, int y, Rgb c) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  const std::size_t k = (static_cast<std::size_t>(y) * width_ + x) * 3;
  rgb_[k] = c[0];
  rgb_[k + 1] = c[1];
  rgb_[k + 2] = c[2];
}

std::string Image::png_bytes() const {
  std::string raw;
  raw.reserve(static_cast<std::size_t>(height_) * (1 + 3 * width_));
  for (int y = 0; y < height_; ++y) {
    raw.push_back('\0');  // filter type: none
    raw.append(reinterpret_cast<const char*>(&rgb_[static_cast<std::size_t>(y) * width_ * 3]),
               static_cast<std::size_t>(width_) * 3);
  }
  uLongf size = compressBound(static_cast<uLong>(raw.size()));
  std::string z(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(z.data()), &size,
                reinterpret_cast<const Bytef*>(raw.data()), static_cast<uLong>(raw.size()),
                6) != Z_OK)
    throw Error("image: compression failed");
  z.resize(size);
  std::string out("\x89PNG\r\n\x1a\n", 8);
  std::string header;
  put_u32(header, static_cast<std::uint32_t>(width_));
  put_u32(header, static_cast<std::uint32_t>(height_));
  header += std::string("\x08\x02\x00\x00\x00", 5);  // 8-bit RGB, deflate, no interlace
  put_chunk(out, "IHDR", header);
  put_chunk(out, "IDAT", z);
  put_chunk(out, "IEND", std::string());
  return out;
}

void Image::write_png(const std::string& path) const { write_file_atomic(path, png_bytes()); }

Rgb colour_map(double t) {
  // A few stops of a viridis-like map, linearly blended.
  static constexpr std::array<std::array<double, 3>, 5> kStops{
      {{68, 1, 84}, {59, 82, 139}, {33, 145, 140}, {94, 201, 98}, {253, 231, 37}}};
  if (!std::isfinite(t)) t = 0.0;
  t = std::clamp(t, 0.0, 1.0) * (kStops.size() - 1);
  const auto k = std::min<std::size_t>(static_cast<std::size_t>(t), kStops.size() - 2);
  const double f = t - static_cast<double>(k);
  Rgb c{};
  for (int i = 0; i < 3; ++i)
    c[i] = static_cast<std::uint8_t>(
        std::lround(kStops[k][i] + f * (kStops[k + 1][i] - kStops[k][i])));
  return c;
}

MapView make_view(const GridGeometry& geometry, int target_pixels) {
  FOOTFALL_CHECK(target_pixels > 0 && target_pixels <= kMaxSide, target_pixels);
  geometry.validate("picture");
  MapView v;
  v.geometry = geometry;
  const Eigen::Vector2d size = geometry.max_W() - geometry.origin_W;
  v.pixels_per_m = target_pixels / std::max(size.x(), size.y());
  v.width = std::clamp(static_cast<int>(std::lround(size.x() * v.pixels_per_m)), 1, kMaxSide);
  v.height = std::clamp(static_cast<int>(std::lround(size.y() * v.pixels_per_m)), 1, kMaxSide);
  return v;
}

Eigen::Vector2d MapView::to_pixel(const Eigen::Vector2d& p) const {
  return {(p.x() - geometry.origin_W.x()) * pixels_per_m,
          height - (p.y() - geometry.origin_W.y()) * pixels_per_m};
}

Eigen::Vector2d MapView::to_world(int px, int py) const {
  return {geometry.origin_W.x() + (px + 0.5) / pixels_per_m,
          geometry.origin_W.y() + (height - py - 0.5) / pixels_per_m};
}

Image draw_foothold_map(const FootholdMap& map, int target_pixels, MapView* view_out) {
  const MapView view = make_view(map.geometry(), target_pixels);
  Image img(view.width, view.height, {0, 0, 0});
  const Eigen::Vector2d range = map.height_range();
  const double lo = std::isfinite(range[0]) ? range[0] : 0.0;
  const double span = std::isfinite(range[1]) && range[1] > lo ? range[1] - lo : 1.0;
  for (int py = 0; py < view.height; ++py) {
    for (int px = 0; px < view.width; ++px) {
      const Eigen::Vector2d p = view.to_world(px, py);
      const FootholdCell* c = map.at(p.x(), p.y());
      if (c == nullptr || c->reason == FootholdReason::kNoSupport) continue;  // black
      Rgb colour = colour_map((c->height_m - lo) / span);
      if (!c->valid())  // invalid: a dark red tint
        colour = {static_cast<std::uint8_t>(90 + colour[0] / 4),
                  static_cast<std::uint8_t>(colour[1] / 5),
                  static_cast<std::uint8_t>(colour[2] / 5)};
      img.set(px, py, colour);
    }
  }
  if (view_out != nullptr) *view_out = view;
  return img;
}

}  // namespace footfall::io
