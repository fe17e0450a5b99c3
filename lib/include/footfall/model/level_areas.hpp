#pragma once
/// @file
/// The large level areas of a foothold map — floors, stair treads, platform
/// tops — found from its heights alone, independent of the foothold
/// classification, so the classification can be measured on real maps: on
/// such an area nearly every cell away from its border should be a foothold.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "footfall/model/foothold_map.hpp"

namespace footfall {

/// How level areas are found. Zeros take values from the map's own
/// FootholdOptions and noise, as documented per field.
struct LevelAreaOptions {
  /// An area grows from a seed cell over neighbours whose heights lie within
  /// this of the seed's; 0 = one height quantum (a level floor's heights
  /// round to two neighbouring voxels) + 3 × the map's noise + 1 mm [m].
  double band_m{0.0};
  /// A plane fitted to the area tilts at most this: a floor, not a slice of
  /// a ramp [rad].
  double max_tilt_rad{0.0873};
  double min_area_m2{0.25};  ///< smaller areas are left out
  /// Cells closer than this to an area's border are left out; 0 = the fit
  /// window plus the minimum edge distance plus one cell [m].
  double border_m{0.0};
};

/// What valid_share_on_level_areas measured.
struct LevelAreaShare {
  int areas{0};          ///< level areas found
  std::size_t cells{0};  ///< their interior cells
  std::size_t valid{0};  ///< of which valid footholds
  /// valid / cells; 0 when there are no interior cells.
  double share() const { return cells == 0 ? 0.0 : static_cast<double>(valid) / cells; }
};

/// 1 for each cell inside a large level area's interior, else 0 (row-major, x fastest).
std::vector<std::uint8_t> level_area_mask(const FootholdMap& map,
                                          const LevelAreaOptions& options = {});

/// The share of valid footholds over the interiors of the map's level areas.
LevelAreaShare valid_share_on_level_areas(const FootholdMap& map,
                                          const LevelAreaOptions& options = {});

}  // namespace footfall
