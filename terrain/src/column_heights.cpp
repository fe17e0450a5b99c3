// Sampling an octree into heights: the grid, the columns each leaf covers,
// and each column's surface.

#include "column_heights.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <string>

#include "footfall/error.hpp"

namespace footfall::terrain::detail {

namespace {

/// Refuses a sampling grid of nx × ny columns over kMaxSampleColumns before
/// any work (and before the counts are converted to int).
void check_sample_size(double nx, double ny, double cell_m) {
  if (nx * ny <= static_cast<double>(kMaxSampleColumns)) return;
  std::ostringstream m;
  m.precision(15);
  m << "terrain sample: a " << nx << " x " << ny << " grid of " << cell_m
    << " m cells is over the limit of " << kMaxSampleColumns << " columns; use a coarser cell";
  throw Error(m.str());
}

/// Columns i0 … i1 × j0 … j1 (empty when i1 < i0 or j1 < j0).
struct ColumnRange {
  int i0, i1, j0, j1;
  std::size_t count() const {
    return static_cast<std::size_t>(std::max(0, i1 - i0 + 1)) *
           static_cast<std::size_t>(std::max(0, j1 - j0 + 1));
  }
};

/// The columns a leaf (centre p, side size_m) fills, clipped to the grid.
ColumnRange leaf_columns(const Eigen::Vector3d& p, double size_m, const GridGeometry& grid) {
  // OctoMap gives leaf centres as floats (about 1e-7 relative error): a
  // column centre on a leaf boundary must not fall between the two leaves.
  constexpr double kEps = 1e-4;  // in cells
  const double cell = grid.cell_m;
  const double u = (p.x() - grid.origin_W.x()) / cell, v = (p.y() - grid.origin_W.y()) / cell;
  const double half = 0.5 * size_m / cell;
  ColumnRange r{};
  if (size_m < cell) {
    // Every column the leaf overlaps: a column wider than the voxels may
    // hold no voxel centre of a layer when the two grids do not align.
    r.i0 = static_cast<int>(std::floor(u - half + kEps));
    r.i1 = static_cast<int>(std::ceil(u + half - kEps)) - 1;
    r.j0 = static_cast<int>(std::floor(v - half + kEps));
    r.j1 = static_cast<int>(std::ceil(v + half - kEps)) - 1;
  } else {
    // A column centre on the boundary of two leaves belongs to both.
    r.i0 = static_cast<int>(std::ceil(u - half - 0.5 - kEps));
    r.i1 = static_cast<int>(std::ceil(u + half - 0.5 + kEps)) - 1;
    r.j0 = static_cast<int>(std::ceil(v - half - 0.5 - kEps));
    r.j1 = static_cast<int>(std::ceil(v + half - 0.5 + kEps)) - 1;
  }
  r.i0 = std::max(r.i0, 0);
  r.j0 = std::max(r.j0, 0);
  r.i1 = std::min(r.i1, grid.nx - 1);
  r.j1 = std::min(r.j1, grid.ny - 1);
  return r;
}

/// The highest block top under the ceiling limit with enough room above;
/// NaN for none. `blocks` are one column's merged spans, bottom up.
float surface_of(const std::vector<Span>& blocks, const SampleOptions& options) {
  for (std::size_t k = blocks.size(); k-- > 0;) {
    const double top = blocks[k].z_hi;
    if (top > options.max_surface_z_m) continue;
    const double room =
        k + 1 < blocks.size() ? blocks[k + 1].z_lo - top : std::numeric_limits<double>::infinity();
    if (room >= options.ceiling_clearance_m) return static_cast<float>(top);
  }
  return std::numeric_limits<float>::quiet_NaN();
}

}  // namespace

GridGeometry sample_geometry(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, double cell_m) {
  GridGeometry grid;
  grid.cell_m = cell_m;
  grid.origin_W = {std::floor(lo.x() / cell_m + 1e-9) * cell_m,
                   std::floor(lo.y() / cell_m + 1e-9) * cell_m};
  const double nx = std::max(1.0, std::ceil((hi.x() - grid.origin_W.x()) / cell_m - 1e-9));
  const double ny = std::max(1.0, std::ceil((hi.y() - grid.origin_W.y()) / cell_m - 1e-9));
  check_sample_size(nx, ny, cell_m);
  grid.nx = static_cast<int>(nx);
  grid.ny = static_cast<int>(ny);
  return grid;
}

void add_leaf_spans(std::vector<Span>& spans, const Eigen::Vector3d& p, double size_m,
                    const GridGeometry& grid) {
  const ColumnRange columns = leaf_columns(p, size_m, grid);
  const auto z_lo = static_cast<float>(p.z() - 0.5 * size_m);
  const auto z_hi = static_cast<float>(p.z() + 0.5 * size_m);
  if (spans.size() + columns.count() > kMaxSampleSpans)
    throw Error("terrain sample: the octree's leaves cover over the limit of " +
                std::to_string(kMaxSampleSpans) + " grid columns in all; use a coarser " +
                "cell or a smaller window");
  for (int j = columns.j0; j <= columns.j1; ++j)
    for (int i = columns.i0; i <= columns.i1; ++i)
      spans.push_back({static_cast<std::uint32_t>(j * grid.nx + i), z_lo, z_hi});
}

void fill_surface_heights(std::vector<Span>& spans, double resolution_m,
                          const SampleOptions& options, HeightGrid& heights) {
  std::sort(spans.begin(), spans.end(), [](const Span& a, const Span& b) {
    return a.column != b.column ? a.column < b.column : a.z_lo < b.z_lo;
  });
  heights.height_m.assign(heights.geometry.cell_count(), std::numeric_limits<float>::quiet_NaN());
  const float touch = static_cast<float>(1e-3 * resolution_m);
  std::vector<Span> blocks;  // merged spans of one column, bottom up
  for (std::size_t first = 0; first < spans.size();) {
    std::size_t end = first;
    blocks.clear();
    for (; end < spans.size() && spans[end].column == spans[first].column; ++end) {
      if (!blocks.empty() && spans[end].z_lo <= blocks.back().z_hi + touch)
        blocks.back().z_hi = std::max(blocks.back().z_hi, spans[end].z_hi);
      else
        blocks.push_back(spans[end]);
    }
    heights.height_m[spans[first].column] = surface_of(blocks, options);
    first = end;
  }
}

}  // namespace footfall::terrain::detail
