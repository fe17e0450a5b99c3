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

void Image::line(double x0, double y0, double x1, double y1, Rgb c, int thickness) {
  if (!std::isfinite(x0) || !std::isfinite(y0) || !std::isfinite(x1) || !std::isfinite(y1)) return;
  const double len = std::hypot(x1 - x0, y1 - y0);
  const int n = std::min(4 * kMaxSide, static_cast<int>(std::ceil(len * 2.0)) + 1);
  const double r = 0.5 * (thickness - 1);
  for (int k = 0; k <= n; ++k) {
    const double t = static_cast<double>(k) / n;
    const double x = x0 + t * (x1 - x0), y = y0 + t * (y1 - y0);
    if (thickness <= 1)
      set(static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y)), c);
    else
      disc(x, y, r + 0.5, c);
  }
}

void Image::disc(double cx, double cy, double radius, Rgb c) {
  if (!std::isfinite(cx) || !std::isfinite(cy) || !(radius > 0.0)) return;
  const int r = static_cast<int>(std::ceil(std::min(radius, 1.0 * kMaxSide)));
  const int px = static_cast<int>(std::lround(cx)), py = static_cast<int>(std::lround(cy));
  for (int dy = -r; dy <= r; ++dy)
    for (int dx = -r; dx <= r; ++dx)
      if (std::hypot(px + dx - cx, py + dy - cy) <= radius) set(px + dx, py + dy, c);
}

namespace {

// A 5×7 font: seven rows per glyph, bit 4 the leftmost column.
struct Glyph {
  char c;
  std::array<std::uint8_t, 7> rows;
};
constexpr std::array<Glyph, 50> kFont{{
    {' ', {0, 0, 0, 0, 0, 0, 0}},
    {'0', {0x0E, 0x11, 0x13, 0x15, 0x19, 0x11, 0x0E}},
    {'1', {0x04, 0x0C, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'2', {0x0E, 0x11, 0x01, 0x02, 0x04, 0x08, 0x1F}},
    {'3', {0x1F, 0x02, 0x04, 0x02, 0x01, 0x11, 0x0E}},
    {'4', {0x02, 0x06, 0x0A, 0x12, 0x1F, 0x02, 0x02}},
    {'5', {0x1F, 0x10, 0x1E, 0x01, 0x01, 0x11, 0x0E}},
    {'6', {0x06, 0x08, 0x10, 0x1E, 0x11, 0x11, 0x0E}},
    {'7', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x08, 0x08}},
    {'8', {0x0E, 0x11, 0x11, 0x0E, 0x11, 0x11, 0x0E}},
    {'9', {0x0E, 0x11, 0x11, 0x0F, 0x01, 0x02, 0x0C}},
    {'A', {0x0E, 0x11, 0x11, 0x11, 0x1F, 0x11, 0x11}},
    {'B', {0x1E, 0x11, 0x11, 0x1E, 0x11, 0x11, 0x1E}},
    {'C', {0x0E, 0x11, 0x10, 0x10, 0x10, 0x11, 0x0E}},
    {'D', {0x1C, 0x12, 0x11, 0x11, 0x11, 0x12, 0x1C}},
    {'E', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x1F}},
    {'F', {0x1F, 0x10, 0x10, 0x1E, 0x10, 0x10, 0x10}},
    {'G', {0x0E, 0x11, 0x10, 0x17, 0x11, 0x11, 0x0F}},
    {'H', {0x11, 0x11, 0x11, 0x1F, 0x11, 0x11, 0x11}},
    {'I', {0x0E, 0x04, 0x04, 0x04, 0x04, 0x04, 0x0E}},
    {'J', {0x07, 0x02, 0x02, 0x02, 0x02, 0x12, 0x0C}},
    {'K', {0x11, 0x12, 0x14, 0x18, 0x14, 0x12, 0x11}},
    {'L', {0x10, 0x10, 0x10, 0x10, 0x10, 0x10, 0x1F}},
    {'M', {0x11, 0x1B, 0x15, 0x15, 0x11, 0x11, 0x11}},
    {'N', {0x11, 0x11, 0x19, 0x15, 0x13, 0x11, 0x11}},
    {'O', {0x0E, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'P', {0x1E, 0x11, 0x11, 0x1E, 0x10, 0x10, 0x10}},
    {'Q', {0x0E, 0x11, 0x11, 0x11, 0x15, 0x12, 0x0D}},
    {'R', {0x1E, 0x11, 0x11, 0x1E, 0x14, 0x12, 0x11}},
    {'S', {0x0F, 0x10, 0x10, 0x0E, 0x01, 0x01, 0x1E}},
    {'T', {0x1F, 0x04, 0x04, 0x04, 0x04, 0x04, 0x04}},
    {'U', {0x11, 0x11, 0x11, 0x11, 0x11, 0x11, 0x0E}},
    {'V', {0x11, 0x11, 0x11, 0x11, 0x11, 0x0A, 0x04}},
    {'W', {0x11, 0x11, 0x11, 0x15, 0x15, 0x15, 0x0A}},
    {'X', {0x11, 0x11, 0x0A, 0x04, 0x0A, 0x11, 0x11}},
    {'Y', {0x11, 0x11, 0x11, 0x0A, 0x04, 0x04, 0x04}},
    {'Z', {0x1F, 0x01, 0x02, 0x04, 0x08, 0x10, 0x1F}},
    {'.', {0, 0, 0, 0, 0, 0x0C, 0x0C}},
    {',', {0, 0, 0, 0, 0x0C, 0x04, 0x08}},
    {'-', {0, 0, 0, 0x1F, 0, 0, 0}},
    {'_', {0, 0, 0, 0, 0, 0, 0x1F}},
    {'%', {0x18, 0x19, 0x02, 0x04, 0x08, 0x13, 0x03}},
    {'/', {0, 0x01, 0x02, 0x04, 0x08, 0x10, 0}},
    {'(', {0x02, 0x04, 0x08, 0x08, 0x08, 0x04, 0x02}},
    {')', {0x08, 0x04, 0x02, 0x02, 0x02, 0x04, 0x08}},
    {':', {0, 0x0C, 0x0C, 0, 0x0C, 0x0C, 0}},
    {'+', {0, 0x04, 0x04, 0x1F, 0x04, 0x04, 0}},
    {'=', {0, 0, 0x1F, 0, 0x1F, 0, 0}},
    {'<', {0x02, 0x04, 0x08, 0x10, 0x08, 0x04, 0x02}},
    {'?', {0x0E, 0x11, 0x01, 0x02, 0x04, 0, 0x04}},
}};

const Glyph& glyph(char c) {
  if (c >= 'a' && c <= 'z') c = static_cast<char>(c - 'a' + 'A');
  for (const Glyph& g : kFont)
    if (g.c == c) return g;
  return kFont.back();  // '?'
}

constexpr int kAdvance = 6;  // 5 columns and a space

}  // namespace

void Image::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  x0 = std::max(x0, 0);
  y0 = std::max(y0, 0);
  x1 = std::min(x1, width_);
  y1 = std::min(y1, height_);
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) set(x, y, c);
}

void Image::text(int x, int y, std::string_view s, Rgb c, int scale) {
  scale = std::clamp(scale, 1, 16);
  for (char ch : s) {
    const Glyph& g = glyph(ch);
    for (int row = 0; row < 7; ++row)
      for (int col = 0; col < 5; ++col)
        if ((g.rows[static_cast<std::size_t>(row)] >> (4 - col)) & 1)
          fill_rect(x + col * scale, y + row * scale, x + (col + 1) * scale, y + (row + 1) * scale,
                    c);
    x += kAdvance * scale;
  }
}

int Image::text_width(std::string_view s, int scale) {
  return static_cast<int>(s.size()) * kAdvance * std::clamp(scale, 1, 16) -
         (s.empty() ? 0 : std::clamp(scale, 1, 16));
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
