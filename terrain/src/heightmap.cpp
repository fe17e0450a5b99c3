#include "footfall/terrain/heightmap.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string_view>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"

namespace footfall::terrain {

namespace {

[[noreturn]] void bad(const std::string& path, const std::string& what) {
  throw Error("heightmap " + quote_name(path) + ": " + what);
}

void check_import(const std::string& path, const HeightmapImport& im, bool uses_scale) {
  if (!(im.cell_m > 0.0) || !std::isfinite(im.cell_m))
    bad(path, "cell size must be positive and finite, got " + std::to_string(im.cell_m) + " m");
  if (uses_scale && (!(im.z_scale_m > 0.0) || !std::isfinite(im.z_scale_m)))
    bad(path, "z scale must be positive and finite, got " + std::to_string(im.z_scale_m) + " m");
  if (!im.origin_W.allFinite() || !std::isfinite(im.z_offset_m))
    bad(path, "origin and z offset must be finite");
}

/// Image rows run from +y down; the grid's j runs from −y up.
HeightGrid empty_grid(const HeightmapImport& im, int width, int height) {
  HeightGrid g;
  g.geometry.origin_W = im.origin_W;
  g.geometry.cell_m = im.cell_m;
  g.geometry.nx = width;
  g.geometry.ny = height;
  g.height_m.assign(g.geometry.cell_count(), std::numeric_limits<float>::quiet_NaN());
  return g;
}

/// Next whitespace-separated PGM header token, skipping # comments.
std::string_view header_token(std::string_view data, std::size_t& pos) {
  while (pos < data.size()) {
    const char c = data[pos];
    if (c == '#') {
      while (pos < data.size() && data[pos] != '\n') ++pos;
    } else if (c == ' ' || c == '\t' || c == '\n' || c == '\r') {
      ++pos;
    } else {
      break;
    }
  }
  const std::size_t start = pos;
  while (pos < data.size() && !std::isspace(static_cast<unsigned char>(data[pos]))) ++pos;
  return data.substr(start, pos - start);
}

long long parse_int(const std::string& path, std::string_view token, const char* field) {
  long long v = 0;
  const auto r = std::from_chars(token.data(), token.data() + token.size(), v);
  if (r.ec == std::errc::result_out_of_range && r.ptr == token.data() + token.size())
    bad(path, std::string("PGM header: ") + field + " " + quote_name(token) + " is too large");
  if (token.empty() || r.ec != std::errc() || r.ptr != token.data() + token.size())
    bad(path, std::string("PGM header: ") + field + " " + quote_name(token) + " is not an integer");
  return v;
}

void check_dimensions(const std::string& path, long long w, long long h,
                      const HeightmapImport& im) {
  if (w <= 0 || h <= 0)
    bad(path, "dimensions " + std::to_string(w) + " x " + std::to_string(h) + " are not positive");
  if (static_cast<double>(w) * static_cast<double>(h) > static_cast<double>(im.max_cells))
    bad(path, "dimensions " + std::to_string(w) + " x " + std::to_string(h) +
                  " exceed the limit of " + std::to_string(im.max_cells) + " cells");
}

}  // namespace

HeightGrid read_pgm_heightmap(const std::string& path, const HeightmapImport& im) {
  check_import(path, im, true);
  const std::string data = io::read_file(path, "heightmap");
  if (data.size() < 2 || data.compare(0, 2, "P5") != 0)
    bad(path, "not a binary PGM image (the file must start with P5)");
  std::size_t pos = 2;
  const long long w = parse_int(path, header_token(data, pos), "width");
  const long long h = parse_int(path, header_token(data, pos), "height");
  const long long maxval = parse_int(path, header_token(data, pos), "maxval");
  check_dimensions(path, w, h, im);
  if (maxval <= 0 || maxval > 65535)
    bad(path, "PGM maxval " + std::to_string(maxval) + " is outside 1..65535");
  if (pos >= data.size()) bad(path, "no pixel data after the header");
  ++pos;  // the single whitespace byte that ends the header
  const int bytes = maxval < 256 ? 1 : 2;
  const std::size_t need = static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * bytes;
  if (data.size() - pos < need)
    bad(path, std::to_string(w) + " x " + std::to_string(h) + " pixels need " +
                  std::to_string(need) + " bytes of data, the file has " +
                  std::to_string(data.size() - pos));
  HeightGrid g = empty_grid(im, static_cast<int>(w), static_cast<int>(h));
  const auto* p = reinterpret_cast<const unsigned char*>(data.data() + pos);
  for (int row = 0; row < h; ++row) {
    for (int col = 0; col < w; ++col) {
      const std::size_t k = (static_cast<std::size_t>(row) * w + col) * bytes;
      const unsigned grey = bytes == 1 ? p[k] : (unsigned{p[k]} << 8U) | p[k + 1];
      if (grey > static_cast<unsigned>(maxval))
        bad(path, "pixel (" + std::to_string(col) + ", " + std::to_string(row) +
                      ") = " + std::to_string(grey) + " exceeds maxval " + std::to_string(maxval));
      g.at(col, static_cast<int>(h) - 1 - row) = static_cast<float>(
          static_cast<double>(grey) / static_cast<double>(maxval) * im.z_scale_m + im.z_offset_m);
    }
  }
  return g;
}

namespace {

/// One line of heights, comma separated; an empty field is no support (NaN).
std::vector<float> csv_row(const std::string& path, std::string_view line, int line_no,
                           const HeightmapImport& im) {
  std::vector<float> row;
  for (std::size_t first = 0;;) {
    std::size_t end = line.find(',', first);
    if (end == std::string_view::npos) end = line.size();
    std::string_view field = line.substr(first, end - first);
    while (!field.empty() && field.front() == ' ') field.remove_prefix(1);
    while (!field.empty() && field.back() == ' ') field.remove_suffix(1);
    if (field.empty()) {
      row.push_back(std::numeric_limits<float>::quiet_NaN());  // no support
    } else {
      double value = 0.0;
      const auto r = std::from_chars(field.data(), field.data() + field.size(), value);
      if (r.ec != std::errc() || r.ptr != field.data() + field.size() || !std::isfinite(value))
        bad(path, "line " + std::to_string(line_no) + ", column " + std::to_string(row.size() + 1) +
                      ": " + quote_name(field) + " is not a finite height in metres");
      row.push_back(static_cast<float>(value + im.z_offset_m));
    }
    if (end == line.size()) return row;
    first = end + 1;
  }
}

}  // namespace

HeightGrid read_csv_heightmap(const std::string& path, const HeightmapImport& im) {
  check_import(path, im, false);
  const std::string data = io::read_file(path, "heightmap");
  std::vector<std::vector<float>> rows;
  std::size_t start = 0;
  int line_no = 0;
  while (start < data.size()) {
    std::size_t end = data.find('\n', start);
    if (end == std::string::npos) end = data.size();
    std::string_view line(data.data() + start, end - start);
    start = end + 1;
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty() || line.front() == '#') continue;
    std::vector<float> row = csv_row(path, line, line_no, im);
    if (!rows.empty() && row.size() != rows.front().size())
      bad(path, "line " + std::to_string(line_no) + " has " + std::to_string(row.size()) +
                    " columns, the first row has " + std::to_string(rows.front().size()));
    rows.push_back(std::move(row));
    check_dimensions(path, static_cast<long long>(rows.front().size()),
                     static_cast<long long>(rows.size()), im);
  }
  if (rows.empty()) bad(path, "no rows of heights");
  const int w = static_cast<int>(rows.front().size()), h = static_cast<int>(rows.size());
  HeightGrid g = empty_grid(im, w, h);
  for (int row = 0; row < h; ++row)
    for (int col = 0; col < w; ++col) g.at(col, h - 1 - row) = rows[row][col];
  return g;
}

HeightGrid read_heightmap(const std::string& path, const HeightmapImport& im) {
  if (path.ends_with(".pgm")) return read_pgm_heightmap(path, im);
  if (path.ends_with(".csv")) return read_csv_heightmap(path, im);
  bad(path, "unknown extension (expected .pgm or .csv)");
}

Eigen::Vector2d write_pgm_heightmap(const std::string& path, const HeightGrid& g) {
  g.validate("height grid for " + quote_name(path));
  float lo = std::numeric_limits<float>::infinity(), hi = -lo;
  for (float h : g.height_m) {
    if (std::isnan(h)) continue;
    lo = std::min(lo, h);
    hi = std::max(hi, h);
  }
  if (lo > hi) lo = hi = 0.0F;
  const double span = hi > lo ? hi - lo : 1.0;
  std::string out =
      "P5\n" + std::to_string(g.geometry.nx) + " " + std::to_string(g.geometry.ny) + "\n65535\n";
  out.reserve(out.size() + 2 * g.geometry.cell_count());
  for (int row = 0; row < g.geometry.ny; ++row) {
    for (int i = 0; i < g.geometry.nx; ++i) {
      const float h = g.at(i, g.geometry.ny - 1 - row);
      const unsigned grey =
          std::isnan(h) ? 0U : static_cast<unsigned>(std::lround((h - lo) / span * 65535.0));
      out.push_back(static_cast<char>(grey >> 8U));
      out.push_back(static_cast<char>(grey & 0xFFU));
    }
  }
  io::write_file_atomic(path, out);
  return {lo, hi};
}

void write_csv_heightmap(const std::string& path, const HeightGrid& g) {
  g.validate("height grid for " + quote_name(path));
  std::ostringstream out;
  out.precision(9);
  for (int row = 0; row < g.geometry.ny; ++row) {
    for (int i = 0; i < g.geometry.nx; ++i) {
      if (i > 0) out << ',';
      const float h = g.at(i, g.geometry.ny - 1 - row);
      if (!std::isnan(h)) out << h;
    }
    out << '\n';
  }
  io::write_file_atomic(path, out.str());
}

namespace {

[[noreturn]] void ihmc_fail(const std::string& path, const std::string& what) {
  throw Error("IHMC height map " + quote_name(path) + ": " + what);
}

/// The message: the one value of the document's one key (the message type name).
const nlohmann::json& ihmc_message(const std::string& path, const nlohmann::json& doc) {
  if (doc.is_discarded()) ihmc_fail(path, "not valid JSON");
  if (!doc.is_object() || doc.size() != 1)
    ihmc_fail(path, "expected one object keyed by the message type name");
  const nlohmann::json& message = doc.begin().value();
  if (!message.is_object()) ihmc_fail(path, "the message is not an object");
  return message;
}

/// The grid a message declares. IHMC's HeightMapTools: centre index
/// c = round(size / (2 res)), N = 2c + 1 cells a side, key = xi + yi·N,
/// cell centre = (index − c)·res + centre.
struct IhmcGrid {
  double resolution_m, size_m, centre_x_m, centre_y_m, ground_m;

  long long centre_index() const { return std::llround(size_m / (2.0 * resolution_m)); }
  long long side() const { return 2 * centre_index() + 1; }
};

/// `cell_sizes` are the message's values of "cell_size_in_meters" in order:
/// IHMC's older serialisation wrote that key twice, the xy resolution and
/// then the grid size, where the current one has "xy_resolution" and
/// "grid_size_xy". Without an estimated ground height, an older file's
/// unlisted cells have no data (no support).
IhmcGrid ihmc_grid(const std::string& path, const nlohmann::json& message,
                   const std::vector<nlohmann::json>& cell_sizes) {
  const auto finite = [&](const nlohmann::json& value, const std::string& key) {
    if (!value.is_number()) ihmc_fail(path, "'" + key + "' is not a number");
    const double number = value.get<double>();
    if (!std::isfinite(number)) ihmc_fail(path, "'" + key + "' is not finite");
    return number;
  };
  const auto number = [&](const char* key) {
    if (!message.contains(key) || !message.at(key).is_number())
      ihmc_fail(path, std::string("missing number '") + key + "'");
    return finite(message.at(key), key);
  };
  const bool older = !message.contains("xy_resolution") && !cell_sizes.empty();
  if (older && cell_sizes.size() != 2)
    ihmc_fail(path, "'cell_size_in_meters' appears " +
                        (cell_sizes.size() == 1 ? std::string("once")
                                                : std::to_string(cell_sizes.size()) + " times") +
                        "; IHMC's older serialisation has it twice (the xy resolution, then the "
                        "grid size), and the current one has 'xy_resolution' and 'grid_size_xy' "
                        "instead");
  IhmcGrid grid{};
  grid.resolution_m =
      older ? finite(cell_sizes[0], "cell_size_in_meters (1st)") : number("xy_resolution");
  grid.size_m = older ? finite(cell_sizes[1], "cell_size_in_meters (2nd)") : number("grid_size_xy");
  grid.centre_x_m = number("grid_center_x");
  grid.centre_y_m = number("grid_center_y");
  grid.ground_m = older && !message.contains("estimated_ground_height")
                      ? std::numeric_limits<double>::quiet_NaN()
                      : number("estimated_ground_height");
  const double res = grid.resolution_m, size = grid.size_m;
  if (!(res > 0.0)) ihmc_fail(path, "xy_resolution must be positive, got " + std::to_string(res));
  if (!(size > 0.0)) ihmc_fail(path, "grid_size_xy must be positive, got " + std::to_string(size));
  // N = 2·round(size / (2 res)) + 1 cells a side, checked before it is an integer.
  const double side = 2.0 * std::round(size / (2.0 * res)) + 1.0;
  if (!(side * side <= static_cast<double>(kMaxIhmcCells))) {
    char text[200];
    std::snprintf(text, sizeof text,
                  "grid_size_xy %g at xy_resolution %g makes %.6g x %.6g cells, over the limit "
                  "of %zu cells",
                  size, res, side, side, kMaxIhmcCells);
    ihmc_fail(path, text);
  }
  return grid;
}

/// Sets each keyed cell's height; the others keep the ground height.
void set_keyed_heights(const std::string& path, const nlohmann::json& message, long long n,
                       HeightGrid& g) {
  if (!message.contains("keys") || !message.at("keys").is_array() || !message.contains("heights") ||
      !message.at("heights").is_array())
    ihmc_fail(path, "missing arrays 'keys' and 'heights'");
  const auto& keys = message.at("keys");
  const auto& heights = message.at("heights");
  if (keys.size() != heights.size())
    ihmc_fail(path, std::to_string(keys.size()) + " keys but " + std::to_string(heights.size()) +
                        " heights");
  for (std::size_t k = 0; k < keys.size(); ++k) {
    if (!keys[k].is_number_integer())
      ihmc_fail(path, "key " + std::to_string(k) + " is not an integer");
    if (!heights[k].is_number())
      ihmc_fail(path, "height " + std::to_string(k) + " is not a number");
    // An unsigned key over LLONG_MAX is read as unsigned: never wrapped to a negative.
    const bool huge = keys[k].is_number_unsigned() &&
                      keys[k].get<unsigned long long>() >
                          static_cast<unsigned long long>(std::numeric_limits<long long>::max());
    const long long key = huge ? -1 : keys[k].get<long long>();
    const double h = heights[k].get<double>();
    if (huge || key < 0 || key >= n * n)
      ihmc_fail(path, "key " + keys[k].dump() + " is off the " + std::to_string(n) + " x " +
                          std::to_string(n) + " grid");
    if (!std::isfinite(h)) ihmc_fail(path, "height " + std::to_string(k) + " is not finite");
    g.height_m[static_cast<std::size_t>(key)] = static_cast<float>(h);  // key = xi + yi·N
  }
}

}  // namespace

HeightGrid read_ihmc_heightmap(const std::string& path) {
  const std::string text = io::read_file(path, "IHMC height map");  // under kMaxInputBytes
  // A JSON object keeps only the last of equal keys, so the values of
  // "cell_size_in_meters" in the message (depth 2) are collected in order as it is parsed.
  std::vector<nlohmann::json> cell_sizes;
  bool cell_size_key = false;
  const nlohmann::json::parser_callback_t collect =
      [&](int depth, nlohmann::json::parse_event_t event, nlohmann::json& parsed) {
        if (depth == 2 && event == nlohmann::json::parse_event_t::key)
          cell_size_key = parsed == "cell_size_in_meters";
        else if (depth == 2 && event == nlohmann::json::parse_event_t::value && cell_size_key)
          cell_sizes.push_back(parsed);
        return true;
      };
  const nlohmann::json doc = nlohmann::json::parse(text, collect, /*allow_exceptions=*/false);
  const nlohmann::json& message = ihmc_message(path, doc);
  const IhmcGrid grid = ihmc_grid(path, message, cell_sizes);
  const long long c = grid.centre_index();
  const long long n = grid.side();
  HeightGrid g;
  g.geometry.cell_m = grid.resolution_m;
  g.geometry.nx = g.geometry.ny = static_cast<int>(n);
  g.geometry.origin_W = {grid.centre_x_m - (static_cast<double>(c) + 0.5) * grid.resolution_m,
                         grid.centre_y_m - (static_cast<double>(c) + 0.5) * grid.resolution_m};
  g.height_m.assign(g.geometry.cell_count(), static_cast<float>(grid.ground_m));
  set_keyed_heights(path, message, n, g);
  return g;
}

}  // namespace footfall::terrain
