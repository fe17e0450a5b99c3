#pragma once
// Options shared by the commands that build a walk model (robot, grid, COM rule).

#include <vector>

#include "args.hpp"
#include "footfall/learning/step_model.hpp"

namespace footfall::cli {

/// --robot, --grid, --com with the given defaults.
std::vector<OptionSpec> model_option_specs(const std::string& default_com);
/// A flat-ground model with a straight path along +x from the origin; --robot
/// and --grid override the defaults (the small robot and seed70 when null).
StepModel make_flat_model(const Args& args, ComRule rule, const RobotModel* robot_default = nullptr,
                          const ActionGrid* grid_default = nullptr);

}  // namespace footfall::cli
