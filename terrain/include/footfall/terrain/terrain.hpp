#pragma once
/// @file
/// Terrain stored in an OctoMap occupancy octree, and its sampling into the
/// FootholdMap the step loop reads. OctoMap stays inside terrain.cpp.

#include <Eigen/Core>
#include <cstddef>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "footfall/model/foothold_map.hpp"
#include "footfall/terrain/octree_file.hpp"

namespace footfall::terrain {

/// The octree resolutions footfall reads [m]: a file outside this range is
/// refused by Terrain::load before OctoMap builds its tree (a 1e-9 m
/// resolution would make sampling take days, 1e300 m overflows the bounds).
inline constexpr double kMinResolutionM = 1e-3;
/// The coarsest octree resolution footfall reads [m] (see kMinResolutionM).
inline constexpr double kMaxResolutionM = 100.0;

/// The most grid columns Terrain::heights() samples (≈ 16.8 M, a 40 m
/// square at 1 cm), and the most leaf-to-column spans it collects (4 per
/// column): both are checked before the work grows past them.
inline constexpr std::size_t kMaxSampleColumns = std::size_t{1} << 24;
/// The most leaf-to-column spans Terrain::heights() collects: 4 per column
/// of kMaxSampleColumns.
inline constexpr std::size_t kMaxSampleSpans = 4 * kMaxSampleColumns;

/// How a height grid becomes voxels.
struct BuildOptions {
  /// Voxels filled below each surface cell, the surface voxel included.
  int fill_voxels{3};
  /// Refuse grids whose octree would need more than this [bytes] (≈ 100 B a voxel).
  std::size_t max_bytes{std::size_t{2} << 30};
};

/// How the octree is sampled into a foothold grid.
struct SampleOptions {
  double cell_m{0.0};  ///< grid cell; 0 = the octree's resolution
  /// Free height a surface needs above it to count as walkable: the highest
  /// surface with this much room above is the foothold (a floor under a
  /// table is; the table's underside is not) [m].
  double ceiling_clearance_m{0.35};
  /// Surfaces above this height are not walkable (a building's roof above
  /// its ceiling, the top of a wall); +∞ = no limit [m].
  double max_surface_z_m{std::numeric_limits<double>::infinity()};
  /// Optional x–y window (min, max) to sample; empty (min > max) = the whole tree.
  Eigen::Vector2d min_W{1.0, 1.0};
  Eigen::Vector2d max_W{0.0, 0.0};  ///< the window's upper corner [m]; see min_W
  /// How sample() turns the heights into footholds; a height_resolution_m of
  /// 0 takes the octree's resolution, which the heights are quantised to.
  FootholdOptions foothold{};

  /// @throws Error naming the field that is invalid.
  void validate() const;
};

/// An occupancy octree. Movable, not copyable.
class Terrain {
 public:
  Terrain();
  ~Terrain();
  /// Takes the other's octree; the moved-from Terrain holds none (destroy or
  /// assign it only).
  Terrain(Terrain&&) noexcept;
  /// Takes the other's octree; the moved-from Terrain holds none (destroy or
  /// assign it only).
  Terrain& operator=(Terrain&&) noexcept;
  Terrain(const Terrain&) = delete;
  Terrain& operator=(const Terrain&) = delete;

  /// Reads a .bt or .ot file, or voxelises an IHMC height map (.json).
  /// @throws Error as load() or read_ihmc_heightmap() do.
  [[nodiscard]] static Terrain load_any(const std::string& path);
  /// Reads a .bt or .ot file. @throws Error naming the file when it is
  /// missing, empty, damaged or not an occupancy octree (never half-loaded).
  [[nodiscard]] static Terrain load(const std::string& path);
  /// Voxelises a height grid: one column per cell at the grid's cell size,
  /// nothing where a height is NaN. @throws Error for an invalid grid or one
  /// over options.max_bytes.
  [[nodiscard]] static Terrain from_heights(const HeightGrid& heights,
                                            const BuildOptions& options = {});
  /// Several surfaces in one octree (a floor and a table over it): each grid
  /// voxelised as from_heights does. @throws Error when the grids' cell sizes
  /// differ, or as from_heights.
  [[nodiscard]] static Terrain from_layers(const std::vector<HeightGrid>& layers,
                                           const BuildOptions& options = {});

  /// Writes .bt (occupancy) or .ot (full) by the extension, through a
  /// temporary file and a rename. @throws Error naming the path.
  void save(const std::string& path) const;

  /// Resolution, leaf counts and bounds.
  [[nodiscard]] OctreeInfo info() const;
  /// Edge of the smallest voxel [m].
  [[nodiscard]] double resolution_m() const;

  /// The top walkable surface of each column (NaN where there is none), on
  /// a grid aligned with the octree's voxels. @throws Error for bad options
  /// or a grid over the memory limit.
  [[nodiscard]] HeightGrid heights(const SampleOptions& options = {}) const;
  /// heights() turned into footholds.
  [[nodiscard]] FootholdMap sample(const SampleOptions& options = {}) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace footfall::terrain
