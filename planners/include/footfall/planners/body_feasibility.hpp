#pragma once
/// @file
/// Where the body can stand: a grid over body poses (x, y, yaw) that says, per
/// pose, whether each of the four legs finds footholds under its hip at
/// heights the legs can reach together, and how good the stance is (a cost
/// ≥ 1). Built once from a foothold map; immutable and const afterwards, so
/// many threads may share it. Queries are O(1).
///
/// The model, per pose and leg: the foot's region is a world-axis square
/// around the hip's ground projection (BodyFeasibilityOptions::reach_fraction);
/// the leg's support height is the highest valid foothold in it. The pose is
/// standable when every region holds a valid foothold and the supports fit
/// the legs' hip-to-foot height range once the body pitches and rolls (up to
/// max_tilt_rad) to follow them. A body resting its feet lower in a region is
/// not modelled: the highest foothold is what a step onto that region climbs.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>
#include <vector>

#include "footfall/model/foothold_map.hpp"
#include "footfall/model/robot_model.hpp"

namespace footfall::planners {

/// Why a body pose is not standable.
enum class BodyPoseReason : std::uint8_t {
  kStandable,    ///< "standable"
  kNoFootholds,  ///< "no_footholds": a leg's region has no valid foothold (a gap)
  kStepTooHigh,  ///< "step_too_high": the feet's heights do not fit the legs' reach,
                 ///< even with the body tilted within the limit
  kOffMap,       ///< "off_map": the pose or a leg's whole region is off the map
};
/// The reason's name, as in the enumerators' comments and the CLI's output.
std::string_view to_string(BodyPoseReason reason);
/// @throws Error for an unknown name.
BodyPoseReason body_pose_reason_from_string(std::string_view name);
/// Every reason's name, in enum order.
std::span<const std::string_view> body_pose_reason_names();

/// How the pose grid is laid out and scored.
struct BodyFeasibilityOptions {
  /// x–y cell of the pose grid [m]. 0.08 m is under a quarter of the small
  /// robot's body length (0.36 m), so a move of one cell shifts each foot's
  /// region by less than its half-width; 0 derives it as body_length_m / 5.
  double cell_m{0.08};
  int yaw_bins{16};  ///< yaw bins over [0, 2π); bin b is centred on yaw b·2π/yaw_bins
  /// Radius of a foot's region, as a fraction of the leg's horizontal reach at
  /// the nominal height. The region is the world-axis square inscribed in that
  /// disc around the hip's ground projection; its width is about how wide a
  /// gap one foot can step over. The legs' height range is what they reach
  /// over the whole disc, so a larger fraction narrows it.
  double reach_fraction{0.8};
  /// Judge poses by an outer bound instead: each foot's region is the square
  /// around the leg's whole horizontal reach, with the heights it reaches
  /// straight under the hip. A pose refused so is surely not standable, which
  /// is what refusals need (the planner uses it); the inner regions above
  /// (reach_fraction) say where standing is easy. A foot that must cross a gap
  /// moves from the back of its reach to the front within one stance, which
  /// the inner square (≈ 0.57 of the reach) cannot show.
  bool outer_regions{false};
  /// Largest body pitch and roll [rad] (each) when the body follows the feet's
  /// heights (stairs, slopes): ≈ 20°.
  double max_tilt_rad{0.35};
  double density_weight{1.0};  ///< cost per unit of missing foothold fraction under the legs
  double slope_weight{1.0};    ///< cost per radian of mean foothold slope under the legs
  /// Cost per max_step_height_m of unevenness: the feet's height spread the
  /// body's tilt leaves, plus the mean height range inside the foot regions.
  double height_weight{0.5};
  std::size_t max_bytes{std::size_t{256} << 20};  ///< refuse bigger grids before allocating

  /// @throws Error naming the field that is out of range.
  void validate() const;
};

/// The pose grid. Pose (i, j, b) is the body centre at geometry().centre_W(i, j)
/// with yaw b·2π/yaw_bins [rad].
class BodyFeasibilityMap {
 public:
  BodyFeasibilityMap() = default;

  /// Builds the grid over `map`, or over its part inside `roi_W` [m].
  /// @throws Error when the robot, the options or the map are invalid, the
  /// region misses the map, or the grid would need more than options.max_bytes.
  static BodyFeasibilityMap build(const FootholdMap& map, const RobotModel& robot,
                                  const BodyFeasibilityOptions& options = {},
                                  const std::optional<Eigen::AlignedBox2d>& roi_W = std::nullopt);

  // ---- queries by world pose (nearest cell and yaw bin; off the grid: kOffMap)
  /// Whether the body can stand centred at (x, y) [m] facing yaw [rad].
  bool standable(double x_m, double y_m, double yaw_rad) const;
  /// The pose's cost, ≥ 1 (1: dense, level footholds); +∞ where not standable.
  double cost(double x_m, double y_m, double yaw_rad) const;
  /// Why the pose is not standable, or kStandable.
  BodyPoseReason reason(double x_m, double y_m, double yaw_rad) const;
  /// Whether some yaw bin of the cell under (x, y) [m] is standable.
  bool standable_any_yaw(double x_m, double y_m) const;

  /// The standable pose nearest to `pose_W` (x, y [m], yaw [rad]) whose centre
  /// lies within `radius_m` of it, by distance plus yaw_radius_m() per radian
  /// of turn: `pose_W` itself when it is standable, else a cell centre and bin.
  std::optional<Eigen::Vector3d> nearest_standable(const Eigen::Vector3d& pose_W,
                                                   double radius_m) const;
  /// True when some pose (any yaw) centred within `radius_m` of `p_W` is standable.
  bool standable_within(const Eigen::Vector2d& p_W, double radius_m) const;

  // ---- geometry
  /// The x–y cells of the pose grid (BodyFeasibilityOptions::cell_m).
  const GridGeometry& geometry() const { return geometry_; }
  /// Yaw bins per cell (BodyFeasibilityOptions::yaw_bins).
  int yaw_bins() const { return yaw_bins_; }
  /// Bin `b`'s centre yaw, b·2π/yaw_bins wrapped to (−π, π] [rad].
  double yaw_of_bin(int b) const;
  /// The bin whose centre is nearest `yaw_rad` (any angle, wrapped).
  int bin_of_yaw(double yaw_rad) const;
  /// The cell (i, j) under (x, y), or nothing off the grid.
  std::optional<Eigen::Vector2i> cell_of(double x_m, double y_m) const;
  double foot_region_half_m() const { return foot_half_m_; }  ///< half-width of a foot's square
  /// Hip-to-foot heights the legs reach anywhere in their region [m]: (min, max).
  Eigen::Vector2d leg_height_range_m() const { return leg_height_m_; }
  /// The robot's max_step_height_m, the unit of the height cost [m].
  double max_step_height_m() const { return max_step_m_; }
  double yaw_radius_m() const { return yaw_radius_m_; }  ///< metres a pose "costs" per radian
  /// Bytes held: the poses and the support-height grid.
  std::size_t bytes() const {
    return poses_.size() * sizeof(Pose) + support_.heights_m.size() * sizeof(float);
  }

  // ---- queries by index (no bounds checks: 0 ≤ i < nx, 0 ≤ j < ny, 0 ≤ b < yaw_bins)
  /// The flat index of pose (i, j, b) for the *_at queries.
  std::size_t index(int i, int j, int b) const {
    return (static_cast<std::size_t>(j) * geometry_.nx + i) * yaw_bins_ + b;
  }
  /// reason() of pose `k`.
  BodyPoseReason reason_at(std::size_t k) const { return poses_[k].reason; }
  /// standable() of pose `k`.
  bool standable_at(std::size_t k) const { return poses_[k].reason == BodyPoseReason::kStandable; }
  /// cost() of pose `k`.
  double cost_at(std::size_t k) const { return poses_[k].cost; }
  /// Per leg (in kLegs order) the height the foot stands at: the highest
  /// valid foothold in its region [m] (NaN where there is none). Four lookups.
  std::array<float, 4> support_m_at(std::size_t k) const;

 private:
  struct Pose {
    float cost;
    BodyPoseReason reason;
  };
  /// The highest valid foothold in the foot region centred on each foothold
  /// cell, on the foothold grid padded by the region's half-width [m].
  struct SupportGrid {
    Eigen::Vector2d origin_W{Eigen::Vector2d::Zero()};
    double inv_cell{0.0};
    int nx{0}, ny{0};
    std::vector<float> heights_m;
    float at(const Eigen::Vector2d& p_W) const;  ///< NaN off the grid
  };
  std::optional<std::size_t> index_of(double x_m, double y_m, double yaw_rad) const;

  GridGeometry geometry_{};
  int yaw_bins_{0};
  double foot_half_m_{0.0}, max_step_m_{0.0}, yaw_radius_m_{0.0};
  Eigen::Vector2d leg_height_m_{Eigen::Vector2d::Zero()};
  std::vector<Pose> poses_;
  SupportGrid support_;
  std::vector<std::array<Eigen::Vector2d, 4>> hips_W_;  ///< per yaw bin, from the body centre

  friend class BodyFeasibilityBuilder;
};

}  // namespace footfall::planners
