#pragma once
/// @file
/// The coarse body path that defines the direction errors e1 and e2.

#include <Eigen/Core>
#include <vector>

namespace footfall {

/// Closest point of a path to a query point.
struct PathProjection {
  double arclength_m{0.0};                         ///< distance along the path to the closest point
  double distance_m{0.0};                          ///< unsigned distance from the query to the path
  double signed_distance_m{0.0};                   ///< positive when the query is left of the path
  double tangent_yaw_rad{0.0};                     ///< heading of the path at the closest point
  Eigen::Vector2d point{Eigen::Vector2d::Zero()};  ///< the closest point itself, in W [m]
};

/// A polyline in the world frame's x-y plane, with arclength.
class ReferencePath {
 public:
  /// @throws Error when fewer than two points are given, a point is not
  /// finite, or two consecutive points coincide.
  explicit ReferencePath(std::vector<Eigen::Vector2d> points);

  /// A straight path of `length_m` from `start` along heading `yaw_rad`.
  static ReferencePath straight(const Eigen::Vector2d& start, double yaw_rad, double length_m);

  /// Closest point, its arclength, the distance and the tangent there.
  PathProjection project(const Eigen::Vector2d& p) const;

  /// The vertices, as given [m].
  const std::vector<Eigen::Vector2d>& points() const { return points_; }
  /// Total length along the polyline [m].
  double length_m() const { return cumulative_.back(); }

 private:
  std::vector<Eigen::Vector2d> points_;
  std::vector<double> cumulative_;   ///< arclength at each point
  std::vector<double> segment_yaw_;  ///< heading of each segment [rad]
};

}  // namespace footfall
