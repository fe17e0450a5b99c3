#pragma once
// Options shared by the commands that build a walk model (robot, grid, COM
// rule, terrain, start and goal).

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "args.hpp"
#include "footfall/learning/step_model.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall::cli {

/// --robot, --grid and --com with their defaults ("" for none), each
/// checked against its name table while parsing; `note` follows the grid names.
[[nodiscard]] OptionSpec robot_option(const std::string& default_robot);
[[nodiscard]] OptionSpec grid_option(const std::string& default_grid, const std::string& note);
[[nodiscard]] OptionSpec com_option(const std::string& default_com);

/// --robot, --grid, --com (with the given default), --terrain and its sampling
/// options, --start, --goal.
[[nodiscard]] std::vector<OptionSpec> model_option_specs(const std::string& default_com);

/// --cell, --clearance, --max-surface-z: how a terrain is sampled into footholds.
/// @param default_cell says what --cell defaults to where it is not given.
[[nodiscard]] std::vector<OptionSpec> sample_option_specs(
    const std::string& default_cell = "the robot's action-grid cell");
/// The sampling options the flags give, with `robot`'s foothold thresholds.
[[nodiscard]] terrain::SampleOptions sample_options(const Args& args, double default_cell_m,
                                                    const RobotModel& robot = RobotModel{});

/// "x,y" or "x,y,yaw" as numbers; `count` of them (0: any number, at least
/// one). @throws Error naming the option.
[[nodiscard]] std::vector<double> number_list(const Args& args, const std::string& name,
                                              std::size_t count);

/// A terrain file: .bt or .ot (OctoMap, its chatter muted) or an IHMC
/// height map (.json). @throws Error naming the file.
[[nodiscard]] terrain::Terrain load_terrain_file(const std::string& path);

/// A walk model. Without --terrain: flat ground and a straight path along +x
/// from the origin. With it: the terrain's footholds, and a straight path from
/// --start (default: 0.4 m in from the map's −x edge, mid-width, facing +x) to
/// --goal (default: 0.4 m before the +x edge). --robot and --grid override the
/// defaults (the small robot and seed70 when null).
[[nodiscard]] StepModel make_model(const Args& args, ComRule rule,
                                   const RobotModel* robot_default = nullptr,
                                   const ActionGrid* grid_default = nullptr);

}  // namespace footfall::cli
