#pragma once
/// @file
/// Height grids for the body feasibility and connectivity tests: a flat
/// 5 m × 3 m map at 2 cm with obstacles across x (walls, gaps, risers,
/// stepping stones) and holes.

#include <Eigen/Core>
#include <cmath>
#include <limits>

#include "footfall/model/foothold_map.hpp"

namespace footfall::planners::test_terrain {

inline constexpr float kNoSupport = std::numeric_limits<float>::quiet_NaN();

/// Flat ground at z = 0 over [0, 5] × [−1.5, 1.5] m.
inline HeightGrid flat_5_by_3() { return HeightGrid::flat({0.0, -1.5}, 250, 150, 0.02); }

/// Sets every cell whose centre satisfies `inside(p_W)` to `height_m`.
template <typename Inside>
void paint(HeightGrid& g, Inside inside, float height_m) {
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i)
      if (inside(g.geometry.centre_W(i, j))) g.at(i, j) = height_m;
}

/// A band across the whole map width: x in [x0, x1) [m].
inline void band_x(HeightGrid& g, double x0, double x1, float height_m) {
  paint(
      g, [&](const Eigen::Vector2d& p) { return p.x() >= x0 && p.x() < x1; }, height_m);
}

/// A square hole of half-width `half_m` around `c_W`.
inline void hole(HeightGrid& g, const Eigen::Vector2d& c_W, double half_m) {
  paint(
      g, [&](const Eigen::Vector2d& p) { return ((p - c_W).array().abs() < half_m).all(); },
      kNoSupport);
}

/// Square stones of side `side_m` on a `pitch_m` lattice for x in [x0, x1),
/// nothing between them.
inline void stepping_stones(HeightGrid& g, double x0, double x1, double side_m, double pitch_m) {
  paint(
      g,
      [&](const Eigen::Vector2d& p) {
        if (p.x() < x0 || p.x() >= x1) return false;
        const double u = std::fmod(p.x() - x0, pitch_m);
        const double v = std::fmod(p.y() + 1.5, pitch_m);
        return !(u < side_m && v < side_m);
      },
      kNoSupport);
}

}  // namespace footfall::planners::test_terrain
