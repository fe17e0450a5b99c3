#include "footfall/model/action_grid.hpp"

#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"

namespace footfall {

namespace {
constexpr std::array<std::string_view, 3> kGridNames{"seed70", "seed70-zero", "nav144"};
}

Eigen::Vector2d ActionGrid::offset_B(int a) const {
  if (a < 0 || a >= size())
    throw Error("action " + std::to_string(a) + " is outside the grid 0.." +
                std::to_string(size() - 1));
  return offset_B_unchecked(a);
}

void ActionGrid::validate() const {
  FOOTFALL_CHECK(columns > 0 && rows > 0 && columns * rows <= kMaxActions, columns, rows);
  FOOTFALL_CHECK(std::isfinite(cell_m) && cell_m > 0.0, cell_m);
}

ActionGrid action_grid_preset(std::string_view name, double cell_m) {
  ActionGrid grid{.columns = 5, .rows = 14, .first_row = 1, .cell_m = cell_m};
  if (name == "seed70-zero") {
    grid.first_row = 0;
  } else if (name == "nav144") {
    // For goal-directed planning: feet may step back and further aside, so the
    // body can turn on the spot and follow curved paths.
    grid = ActionGrid{.columns = 9, .rows = 16, .first_row = -3, .cell_m = cell_m};
  } else if (name != "seed70") {
    throw Error("unknown action grid '" + std::string(name) +
                "' (expected seed70, seed70-zero or nav144)");
  }
  grid.validate();
  return grid;
}

std::span<const std::string_view> action_grid_names() { return kGridNames; }

}  // namespace footfall
