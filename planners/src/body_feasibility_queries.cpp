// The body feasibility map's queries (the build is in body_feasibility.cpp).

#include <algorithm>
#include <cmath>
#include <limits>

#include "footfall/model/stance.hpp"
#include "footfall/planners/body_feasibility.hpp"

namespace footfall::planners {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

float BodyFeasibilityMap::SupportGrid::at(const Eigen::Vector2d& p_W) const {
  const double u = (p_W.x() - origin_W.x()) * inv_cell;
  const double v = (p_W.y() - origin_W.y()) * inv_cell;
  if (!(u >= 0.0 && v >= 0.0 && u < nx && v < ny)) return std::numeric_limits<float>::quiet_NaN();
  return heights_m[static_cast<std::size_t>(v) * static_cast<std::size_t>(nx) +
                   static_cast<std::size_t>(u)];
}

std::array<float, 4> BodyFeasibilityMap::support_m_at(std::size_t k) const {
  const std::size_t c = k / static_cast<std::size_t>(yaw_bins_);
  const int b = static_cast<int>(k % static_cast<std::size_t>(yaw_bins_));
  const Eigen::Vector2d centre_W =
      geometry_.centre_W(static_cast<int>(c % geometry_.nx), static_cast<int>(c / geometry_.nx));
  std::array<float, 4> s;
  for (int l = 0; l < 4; ++l) s[l] = support_.at(centre_W + hips_W_[b][l]);
  return s;
}

double BodyFeasibilityMap::yaw_of_bin(int b) const { return wrap_angle(2.0 * kPi * b / yaw_bins_); }

int BodyFeasibilityMap::bin_of_yaw(double yaw_rad) const {
  const double turns = yaw_rad / (2.0 * kPi);
  const double frac = turns - std::floor(turns);  // [0, 1)
  return static_cast<int>(std::lround(frac * yaw_bins_)) % yaw_bins_;
}

std::optional<Eigen::Vector2i> BodyFeasibilityMap::cell_of(double x_m, double y_m) const {
  const double u = (x_m - geometry_.origin_W.x()) / geometry_.cell_m;
  const double v = (y_m - geometry_.origin_W.y()) / geometry_.cell_m;
  if (!(u >= 0.0 && v >= 0.0 && u < geometry_.nx && v < geometry_.ny)) return std::nullopt;
  return Eigen::Vector2i(static_cast<int>(u), static_cast<int>(v));
}

std::optional<std::size_t> BodyFeasibilityMap::index_of(double x_m, double y_m,
                                                        double yaw_rad) const {
  if (poses_.empty() || !std::isfinite(yaw_rad)) return std::nullopt;
  const auto c = cell_of(x_m, y_m);
  if (!c) return std::nullopt;
  return index(c->x(), c->y(), bin_of_yaw(yaw_rad));
}

bool BodyFeasibilityMap::standable(double x_m, double y_m, double yaw_rad) const {
  const auto k = index_of(x_m, y_m, yaw_rad);
  return k && standable_at(*k);
}

double BodyFeasibilityMap::cost(double x_m, double y_m, double yaw_rad) const {
  const auto k = index_of(x_m, y_m, yaw_rad);
  return k ? cost_at(*k) : std::numeric_limits<double>::infinity();
}

BodyPoseReason BodyFeasibilityMap::reason(double x_m, double y_m, double yaw_rad) const {
  const auto k = index_of(x_m, y_m, yaw_rad);
  return k ? reason_at(*k) : BodyPoseReason::kOffMap;
}

bool BodyFeasibilityMap::standable_any_yaw(double x_m, double y_m) const {
  const auto c = cell_of(x_m, y_m);
  if (!c || poses_.empty()) return false;
  for (int b = 0; b < yaw_bins_; ++b)
    if (standable_at(index(c->x(), c->y(), b))) return true;
  return false;
}

std::optional<Eigen::Vector3d> BodyFeasibilityMap::nearest_standable(const Eigen::Vector3d& pose_W,
                                                                     double radius_m) const {
  if (!pose_W.allFinite() || !(radius_m >= 0.0) || poses_.empty()) return std::nullopt;
  if (standable(pose_W.x(), pose_W.y(), pose_W.z())) return pose_W;
  const Eigen::Vector2d p = pose_W.head<2>();
  const Eigen::Vector2d rel = (p - geometry_.origin_W) / geometry_.cell_m;
  const double r = std::min(radius_m / geometry_.cell_m, 1.0 * geometry_.nx + geometry_.ny);
  const int i0 = std::max(0, static_cast<int>(std::floor(rel.x() - r)));
  const int j0 = std::max(0, static_cast<int>(std::floor(rel.y() - r)));
  const int i1 = std::min(geometry_.nx - 1, static_cast<int>(std::ceil(rel.x() + r)));
  const int j1 = std::min(geometry_.ny - 1, static_cast<int>(std::ceil(rel.y() + r)));
  std::optional<Eigen::Vector3d> best;
  double best_d = std::numeric_limits<double>::infinity();
  for (int j = j0; j <= j1; ++j)
    for (int i = i0; i <= i1; ++i) {
      const Eigen::Vector2d c = geometry_.centre_W(i, j);
      const double d_xy = (c - p).norm();
      if (d_xy > radius_m) continue;
      for (int b = 0; b < yaw_bins_; ++b) {
        if (!standable_at(index(i, j, b))) continue;
        const double yaw = yaw_of_bin(b);
        const double d = d_xy + yaw_radius_m_ * std::abs(wrap_angle(yaw - pose_W.z()));
        if (d < best_d) {
          best_d = d;
          best = Eigen::Vector3d(c.x(), c.y(), yaw);
        }
      }
    }
  return best;
}

bool BodyFeasibilityMap::standable_within(const Eigen::Vector2d& p_W, double radius_m) const {
  if (standable_any_yaw(p_W.x(), p_W.y())) return true;
  return nearest_standable({p_W.x(), p_W.y(), 0.0}, radius_m).has_value();
}

}  // namespace footfall::planners
