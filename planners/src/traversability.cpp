#include "footfall/planners/traversability.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "footfall/error.hpp"

namespace footfall::planners {

TraversabilityGrid TraversabilityGrid::from_footholds(const FootholdMap& map,
                                                      const RobotModel& robot,
                                                      const TraversabilityOptions& o) {
  FOOTFALL_CHECK(o.cell_m > 0.0 && std::isfinite(o.cell_m) && o.min_valid_fraction >= 0.0 &&
                     o.min_valid_fraction <= 1.0 && o.footprint_radius_m >= 0.0,
                 o.cell_m, o.min_valid_fraction, o.footprint_radius_m);
  FOOTFALL_CHECK(!map.empty(), "empty foothold map");
  TraversabilityGrid t;
  const GridGeometry& fg = map.geometry();
  t.geometry_.origin_W = fg.origin_W;
  t.geometry_.cell_m = o.cell_m;
  t.geometry_.nx =
      std::max(1, static_cast<int>(std::floor((fg.max_W().x() - fg.origin_W.x()) / o.cell_m)));
  t.geometry_.ny =
      std::max(1, static_cast<int>(std::floor((fg.max_W().y() - fg.origin_W.y()) / o.cell_m)));
  // The disc the feet span around the body: half the hip rectangle's diagonal.
  const double radius = o.footprint_radius_m > 0.0
                            ? o.footprint_radius_m
                            : 0.5 * std::hypot(robot.body_length_m, robot.body_width_m);
  // A footprint wider than the map (an absurd robot) samples off the map:
  // clamp before the cast (found by fuzz_plan_request).
  const int r = static_cast<int>(
      std::min(std::ceil(radius / fg.cell_m), static_cast<double>(fg.nx) + fg.ny + 1.0));
  t.fraction_.assign(t.geometry_.cell_count(), 0.0F);
  t.cost_.assign(t.geometry_.cell_count(), std::numeric_limits<float>::infinity());
  for (int j = 0; j < t.geometry_.ny; ++j) {
    for (int i = 0; i < t.geometry_.nx; ++i) {
      const Eigen::Vector2d c = t.geometry_.centre_W(i, j);
      const int ci = static_cast<int>((c.x() - fg.origin_W.x()) / fg.cell_m);
      const int cj = static_cast<int>((c.y() - fg.origin_W.y()) / fg.cell_m);
      int n = 0, valid = 0;
      double slope = 0.0, rough = 0.0;
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      // Sampled every other foothold cell: the fraction, not every cell, matters.
      const int stride = std::max(1, r / 6);
      for (int dj = -r; dj <= r; dj += stride) {
        for (int di = -r; di <= r; di += stride) {
          if ((di * di + dj * dj) * fg.cell_m * fg.cell_m > radius * radius) continue;
          ++n;
          const int a = ci + di, b = cj + dj;
          if (a < 0 || b < 0 || a >= fg.nx || b >= fg.ny) continue;
          const FootholdCell& cell = map.cell(a, b);
          if (!cell.valid()) continue;
          ++valid;
          lo = std::min(lo, cell.height_m);
          hi = std::max(hi, cell.height_m);
          slope += cell.slope_rad;
          rough += cell.roughness_m;
        }
      }
      const std::size_t k = static_cast<std::size_t>(j) * t.geometry_.nx + i;
      const double f = n > 0 ? static_cast<double>(valid) / n : 0.0;
      t.fraction_[k] = static_cast<float>(f);
      // The body may stand over a gap its feet straddle: the fraction and the
      // height spread decide, not the cell under the centre.
      const double spread_limit = o.max_height_spread_steps * robot.max_step_height_m;
      if (f >= o.min_valid_fraction && valid > 0 && hi - lo <= spread_limit)
        t.cost_[k] = static_cast<float>(1.0 + (1.0 - f) + o.slope_weight * slope / valid +
                                        o.roughness_weight * rough / valid);
    }
  }
  return t;
}

TraversabilityGrid TraversabilityGrid::from_feasibility(const BodyFeasibilityMap& map) {
  TraversabilityGrid t;
  t.geometry_ = map.geometry();
  t.fraction_.assign(t.geometry_.cell_count(), 0.0F);
  t.cost_.assign(t.geometry_.cell_count(), std::numeric_limits<float>::infinity());
  for (int j = 0; j < t.geometry_.ny; ++j) {
    for (int i = 0; i < t.geometry_.nx; ++i) {
      const std::size_t k = static_cast<std::size_t>(j) * t.geometry_.nx + i;
      int standable = 0;
      for (int b = 0; b < map.yaw_bins(); ++b) {
        const std::size_t pose = map.index(i, j, b);
        if (!map.standable_at(pose)) continue;
        ++standable;
        t.cost_[k] = std::min(t.cost_[k], static_cast<float>(map.cost_at(pose)));
      }
      t.fraction_[k] = static_cast<float>(standable) / static_cast<float>(map.yaw_bins());
    }
  }
  return t;
}

std::optional<std::size_t> TraversabilityGrid::index_of(const Eigen::Vector2d& p) const {
  const double u = (p.x() - geometry_.origin_W.x()) / geometry_.cell_m;
  const double v = (p.y() - geometry_.origin_W.y()) / geometry_.cell_m;
  if (!(u >= 0.0 && v >= 0.0 && u < geometry_.nx && v < geometry_.ny)) return std::nullopt;
  return static_cast<std::size_t>(static_cast<int>(v)) * geometry_.nx + static_cast<int>(u);
}

double TraversabilityGrid::cost(const Eigen::Vector2d& p) const {
  const auto k = index_of(p);
  return k ? cost_[*k] : std::numeric_limits<double>::infinity();
}

bool TraversabilityGrid::traversable(const Eigen::Vector2d& p) const {
  return std::isfinite(cost(p));
}

double TraversabilityGrid::valid_fraction(const Eigen::Vector2d& p) const {
  const auto k = index_of(p);
  return k ? fraction_[*k] : 0.0;
}

}  // namespace footfall::planners
