#pragma once
/// @file
/// The grid of foot placements an action indexes (report §3.2.2, eqs. 2–3).

#include <Eigen/Core>
#include <span>
#include <string_view>

namespace footfall {

/// A grid of `columns` × `rows` foot offsets in the body frame of the stance
/// before the step. footfall writes x forward (the report's a_y) and y left
/// (the report's a_x):
///   dx = (⌊a / columns⌋ + first_row) · cell_m,
///   dy = ((a mod columns) − ⌊columns / 2⌋) · cell_m.
/// The report's grid (`seed70`) is 5 × 14 with first_row = 1: no zero or
/// backward step. A grid with first_row ≤ 0 lets a foot stay or step back.
struct ActionGrid {
  int columns{5};    ///< placements across the heading (dy); the middle one is dy = 0
  int rows{14};      ///< placements along the heading (dx)
  int first_row{1};  ///< dx of the first row, in cells: 1 = the shortest step is one cell forward
  double cell_m{0.02};  ///< spacing of the placements [m]

  /// Number of actions, columns · rows.
  int size() const { return columns * rows; }
  /// Offset (dx forward, dy left) of action `a` in the body frame [m].
  /// @throws Error when `a` is outside 0..size()−1.
  Eigen::Vector2d offset_B(int a) const;
  /// Same as offset_B without the range check, for the step loop.
  Eigen::Vector2d offset_B_unchecked(int a) const {
    const int row = a / columns + first_row;       // ⌊a / columns⌋ + first_row
    const int column = a % columns - columns / 2;  // (a mod columns) − ⌊columns / 2⌋
    return {row * cell_m, column * cell_m};
  }
  /// @throws Error when a dimension is not positive or the cell not finite.
  void validate() const;
};

/// Largest grid footfall accepts (columns · rows), so step-loop buffers are fixed.
inline constexpr int kMaxActions = 256;

/// A grid by name with the given cell: "seed70" (5 × 14, first row 1),
/// "seed70-zero" (5 × 14, first row 0: the foot may stay where it is) or
/// "nav144" (9 × 16, first row −3: back 3 cells to forward 12, ±4 cells
/// aside; for turning and goal-directed plans).
/// @throws Error for an unknown name.
ActionGrid action_grid_preset(std::string_view name, double cell_m);
/// The names action_grid_preset accepts, for help texts.
std::span<const std::string_view> action_grid_names();

}  // namespace footfall
