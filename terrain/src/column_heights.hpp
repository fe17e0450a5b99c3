#pragma once
// Sampling an octree into heights, the parts that need no OctoMap (private to
// footfall::terrain; column_heights.cpp): the sampling grid, the columns a
// leaf covers, and each column's surface from its occupied spans.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "footfall/terrain/heightmap.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall::terrain::detail {

/// An occupied z-interval of one grid column.
struct Span {
  std::uint32_t column;
  float z_lo, z_hi;
};

/// The grid of `cell_m` columns over [lo, hi], aligned with the voxel
/// boundaries (multiples of the resolution). @throws Error for over
/// kMaxSampleColumns columns, before any work.
[[nodiscard]] GridGeometry sample_geometry(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                                           double cell_m);

/// Appends an occupied leaf (centre p [m], side `size_m`) as a z-span to
/// each column whose centre it covers, or to each column it overlaps when it
/// is smaller than a cell. @throws Error when the spans would pass
/// kMaxSampleSpans.
void add_leaf_spans(std::vector<Span>& spans, const Eigen::Vector3d& p, double size_m,
                    const GridGeometry& grid);

/// Each column's height: the highest top of its merged spans that is under
/// options.max_surface_z_m with options.ceiling_clearance_m free above; NaN
/// for none. Sorts `spans`.
void fill_surface_heights(std::vector<Span>& spans, double resolution_m,
                          const SampleOptions& options, HeightGrid& heights);

}  // namespace footfall::terrain::detail
