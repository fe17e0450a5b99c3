#pragma once
/// @file
/// A coarse grid of body positions over a foothold map: traversable or not,
/// and a cost. The body-path prior plans over it.

#include <Eigen/Core>
#include <cstddef>
#include <optional>
#include <vector>

#include "footfall/model/foothold_map.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/planners/body_feasibility.hpp"

namespace footfall::planners {

/// Where the body can go: a coarse grid over the foothold map.
struct TraversabilityOptions {
  double cell_m{0.1};              ///< coarse cell [m]
  double footprint_radius_m{0.0};  ///< disc checked around a body position; 0 = from the robot [m]
  double min_valid_fraction{0.4};  ///< of the footholds inside the disc
  double slope_weight{2.0};        ///< cost per radian of mean slope
  double roughness_weight{100.0};  ///< cost per metre of mean roughness
  /// Largest spread of foothold heights under the body, as a multiple of the
  /// robot's max_step_height_m: a wall or a deep step is not traversable.
  double max_height_spread_steps{2.0};
};

/// A coarse grid of body positions: traversable or not, and a cost ≥ 1.
class TraversabilityGrid {
 public:
  TraversabilityGrid() = default;
  /// @throws Error for invalid options or an empty map.
  static TraversabilityGrid from_footholds(const FootholdMap& map, const RobotModel& robot,
                                           const TraversabilityOptions& options = {});
  /// The feasibility map seen from above: a cell is traversable when the
  /// body can stand there at some yaw, at the lowest cost over yaw.
  static TraversabilityGrid from_feasibility(const BodyFeasibilityMap& map);
  /// The body may stand in the cell under `p_W` (its cost is finite); false off the grid.
  [[nodiscard]] bool traversable(const Eigen::Vector2d& p_W) const;
  [[nodiscard]] double cost(const Eigen::Vector2d& p_W) const;  ///< +∞ where not traversable
  /// The coarse grid's cells.
  const GridGeometry& geometry() const { return geometry_; }
  /// In the cell under `p_W`: the share of valid footholds inside the
  /// footprint disc (from_footholds) or of yaw bins the body can stand at
  /// (from_feasibility), in [0, 1]; 0 off the grid.
  [[nodiscard]] double valid_fraction(const Eigen::Vector2d& p_W) const;

 private:
  std::optional<std::size_t> index_of(const Eigen::Vector2d& p_W) const;  ///< none off the grid

  GridGeometry geometry_{};
  std::vector<float> fraction_, cost_;
};

}  // namespace footfall::planners
