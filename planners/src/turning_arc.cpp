#include "turning_arc.hpp"

#include <cmath>

#include "footfall/model/stance.hpp"

namespace footfall::planners {

/// the arc leaves traversable ground.
std::vector<Eigen::Vector2d> turning_arc(const TraversabilityGrid& grid,
                                         const Eigen::Vector3d& start, const Eigen::Vector2d& goal,
                                         double radius) {
  const Eigen::Vector2d p0 = start.head<2>();
  const Eigen::Vector2d to_goal = goal - p0;
  const double off = wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - start.z());
  constexpr double kTurnAbove = 0.7;  // rad (40°): smaller offsets are left to the walk
  if (std::abs(off) < kTurnAbove) return {};
  const Eigen::Vector2d left(-std::sin(start.z()), std::cos(start.z()));
  const double side = off > 0.0 ? 1.0 : -1.0;  // left or right
  const auto arc_of = [&](double r) -> std::vector<Eigen::Vector2d> {
    const Eigen::Vector2d centre = p0 + side * r * left;
    if ((goal - centre).norm() < 1.1 * r) return {};  // never faces it from this circle
    std::vector<Eigen::Vector2d> arc{p0};
    constexpr double kStep = 0.15;  // rad between arc points
    for (double turned = kStep; turned < 2.0 * std::acos(-1.0); turned += kStep) {
      const double heading = start.z() + side * turned;
      const Eigen::Vector2d p =
          centre + side * r * Eigen::Vector2d(std::sin(heading), -std::cos(heading));
      if (!grid.traversable(p)) return {};
      arc.push_back(p);
      const Eigen::Vector2d rest = goal - p;
      if (std::abs(wrap_angle(std::atan2(rest.y(), rest.x()) - heading)) < kStep) return arc;
    }
    return {};
  };
  for (double fraction : {1.0, 0.5, 0.25})
    if (std::vector<Eigen::Vector2d> arc = arc_of(fraction * radius); !arc.empty()) return arc;
  return {};
}

}  // namespace footfall::planners
