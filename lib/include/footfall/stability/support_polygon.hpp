#pragma once
/// @file
/// Support polygons and the static stability margin S_m (report §3.1.1).
/// Signs are decided with CGAL's exact predicates; magnitudes are doubles.

#include <Eigen/Core>
#include <array>
#include <span>

namespace footfall {

/// A support polygon seen from a COM projection.
struct Support {
  /// Signed horizontal distance from the COM projection to the polygon's
  /// boundary: positive inside, zero on it, negative outside [m]. For a
  /// degenerate support it is minus the distance to the segment or point.
  double margin_m{0.0};
  double area_m2{0.0};     ///< area of the polygon [m²]
  bool degenerate{false};  ///< collinear or coincident feet: no interior
};

/// True when the support has an interior and the margin is ≥ −ε.
inline bool is_stable(const Support& s, double epsilon_m) {
  return !s.degenerate && s.margin_m >= -epsilon_m;
}

/// Support triangle (a, b, c) in either winding, seen from `p` (x-y) [m].
Support triangle_support(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& c, const Eigen::Vector2d& p);

/// Convex hull of `feet` (three or more points) seen from `p`. Interior
/// feet are dropped. @throws Error for fewer than three points.
Support polygon_support(std::span<const Eigen::Vector2d> feet, const Eigen::Vector2d& p);

/// Convex hull of `pts` (up to 8) in counter-clockwise order, written into
/// `hull`; returns the vertex count (< 3 for collinear points).
int convex_hull(std::span<const Eigen::Vector2d> pts, std::array<Eigen::Vector2d, 8>& hull);

/// Centroid of triangle (a, b, c).
Eigen::Vector2d triangle_centroid(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                  const Eigen::Vector2d& c);

/// Incentre of triangle (a, b, c): the point of largest margin. For a
/// degenerate triangle, the centroid.
Eigen::Vector2d triangle_incentre(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                  const Eigen::Vector2d& c);

}  // namespace footfall
