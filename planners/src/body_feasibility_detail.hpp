#pragma once
/// @file
/// Internals of the body feasibility map: the legs' reach regions derived from
/// the robot, and per-foothold-cell statistics over a square window (computed
/// once, so each pose × leg query is one lookup).

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "footfall/model/foothold_map.hpp"
#include "footfall/model/robot_model.hpp"

namespace footfall::planners::detail {

/// Where one foot may stand relative to its hip.
struct LegRegion {
  double horizontal_reach_m{0.0};  ///< at the nominal height, worst direction
  double half_m{0.0};              ///< half-width of the world-axis square region
  double height_min_m{0.0};        ///< hip-to-foot height range reachable over the
  double height_max_m{0.0};        ///< whole square (centre and corners)
};

/// Derives the region from the robot's kinematics (LegReach): the horizontal
/// reach at the nominal height, scaled by `reach_fraction`, inscribed as a
/// square; then the heights reachable at its centre and corners.
/// @throws Error when the nominal stance itself is out of reach.
LegRegion leg_region(const RobotModel& robot, double reach_fraction, bool outer);

/// The spread of the legs' support heights [m] (kLegs order; hips at
/// `hips_B`, symmetric about the body centre) left after the body plane
/// tilts to follow them: the least-squares pitch and roll slopes, each
/// clamped to ±max_tan, then the range of the residuals.
double residual_spread_m(const std::array<float, 4>& support_m,
                         const std::array<Eigen::Vector2d, 4>& hips_B, double max_tan);

/// Statistics of the valid footholds inside a (2k+1)² window centred on each
/// foothold cell, for centres up to k cells off the map (a padded grid).
class FootWindows {
 public:
  struct Stats {
    float max_m;      ///< highest valid foothold (NaN: none)
    float min_m;      ///< lowest valid foothold (NaN: none)
    float density;    ///< valid cells / window cells
    float slope_rad;  ///< mean slope of the valid cells
  };

  /// Bytes a window grid over `geo` with half-width `k` cells needs (result and scratch).
  static double bytes_needed(const GridGeometry& geo, int k);
  FootWindows(const FootholdMap& map, int k);

  /// The window around the foothold cell under p_W; false (and `out`
  /// untouched) when the window lies wholly off the map.
  /// Moves the window maxima out (at() must not be called afterwards).
  std::vector<float> take_max() { return std::move(hi_); }
  const Eigen::Vector2d& origin_W() const { return origin_W_; }
  double inv_cell() const { return inv_cell_; }
  int nx() const { return px_; }
  int ny() const { return py_; }

  bool at(const Eigen::Vector2d& p_W, Stats& out) const {
    const double u = (p_W.x() - origin_W_.x()) * inv_cell_;
    const double v = (p_W.y() - origin_W_.y()) * inv_cell_;
    if (!(u >= 0.0 && v >= 0.0 && u < px_ && v < py_)) return false;  // NaN-safe
    const int i = static_cast<int>(u), j = static_cast<int>(v);
    const std::size_t p = static_cast<std::size_t>(j) * px_ + i;
    const std::size_t sw = static_cast<std::size_t>(px_) + 1;
    const std::size_t i0 = std::max(0, i - k_), i1 = std::min(px_, i + k_ + 1);
    const std::size_t j0 = std::max(0, j - k_), j1 = std::min(py_, j + k_ + 1);
    const auto box = [&](const auto& t) {
      return t[j1 * sw + i1] - t[j0 * sw + i1] - t[j1 * sw + i0] + t[j0 * sw + i0];
    };
    const int valid = box(count_);
    out.max_m = hi_[p];
    out.min_m = lo_[p];
    out.density = static_cast<float>(valid) * inv_area_;
    out.slope_rad = valid > 0 ? static_cast<float>(box(slope_) / valid) : 0.0F;
    return true;
  }

 private:
  Eigen::Vector2d origin_W_;  ///< min corner of the padded grid
  double inv_cell_{0.0};
  int k_{0}, px_{0}, py_{0};
  float inv_area_{0.0F};
  std::vector<float> hi_, lo_;  ///< window extremes of valid heights (NaN: none)
  std::vector<int> count_;      ///< summed-area table of valid cells, (px+1)(py+1)
  std::vector<double> slope_;   ///< summed-area table of their slopes
};

}  // namespace footfall::planners::detail
