// Height functions of the hard kinds: exact rises, gaps and widths.

#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "kind_heights.hpp"

namespace footfall::terrain::detail {

HeightFunction riser_heights(const KindParameters& p, const FeatureSpan& f) {
  // Risers up from the feature's start, one per tread, and the same down to
  // its end: the level is the smaller of the two counts, so neighbouring
  // cells differ by one rise at most and every riser is exactly one rise.
  return [p, f](double x, double) {
    if (!f.inside(x)) return 0.0;
    const double s = f.into(x);
    const int up = static_cast<int>(std::floor(s / p.tread_m)) + 1;
    const int down = static_cast<int>(std::ceil((f.length_m() - s) / p.tread_m));
    return std::min(up, down) * p.step_height_m;
  };
}

HeightFunction platform_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng) {
  // Gap k, then platform k, at ± one height change from platform k − 1 (the
  // start pad is platform −1 at 0); the sign is drawn, turned back towards 0
  // when the level would pass two changes. The end pad continues the last one.
  const double pitch = p.gap_m + p.platform_m;
  const int count = static_cast<int>(std::floor(f.length_m() / pitch)) + 1;
  auto levels = std::make_shared<std::vector<double>>();
  double level = 0.0;
  for (int k = 0; k < count; ++k) {
    double dz = rng.uniform01() < 0.5 ? -p.step_height_m : p.step_height_m;
    if (std::abs(level + dz) > 2.0 * p.step_height_m + 1e-12) dz = -dz;
    level += dz;
    levels->push_back(level);
  }
  return [p, f, pitch, levels](double x, double) {
    if (x < f.x0_m) return 0.0;
    const double s = f.into(x);
    const auto k = static_cast<std::size_t>(std::floor(s / pitch));
    if (f.inside(x) && s - static_cast<double>(k) * pitch < p.gap_m) return kNoSupport;
    return (*levels)[std::min(k, levels->size() - 1)];
  };
}

HeightFunction cinder_block_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng) {
  // Whole blocks only; columns climb one layer per block to `layers` and come
  // down the same way, so neighbouring blocks differ by one layer at most.
  // Each block is a plane through its centre, tilted by up to tilt_rad.
  const int nx = static_cast<int>(std::floor(f.length_m() / p.block_m));
  const int ny = static_cast<int>(std::ceil(f.width_m / p.block_m));
  struct Tilt {
    double gx, gy;  // height gradient
  };
  auto tilts = std::make_shared<std::vector<Tilt>>();
  for (int k = 0; k < nx * ny; ++k) {
    const double t = std::tan(p.tilt_rad * rng.uniform01());
    const double a = 2.0 * std::numbers::pi * rng.uniform01();
    tilts->push_back({t * std::cos(a), t * std::sin(a)});
  }
  return [p, f, nx, ny, tilts](double x, double y) {
    const double s = x - f.x0_m, v = y + 0.5 * f.width_m;
    if (s < 0.0 || s >= nx * p.block_m) return 0.0;
    const int i = static_cast<int>(std::floor(s / p.block_m));
    const int j = std::clamp(static_cast<int>(std::floor(v / p.block_m)), 0, ny - 1);
    const int layer = std::min({i + 1, p.layers, nx - i});
    const Tilt& t = (*tilts)[static_cast<std::size_t>(j) * nx + i];
    const double dx = s - (i + 0.5) * p.block_m, dy = v - (j + 0.5) * p.block_m;
    return layer * p.step_height_m + t.gx * dx + t.gy * dy;
  };
}

HeightFunction corridor_heights(const KindParameters& p, const FeatureSpan& f) {
  // Along the feature: free ground |y| < w/2, walls 0.04 m × scale thick (two
  // cells, both next to a drop: no foothold on top) and no support beyond
  // them, so the only way is through.
  const double half = 0.5 * p.corridor_m, wall = 0.04 * f.scale;
  return [f, half, wall](double x, double y) {
    if (!f.inside(x) || std::abs(y) < half) return 0.0;
    return std::abs(y) < half + wall ? kCorridorWallHeight_m : kNoSupport;
  };
}

HeightFunction wall_heights(const KindParameters& p, const FeatureSpan& f) {
  // One riser across the whole width halfway along the feature; the high side
  // runs on to the map's end.
  const double at = f.x0_m + 0.5 * f.length_m();
  return [p, at](double x, double) { return x >= at ? p.step_height_m : 0.0; };
}

HeightFunction wide_gap_heights(const KindParameters& p, const FeatureSpan& f) {
  // One band without support across the whole width, centred on the feature.
  const double from = f.x0_m + 0.5 * (f.length_m() - p.gap_m), to = from + p.gap_m;
  return [from, to](double x, double) { return x >= from && x < to ? kNoSupport : 0.0; };
}

}  // namespace footfall::terrain::detail
