#pragma once
/// @file
/// A fast refusal before any foothold is ranked: can the body get from the
/// start pose to the goal at all, moving over standable poses of a
/// BodyFeasibilityMap? When not, where the connection breaks and why.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "footfall/planners/body_feasibility.hpp"

namespace footfall::planners {

/// The outcome of a connectivity check.
enum class ConnectivityStatus : std::uint8_t {
  kConnected,     ///< "connected"
  kStartBlocked,  ///< "start_blocked": the start pose is not standable (nor re-placed)
  kGoalBlocked,   ///< "goal_blocked": no standable pose within the goal tolerance
  kNotConnected,  ///< "not_connected": both standable, no chain of moves between them
};
/// The status's name, as accepted by connectivity_status_from_string ("goal_blocked").
std::string_view to_string(ConnectivityStatus status);
/// @throws Error for an unknown name.
ConnectivityStatus connectivity_status_from_string(std::string_view name);
/// Every status's name, in enum order.
std::span<const std::string_view> connectivity_status_names();

/// How check_connectivity treats the start.
struct ConnectivityOptions {
  /// A blocked start is re-placed onto the nearest standable pose within this
  /// distance [m] (BodyFeasibilityMap::nearest_standable); 0 keeps it blocked.
  double start_search_radius_m{0.0};
};

/// What check_connectivity found, with where and why it stopped.
struct ConnectivityResult {
  ConnectivityStatus status{ConnectivityStatus::kNotConnected};  ///< the outcome
  /// Why it failed: the start's reason (start blocked), the most common reason
  /// among the poses near the goal (goal blocked), or the most common reason
  /// the moves out of the frontier nearest the goal are refused (not connected;
  /// kStepTooHigh also when the next pose is standable but a foot would climb
  /// or drop more than max_step_height_m). kStandable when connected.
  BodyPoseReason reason{BodyPoseReason::kStandable};
  Eigen::Vector3d start_W{Eigen::Vector3d::Zero()};    ///< searched from: x, y [m], yaw [rad]
  bool start_replaced{false};                          ///< start_W is the re-placed start
  Eigen::Vector2d closest_W{Eigen::Vector2d::Zero()};  ///< reached pose centre nearest the goal
  double closest_distance_m{0.0};                      ///< from closest_W to the goal
  std::size_t reached_poses{0};                        ///< poses the flood fill visited
  std::string message;                                 ///< for people; empty when connected

  /// The goal is reachable (status is kConnected).
  bool connected() const { return status == ConnectivityStatus::kConnected; }
};

/// Flood fill from `start_W` (x, y [m], yaw [rad]) over standable poses: moves
/// to the 8 neighbouring cells at the same yaw and ±1 yaw bin in place, each
/// allowed when the target is standable and no foot's support height changes
/// by more than the robot's max_step_height_m (inclusive, 1e-6 m tolerance).
/// The goal is reached at any yaw in a cell whose centre lies within
/// `goal_tolerance_m` of `goal_W`, or in the cell under the goal. The start
/// is checked (and re-placed) first, then the goal, then the flood fill runs;
/// it stops at the first goal pose. O(poses reached); allocates one byte per pose.
/// @throws Error when a pose, the goal or the tolerance is not finite, the
/// tolerance or the search radius is negative, or the map is empty.
ConnectivityResult check_connectivity(const BodyFeasibilityMap& map, const Eigen::Vector3d& start_W,
                                      const Eigen::Vector2d& goal_W, double goal_tolerance_m,
                                      const ConnectivityOptions& options = {});

}  // namespace footfall::planners
