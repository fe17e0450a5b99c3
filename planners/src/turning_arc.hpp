#pragma once
// Internal to footfall::planners: the turning arc at the start of a body path.

#include <Eigen/Core>
#include <vector>

#include "footfall/planners/traversability.hpp"

namespace footfall::planners {

/// A turning arc from the start pose when the goal lies well off the start
/// heading: a crawl cannot turn on the spot easily, so the reference path
/// first curves (radius `radius`) until it faces the goal, toward the goal's
/// side. A near goal inside that circle gets a tighter arc (half, then a
/// quarter of the radius). Not the other way round: a loop passes close to
/// itself and the nearest point of the path jumps between its turns. Empty
/// when no turn is needed, the goal is inside every circle, or the arc
/// leaves traversable ground.
std::vector<Eigen::Vector2d> turning_arc(const TraversabilityGrid& grid,
                                         const Eigen::Vector3d& start, const Eigen::Vector2d& goal,
                                         double radius);

}  // namespace footfall::planners
