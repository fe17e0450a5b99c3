#pragma once
// The plan the viewer tests show: flat ground over [0, 4] × [−1, 1] m with a
// hole (no support) at x ∈ [1.6, 2], y > 0.45 and a step up of 8 cm from
// x = 2.8 on, walked from (0.5, 0) to (3.4, 0.1).
#include <Eigen/Core>
#include <cmath>
#include <limits>
#include <memory>

#include "footfall/model/foothold_map.hpp"
#include "footfall/planners/footstep_planner.hpp"

namespace footfall::testing {

inline std::shared_ptr<const FootholdMap> viewer_terrain() {
  HeightGrid g = HeightGrid::flat({0.0, -1.0}, 200, 100, 0.02);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d p = g.geometry.centre_W(i, j);
      if (p.x() >= 1.6 && p.x() < 2.0 && p.y() > 0.45)
        g.at(i, j) = std::numeric_limits<float>::quiet_NaN();
      if (p.x() >= 2.8) g.at(i, j) = 0.08F;
    }
  return std::make_shared<const FootholdMap>(FootholdMap::from_heights(g));
}

inline planners::PlanRequest viewer_request() {
  planners::PlanRequest q;
  q.map = viewer_terrain();
  q.start = {0.5, 0.0, 0.0};
  q.goal = {3.4, 0.1};
  return q;
}

}  // namespace footfall::testing
