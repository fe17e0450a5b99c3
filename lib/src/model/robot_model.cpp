#include "footfall/model/robot_model.hpp"

#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {

constexpr std::array<std::string_view, 3> kPresetNames{"small", "medium", "large"};

void check_length(double value, std::string_view field) {
  if (!std::isfinite(value) || value <= 0.0)
    throw Error("robot model: " + std::string(field) + " must be positive and finite, got " +
                std::to_string(value));
}

void check_range(double lo, double hi, std::string_view joint) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || lo >= hi)
    throw Error("robot model: " + std::string(joint) + " limits [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "] are empty or not finite");
}

/// `medium`: sized like ANYmal C. Its hip (HAA) joints sit at x = ±0.2999 m,
/// y = ±0.104 m in the base frame (ANYbotics' anymal_c_simple_description,
/// BSD-3-Clause); the HAA-to-HFE offset puts the feet ~0.1 m further out, and
/// footfall's legs have no such offset, so the feet-under-hips width is 0.40 m.
/// Thigh and shank ≈ 0.3 m each and a ≈ 0.5 m stance height are the class
/// figures DESIGN.md gives for ANYmal/Spot-sized robots.
RobotModel medium_preset() {
  RobotModel m;
  m.name = "medium";
  m.body_length_m = 0.60;
  m.body_width_m = 0.40;
  m.thigh_length_m = 0.30;
  m.shank_length_m = 0.30;
  m.nominal_height_m = 0.45;
  m.max_step_height_m = 0.20;
  m.grid_cell_m = 0.04;
  return m;
}

/// `large`: the big research quadrupeds (hydraulic machines of HyQ's class
/// and larger): 1.0 m × 0.5 m between hips and a 0.30 m step, as issue 9 of
/// footfall's tracker asks. Legs scale with the body: 0.45 m + 0.45 m, a
/// 0.70 m nominal height (the same 0.78 ratio to the leg length as medium's
/// 0.45 / 0.6 ≈ 0.75), and a 6 cm action-grid cell.
RobotModel large_preset() {
  RobotModel m;
  m.name = "large";
  m.body_length_m = 1.00;
  m.body_width_m = 0.50;
  m.thigh_length_m = 0.45;
  m.shank_length_m = 0.45;
  m.nominal_height_m = 0.70;
  m.max_step_height_m = 0.30;
  m.grid_cell_m = 0.06;
  return m;
}

}  // namespace

void RobotModel::validate() const {
  check_length(body_length_m, "body_length_m");
  check_length(body_width_m, "body_width_m");
  check_length(thigh_length_m, "thigh_length_m");
  check_length(shank_length_m, "shank_length_m");
  check_length(nominal_height_m, "nominal_height_m");
  check_length(max_step_height_m, "max_step_height_m");
  check_length(grid_cell_m, "grid_cell_m");
  check_range(limits.abduction_min_rad, limits.abduction_max_rad, "abduction");
  check_range(limits.flexion_min_rad, limits.flexion_max_rad, "flexion");
  check_range(limits.knee_min_rad, limits.knee_max_rad, "knee");
  if (nominal_height_m >= leg_length_m())
    throw Error("robot model: nominal_height_m " + std::to_string(nominal_height_m) +
                " is not below the leg length " + std::to_string(leg_length_m()));
}

RobotModel robot_preset(std::string_view name) {
  if (name == "small") return RobotModel{};
  if (name == "medium") return medium_preset();
  if (name == "large") return large_preset();
  throw Error("unknown robot preset '" + std::string(name) + "' (expected " +
              join_names(kPresetNames) + ")");
}

std::span<const std::string_view> robot_preset_names() { return kPresetNames; }

}  // namespace footfall
