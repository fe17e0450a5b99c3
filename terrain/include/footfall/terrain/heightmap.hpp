#pragma once
/// @file
/// Height grids from and to files: PGM images (8- and 16-bit), CSV grids in
/// metres, and IHMC's footstep-planner height-map JSON.
///
/// Image and CSV rows run from +y (the first row) to −y, columns from −x to
/// +x, as ROS's map_server reads images: the picture looks like the map
/// seen from above with x to the right.

#include <Eigen/Core>
#include <cstddef>
#include <string>

#include "footfall/model/foothold_map.hpp"

namespace footfall::terrain {

/// Where a heightmap file sits in the world and how grey levels become metres.
struct HeightmapImport {
  double cell_m{0.02};    ///< side of one pixel or CSV entry [m]
  double z_scale_m{1.0};  ///< PGM: height = grey / max grey × z_scale [m]
  Eigen::Vector2d origin_W{Eigen::Vector2d::Zero()};  ///< min corner (x, y) of the grid [m]
  double z_offset_m{0.0};                             ///< added to every height [m]
  std::size_t max_cells{std::size_t{1} << 26};        ///< refuse bigger grids (≈ 67 M cells)
};

/// Reads a binary PGM (P5; maxval < 256 is 8-bit, else 16-bit big-endian).
/// @throws Error naming the file: missing, not P5, bad or absurd dimensions,
/// too few pixels, a bad cell size or scale.
[[nodiscard]] HeightGrid read_pgm_heightmap(const std::string& path, const HeightmapImport& import);

/// Reads a CSV grid of heights in metres (z_scale_m is not used); an empty
/// field is a cell with no support. @throws Error naming the file and the row
/// for ragged rows, text, NaN or infinity, or a bad cell size.
[[nodiscard]] HeightGrid read_csv_heightmap(const std::string& path, const HeightmapImport& import);

/// PGM or CSV by the extension (.pgm / .csv).
[[nodiscard]] HeightGrid read_heightmap(const std::string& path, const HeightmapImport& import);

/// Writes a 16-bit PGM: grey = (h − min) / (max − min) × 65535 over the
/// supported range, 0 where there is no support; returns that (min, max) so
/// the scale can be recorded. Atomic. @throws Error naming the path.
Eigen::Vector2d write_pgm_heightmap(const std::string& path, const HeightGrid& heights);

/// Writes a CSV grid in metres (empty fields where there is no support). Atomic.
void write_csv_heightmap(const std::string& path, const HeightGrid& heights);

/// The most cells an IHMC height map's grid may have (N × N for N cells a
/// side; ≈ 67 M cells, 256 MiB of heights), checked before allocating.
inline constexpr std::size_t kMaxIhmcCells = std::size_t{1} << 26;

/// An IHMC height map (see data/README.md): a sparse 3 cm grid whose unlisted
/// cells read as the estimated ground height. IHMC's older serialisation,
/// which writes `cell_size_in_meters` twice (the xy resolution, then the grid
/// size) where the current one has `xy_resolution` and `grid_size_xy`, is read
/// too; without an `estimated_ground_height` its unlisted cells have no data.
/// @throws Error naming the file for bad JSON or fields, keys off the grid,
/// or a grid over kMaxIhmcCells.
[[nodiscard]] HeightGrid read_ihmc_heightmap(const std::string& path);

}  // namespace footfall::terrain
