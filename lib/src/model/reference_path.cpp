#include "footfall/model/reference_path.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "footfall/error.hpp"

namespace footfall {

ReferencePath::ReferencePath(std::vector<Eigen::Vector2d> points) : points_(std::move(points)) {
  if (points_.size() < 2)
    throw Error("reference path: needs at least two points, got " + std::to_string(points_.size()));
  cumulative_.reserve(points_.size());
  cumulative_.push_back(0.0);
  for (std::size_t i = 0; i < points_.size(); ++i) {
    if (!points_[i].allFinite())
      throw Error("reference path: point " + std::to_string(i) + " is not finite");
    if (i == 0) continue;
    const double len = (points_[i] - points_[i - 1]).norm();
    if (len <= 0.0)
      throw Error("reference path: points " + std::to_string(i - 1) + " and " + std::to_string(i) +
                  " coincide");
    cumulative_.push_back(cumulative_.back() + len);
    const Eigen::Vector2d d = points_[i] - points_[i - 1];
    segment_yaw_.push_back(std::atan2(d.y(), d.x()));
  }
}

ReferencePath ReferencePath::straight(const Eigen::Vector2d& start, double yaw_rad,
                                      double length_m) {
  FOOTFALL_CHECK(std::isfinite(length_m) && length_m > 0.0, length_m);
  const Eigen::Vector2d dir(std::cos(yaw_rad), std::sin(yaw_rad));
  return ReferencePath({start, start + length_m * dir});
}

namespace {

using Points = std::vector<Eigen::Vector2d>;

/// Parameter in [0, 1] of the point of segment i of `pts` nearest `p`.
double segment_parameter(const Points& pts, std::size_t i, const Eigen::Vector2d& p) {
  const Eigen::Vector2d a = pts[i];
  const Eigen::Vector2d ab = pts[i + 1] - a;
  return std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
}

/// Point of segment i of `pts` at parameter t.
Eigen::Vector2d point_on_segment(const Points& pts, std::size_t i, double t) {
  const Eigen::Vector2d a = pts[i];
  return a + t * (pts[i + 1] - a);
}

}  // namespace

PathProjection ReferencePath::project(const Eigen::Vector2d& p) const {
  // Find the nearest segment first (the first one on a tie), then fill in the
  // projection once: no square roots for segments that are later beaten.
  std::size_t best_i = points_.size();
  double best_t = 0.0;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const double t = segment_parameter(points_, i, p);
    const double d2 = (p - point_on_segment(points_, i, t)).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      best_i = i;
      best_t = t;
    }
  }
  PathProjection best;
  if (best_i == points_.size()) return best;  // only for a NaN query point
  const Eigen::Vector2d a = points_[best_i];
  const Eigen::Vector2d ab = points_[best_i + 1] - a;
  const double len = std::sqrt(ab.squaredNorm());
  const double cross = ab.x() * (p - a).y() - ab.y() * (p - a).x();
  best.point = point_on_segment(points_, best_i, best_t);
  best.arclength_m = cumulative_[best_i] + best_t * len;
  best.distance_m = std::sqrt(best_d2);
  best.signed_distance_m = cross >= 0.0 ? best.distance_m : -best.distance_m;
  best.tangent_yaw_rad = segment_yaw_[best_i];
  return best;
}

}  // namespace footfall
