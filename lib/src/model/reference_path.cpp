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

PathProjection ReferencePath::project(const Eigen::Vector2d& p) const {
  PathProjection best;
  double best_d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i + 1 < points_.size(); ++i) {
    const Eigen::Vector2d a = points_[i];
    const Eigen::Vector2d ab = points_[i + 1] - a;
    const double len2 = ab.squaredNorm();
    const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
    const Eigen::Vector2d q = a + t * ab;
    const double d2 = (p - q).squaredNorm();
    if (d2 < best_d2) {
      best_d2 = d2;
      const double len = std::sqrt(len2);
      const double cross = ab.x() * (p - a).y() - ab.y() * (p - a).x();
      best.point = q;
      best.arclength_m = cumulative_[i] + t * len;
      best.distance_m = std::sqrt(d2);
      best.signed_distance_m = cross >= 0.0 ? best.distance_m : -best.distance_m;
      best.tangent_yaw_rad = segment_yaw_[i];
    }
  }
  return best;
}

}  // namespace footfall
