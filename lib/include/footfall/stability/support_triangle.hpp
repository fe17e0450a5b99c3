#pragma once
/// @file
/// The support triangle of a stance: the three feet that stay down while a leg swings.

#include <Eigen/Core>
#include <array>

#include "footfall/model/leg.hpp"
#include "footfall/stability/support_polygon.hpp"

namespace footfall {

/// x-y of the three feet other than `lifting`, in leg order.
inline std::array<Eigen::Vector2d, 3> support_triangle(const std::array<Eigen::Vector3d, 4>& p_WF,
                                                       Leg lifting) {
  std::array<Eigen::Vector2d, 3> tri;
  int k = 0;
  for (Leg leg : kLegs) {
    if (leg != lifting) tri[k++] = p_WF[index(leg)].head<2>();
  }
  return tri;
}

/// Support of the triangle that holds the body while `lifting` swings, seen from `com_xy`.
inline Support swing_support(const std::array<Eigen::Vector3d, 4>& p_WF, Leg lifting,
                             const Eigen::Vector2d& com_xy) {
  const auto tri = support_triangle(p_WF, lifting);
  return triangle_support(tri[0], tri[1], tri[2], com_xy);
}

}  // namespace footfall
