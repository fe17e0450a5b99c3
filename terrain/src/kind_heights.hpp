#pragma once
// One height function per generator kind (private to footfall::terrain).

#include <algorithm>
#include <functional>
#include <limits>

#include "footfall/model/rng.hpp"
#include "footfall/terrain/generators.hpp"

namespace footfall::terrain::detail {

inline constexpr double kNoSupport = std::numeric_limits<double>::quiet_NaN();

/// Where the feature lies: x0 ≤ x < x1, across the map's width centred on y = 0.
struct FeatureSpan {
  double x0_m{0.0};
  double x1_m{0.0};
  double length_x_m{0.0};  ///< the whole map's length
  double width_m{0.0};
  double scale{1.0};

  double length_m() const { return x1_m - x0_m; }
  /// Distance into the feature, clamped to [0, length].
  double into(double x) const { return std::clamp(x - x0_m, 0.0, length_m()); }
  bool inside(double x) const { return x >= x0_m && x < x1_m; }
};

/// A kind's height at (x, y) [m]; NaN where there is no support.
using HeightFunction = std::function<double(double x, double y)>;

/// The curriculum kinds (kind_heights.cpp); each draws its random state once.
HeightFunction slope_heights(const KindParameters& p, const FeatureSpan& f);
HeightFunction rough_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng);
HeightFunction stairs_heights(const KindParameters& p, const FeatureSpan& f, double sign);
HeightFunction pyramid_heights(const KindParameters& p, const FeatureSpan& f);
HeightFunction stepping_stone_heights(const KindParameters& p, const FeatureSpan& f,
                                      double difficulty, Rng& rng);
HeightFunction gap_heights(const KindParameters& p, const FeatureSpan& f);
HeightFunction block_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng);

/// The hard kinds (hard_heights.cpp).
HeightFunction riser_heights(const KindParameters& p, const FeatureSpan& f);
HeightFunction platform_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng);
HeightFunction cinder_block_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng);
HeightFunction corridor_heights(const KindParameters& p, const FeatureSpan& f);
HeightFunction wall_heights(const KindParameters& p, const FeatureSpan& f);
HeightFunction wide_gap_heights(const KindParameters& p, const FeatureSpan& f);

}  // namespace footfall::terrain::detail
