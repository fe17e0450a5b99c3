#include "footfall/model/level_areas.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <deque>

namespace footfall {

namespace {

constexpr std::array<std::array<int, 2>, 4> kNeighbours{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};

/// The options with every zero replaced by the value the map implies.
LevelAreaOptions resolved(const FootholdMap& map, LevelAreaOptions o) {
  const FootholdOptions& f = map.options();
  const double cell = map.geometry().cell_m;
  if (o.band_m <= 0.0) o.band_m = 1.01 * f.height_resolution_m + 3.0 * map.noise_m() + 1e-3;
  if (o.border_m <= 0.0)
    o.border_m = std::max(f.foot_radius_m, cell) + f.min_edge_distance_m + cell;
  return o;
}

/// A seed is a cell whose height is the median of its 3 × 3 neighbourhood's
/// supported heights: an area does not grow from an outlier.
bool is_seed(const FootholdMap& map, int i, int j) {
  const GridGeometry& g = map.geometry();
  const float centre = map.cell(i, j).height_m;
  int n = 0, below = 0, above = 0;
  for (int b = std::max(0, j - 1); b <= std::min(g.ny - 1, j + 1); ++b)
    for (int a = std::max(0, i - 1); a <= std::min(g.nx - 1, i + 1); ++a) {
      const float h = map.cell(a, b).height_m;
      if (std::isnan(h)) continue;
      ++n;
      below += h < centre ? 1 : 0;
      above += h > centre ? 1 : 0;
    }
  return n >= 5 && 2 * below <= n && 2 * above <= n;
}

/// Grows areas from seeds (in scan order) over 4-connected cells within
/// `band_m` of the seed's height and of the neighbour they grow from;
/// returns each cell's area (−1 none).
std::vector<int> grow_areas(const FootholdMap& map, double band_m, int& count) {
  const GridGeometry& g = map.geometry();
  std::vector<int> label(g.cell_count(), -1);
  std::deque<std::array<int, 2>> queue;
  count = 0;
  for (int j0 = 0; j0 < g.ny; ++j0) {
    for (int i0 = 0; i0 < g.nx; ++i0) {
      const std::size_t k0 = static_cast<std::size_t>(j0) * g.nx + i0;
      if (label[k0] >= 0 || std::isnan(map.cell(i0, j0).height_m) || !is_seed(map, i0, j0))
        continue;
      const float seed = map.cell(i0, j0).height_m;
      label[k0] = count;
      queue.push_back({i0, j0});
      while (!queue.empty()) {
        const auto [i, j] = queue.front();
        queue.pop_front();
        for (const auto& d : kNeighbours) {
          const int a = i + d[0], b = j + d[1];
          if (a < 0 || b < 0 || a >= g.nx || b >= g.ny) continue;
          const std::size_t k = static_cast<std::size_t>(b) * g.nx + a;
          const float h = map.cell(a, b).height_m;
          if (label[k] >= 0 || std::isnan(h) || std::abs(h - seed) > band_m ||
              std::abs(h - map.cell(i, j).height_m) > band_m)
            continue;
          label[k] = count;
          queue.push_back({a, b});
        }
      }
      ++count;
    }
  }
  return label;
}

/// Which areas are large and level: at least `min_cells` cells, and a
/// least-squares plane through them tilted at most `max_tilt_rad`.
std::vector<bool> level_areas(const FootholdMap& map, const std::vector<int>& label, int count,
                              double max_tilt_rad, std::size_t min_cells) {
  const GridGeometry& g = map.geometry();
  std::vector<Eigen::Matrix3d> A(static_cast<std::size_t>(count), Eigen::Matrix3d::Zero());
  std::vector<Eigen::Vector3d> b(static_cast<std::size_t>(count), Eigen::Vector3d::Zero());
  std::vector<std::size_t> cells(static_cast<std::size_t>(count), 0);
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const int l = label[static_cast<std::size_t>(j) * g.nx + i];
      if (l < 0) continue;
      const auto u = static_cast<std::size_t>(l);
      const Eigen::Vector3d row(i * g.cell_m, j * g.cell_m, 1.0);
      A[u] += row * row.transpose();
      b[u] += row * map.cell(i, j).height_m;
      ++cells[u];
    }
  std::vector<bool> level(static_cast<std::size_t>(count), false);
  for (std::size_t u = 0; u < level.size(); ++u) {
    if (cells[u] < min_cells) continue;
    const Eigen::Vector3d p = A[u].ldlt().solve(b[u]);
    level[u] = std::atan(std::hypot(p.x(), p.y())) <= max_tilt_rad;
  }
  return level;
}

/// Chessboard distance in cells to the nearest cell outside the cell's own
/// area (two passes of a chamfer transform), capped at `cap`.
std::vector<int> distance_to_border(const GridGeometry& g, const std::vector<int>& area, int cap) {
  std::vector<int> d(area.size(), 0);
  const auto at = [&](int i, int j) -> int& { return d[static_cast<std::size_t>(j) * g.nx + i]; };
  const auto same = [&](int i, int j, int a, int b) {
    return a >= 0 && b >= 0 && a < g.nx && b < g.ny &&
           area[static_cast<std::size_t>(j) * g.nx + i] ==
               area[static_cast<std::size_t>(b) * g.nx + a];
  };
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      if (area[static_cast<std::size_t>(j) * g.nx + i] < 0) continue;
      int v = cap;
      for (const auto& o : std::array<std::array<int, 2>, 4>{{{-1, 0}, {0, -1}, {-1, -1}, {1, -1}}})
        v = std::min(v, same(i, j, i + o[0], j + o[1]) ? at(i + o[0], j + o[1]) + 1 : 0);
      at(i, j) = v;
    }
  for (int j = g.ny - 1; j >= 0; --j)
    for (int i = g.nx - 1; i >= 0; --i) {
      if (area[static_cast<std::size_t>(j) * g.nx + i] < 0) continue;
      int v = at(i, j);
      for (const auto& o : std::array<std::array<int, 2>, 4>{{{1, 0}, {0, 1}, {1, 1}, {-1, 1}}})
        v = std::min(v, same(i, j, i + o[0], j + o[1]) ? at(i + o[0], j + o[1]) + 1 : 0);
      at(i, j) = v;
    }
  return d;
}

}  // namespace

std::vector<std::uint8_t> level_area_mask(const FootholdMap& map, const LevelAreaOptions& given) {
  const LevelAreaOptions o = resolved(map, given);
  const GridGeometry& g = map.geometry();
  int count = 0;
  std::vector<int> label = grow_areas(map, o.band_m, count);
  const auto min_cells = static_cast<std::size_t>(o.min_area_m2 / (g.cell_m * g.cell_m));
  const std::vector<bool> level = level_areas(map, label, count, o.max_tilt_rad, min_cells);
  for (int& l : label)
    if (l >= 0 && !level[static_cast<std::size_t>(l)]) l = -1;
  const int border_cells = static_cast<int>(std::ceil(o.border_m / g.cell_m));
  const std::vector<int> d = distance_to_border(g, label, border_cells + 1);
  std::vector<std::uint8_t> mask(label.size(), 0);
  for (std::size_t k = 0; k < label.size(); ++k)
    mask[k] = label[k] >= 0 && d[k] > border_cells ? 1 : 0;
  return mask;
}

LevelAreaShare valid_share_on_level_areas(const FootholdMap& map, const LevelAreaOptions& given) {
  const std::vector<std::uint8_t> mask = level_area_mask(map, given);
  LevelAreaShare share;
  for (std::size_t k = 0; k < mask.size(); ++k) {
    if (mask[k] == 0) continue;
    ++share.cells;
    share.valid += map.cells()[k].valid() ? 1 : 0;
  }
  // Count the areas that keep an interior.
  const LevelAreaOptions o = resolved(map, given);
  int count = 0;
  const std::vector<int> label = grow_areas(map, o.band_m, count);
  std::vector<bool> seen(static_cast<std::size_t>(count), false);
  for (std::size_t k = 0; k < mask.size(); ++k)
    if (mask[k] != 0 && !seen[static_cast<std::size_t>(label[k])]) {
      seen[static_cast<std::size_t>(label[k])] = true;
      ++share.areas;
    }
  return share;
}

}  // namespace footfall
