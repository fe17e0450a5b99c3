#pragma once
/// @file
/// The dense 2.5-D grid of foothold candidates that the step loop reads: per
/// cell the top walkable surface height, its normal, slope and roughness, the
/// distance to the nearest edge, and whether a foot may stand there (with the
/// reason when not). Built once from a height grid; queries are O(1).

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

namespace footfall {

/// Heights are floats (and voxel maps round them): two heights that differ
/// by a limit to within this are at the limit, not over it. A riser of
/// exactly max_step_height_m may be climbed; one a millimetre higher may not [m].
inline constexpr double kHeightTolerance_m = 1e-4;

/// A regular x–y grid in the world frame: cell (i, j) covers
/// [origin.x + i·cell, origin.x + (i+1)·cell) × [origin.y + j·cell, …) [m].
struct GridGeometry {
  Eigen::Vector2d origin_W{Eigen::Vector2d::Zero()};  ///< the min corner
  double cell_m{0.02};                                ///< edge length of a square cell [m]
  int nx{0};                                          ///< cells along x
  int ny{0};                                          ///< cells along y

  /// nx · ny.
  std::size_t cell_count() const { return static_cast<std::size_t>(nx) * ny; }
  /// The max corner, one past the last cell [m].
  Eigen::Vector2d max_W() const { return origin_W + cell_m * Eigen::Vector2d(nx, ny); }
  /// The centre of cell (i, j) [m]; not checked against the grid.
  Eigen::Vector2d centre_W(int i, int j) const {
    return origin_W + cell_m * Eigen::Vector2d(i + 0.5, j + 0.5);
  }
  /// @throws Error naming `what` when the cell size is not positive and
  /// finite, the origin is not finite or the grid is empty.
  void validate(std::string_view what) const;
};

/// Heights on a grid, row-major with x fastest (index i + j·nx); NaN where
/// there is no support (a gap, a hole, nothing measured) [m].
struct HeightGrid {
  GridGeometry geometry{};      ///< where the heights lie
  std::vector<float> height_m;  ///< geometry.cell_count() heights, index i + j·nx [m]

  /// The height of cell (i, j) [m]; (i, j) must lie inside the grid.
  float at(int i, int j) const { return height_m[static_cast<std::size_t>(j) * geometry.nx + i]; }
  /// The height of cell (i, j), to write [m]; (i, j) must lie inside the grid.
  float& at(int i, int j) { return height_m[static_cast<std::size_t>(j) * geometry.nx + i]; }
  /// nx × ny cells of `cell_m` from the min corner `origin_W`, every one at `z_m`.
  [[nodiscard]] static HeightGrid flat(const Eigen::Vector2d& origin_W, int nx, int ny,
                                       double cell_m, float z_m = 0.0F);
  /// @throws Error naming `what` when the geometry is invalid, the height count
  /// does not match it, or a height is infinite.
  void validate(std::string_view what) const;
};

/// Why a cell is not a foothold.
enum class FootholdReason : std::uint8_t {
  kValid,      ///< "valid"
  kNoSupport,  ///< "no_support": nothing to stand on
  kTooSteep,   ///< "too_steep": slope above the limit
  kTooRough,   ///< "too_rough": plane-fit residual above the limit
  kNearEdge,   ///< "near_edge": closer to an edge or step than the limit
};
/// The reason's name ("too_steep").
std::string_view to_string(FootholdReason reason);
/// Every reason's name, in the enum's order.
std::span<const std::string_view> foothold_reason_names();

/// One cell: 32 bytes.
struct FootholdCell {
  float height_m{std::numeric_limits<float>::quiet_NaN()};  ///< top walkable surface
  float normal_x{0.0F};         ///< unit surface normal (plane fit inside the foot radius)
  float normal_y{0.0F};         ///< y of the unit normal
  float normal_z{1.0F};         ///< z of the unit normal (+z up on flat ground)
  float slope_rad{0.0F};        ///< angle of the normal from +z
  float roughness_m{0.0F};      ///< RMS residual of the plane fit
  float edge_distance_m{0.0F};  ///< to the nearest edge, step or unsupported cell (capped)
  /// Whether a foot may stand here, and why not; kNoSupport until the map is built.
  FootholdReason reason{FootholdReason::kNoSupport};

  /// A foot may stand here (reason is kValid).
  bool valid() const { return reason == FootholdReason::kValid; }
  /// The unit surface normal as a vector.
  Eigen::Vector3d normal() const { return {normal_x, normal_y, normal_z}; }
};
static_assert(sizeof(FootholdCell) <= 32, "a foothold cell must stay within 32 bytes");

/// How heights become footholds. Defaults suit the `small` robot on exact
/// heights; foothold_options(robot) gives each robot preset's values.
///
/// Real maps are noisy and quantised, so two limits are judged against the
/// data's own noise σ (the larger of sensor_noise_m and, with
/// estimate_noise, the noise estimated from the map) and its vertical
/// resolution q: a window is too rough when its plane-fit residual exceeds
/// √(max_roughness² + (k·σ)² + (k·q/√12)²), and a jump between neighbours is
/// an edge when it exceeds max(edge_height, q) + k·√2·σ, k =
/// noise_allowance_sigmas. The plane-fit window is the foot's, grown (up to
/// three times) until noise and quantisation leave its slope within 0.1 rad.
/// On exact heights (σ = q = 0) these are the plain limits and the foot's window.
struct FootholdOptions {
  double foot_radius_m{0.02};    ///< plane-fit window radius (at least one cell each way: 3 × 3)
  double max_slope_rad{0.6};     ///< ≈ 34°
  double max_roughness_m{0.01};  ///< RMS plane-fit residual the foot tolerates on exact heights
  /// A height jump between neighbouring cells above this is an edge: a jump
  /// that matters for this foot (its presets: 1.5 foot radii or a quarter of
  /// the robot's step height, whichever is larger) [m].
  double edge_height_m{0.03};
  double min_edge_distance_m{0.02};  ///< footholds closer to an edge are invalid (a foot radius)
  double edge_distance_cap_m{0.25};  ///< distances are stored up to this
  /// RMS noise of the heights (the sensor's), a floor under the estimate [m].
  double sensor_noise_m{0.0};
  /// Estimate the noise from the map: the median plane-fit residual over
  /// supported cells, corrected for the fit's degrees of freedom, capped at
  /// max_noise_estimate_m (a rough field must not raise its own limit).
  bool estimate_noise{true};
  /// The most the estimated noise may count for: a cap of a centimetre keeps
  /// a genuinely rough field from passing as noisy, flat ground [m].
  double max_noise_estimate_m{0.01};
  /// Vertical quantisation of the heights: a voxel map's resolution; 0 =
  /// exact. Terrain::sample sets it to the octree's resolution [m].
  double height_resolution_m{0.0};
  double noise_allowance_sigmas{2.0};           ///< k above: noise-only windows pass at k σ
  std::size_t max_bytes{std::size_t{1} << 30};  ///< refuse bigger maps before allocating

  /// @throws Error naming the field that is not positive and finite.
  void validate() const;
};

/// The most plane-fit samples a foothold map's first pass may take: cells ×
/// (2·⌈foot radius / cell⌉ + 1)². A very fine cell under a wide foot makes
/// each cell's window huge (a 1 mm cell: about 4000 samples a cell); this
/// bounds the work to a few seconds.
inline constexpr double kMaxFitSamples = 1e9;

/// Refuses, before anything is allocated, a map over `geometry` that would
/// need more than options.max_bytes (cells plus build scratch), or more than
/// kMaxFitSamples plane-fit samples.
/// @throws Error naming `what`, the grid size, the need and the limit.
void check_foothold_budget(const GridGeometry& geometry, const FootholdOptions& options,
                           std::string_view what);

/// The foothold grid. Immutable once built, so many threads may share it.
class FootholdMap {
 public:
  FootholdMap() = default;

  /// Builds the map from `heights`. @throws Error (naming `what`) when the
  /// grid or options are invalid or the map would exceed options.max_bytes.
  static FootholdMap from_heights(const HeightGrid& heights, const FootholdOptions& options = {},
                                  std::string_view what = "height grid");

  /// The grid of the heights the map was built from.
  const GridGeometry& geometry() const { return geometry_; }
  /// The options the map was built with.
  const FootholdOptions& options() const { return options_; }
  /// True for a default-constructed map, which has no cells.
  bool empty() const { return cells_.empty(); }

  /// The cell under (x, y), or nullptr outside the grid.
  const FootholdCell* at(double x, double y) const {
    const double u = (x - geometry_.origin_W.x()) * inv_cell_;
    const double v = (y - geometry_.origin_W.y()) * inv_cell_;
    if (!(u >= 0.0 && v >= 0.0 && u < nx_d_ && v < ny_d_)) return nullptr;  // NaN-safe
    return &cells_[static_cast<std::size_t>(static_cast<int>(v)) * geometry_.nx +
                   static_cast<std::size_t>(static_cast<int>(u))];
  }
  /// Cell (i, j); (i, j) must lie inside the grid.
  const FootholdCell& cell(int i, int j) const {
    return cells_[static_cast<std::size_t>(j) * geometry_.nx + i];
  }
  /// All cells, row-major with x fastest (index i + j·nx).
  std::span<const FootholdCell> cells() const { return cells_; }

  /// Fraction of cells that are valid footholds.
  double valid_fraction() const;
  /// Lowest and highest supported height [m] (NaN, NaN when nothing is supported).
  Eigen::Vector2d height_range() const;
  /// The height noise σ the limits were judged against (see FootholdOptions) [m].
  double noise_m() const { return noise_m_; }
  /// Bytes held by the cells.
  std::size_t bytes() const { return cells_.size() * sizeof(FootholdCell); }

 private:
  GridGeometry geometry_{};
  FootholdOptions options_{};
  double inv_cell_{0.0}, nx_d_{0.0}, ny_d_{0.0};
  double noise_m_{0.0};
  std::vector<FootholdCell> cells_;
};

/// A flat plane at height `z` over the rectangle [min, max] (every cell valid
/// except within the edge distance of the border, which counts as an edge).
FootholdMap flat_foothold_map(const Eigen::Vector2d& min_W, const Eigen::Vector2d& max_W,
                              double cell_m, double z = 0.0, const FootholdOptions& options = {});

}  // namespace footfall
