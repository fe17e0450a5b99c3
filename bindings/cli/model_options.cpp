#include "model_options.hpp"

#include "footfall/error.hpp"

namespace footfall::cli {

namespace {
constexpr double kFlatPathLength_m = 1000.0;
}

std::vector<OptionSpec> model_option_specs(const std::string& default_com) {
  return {
      {"robot", "NAME", "robot preset: small or medium", ""},
      {"grid", "NAME", "action grid: seed70 or seed70-zero", ""},
      {"com", "RULE", "COM shift rule: fixed, centroid, incentre or refine", default_com},
  };
}

StepModel make_flat_model(const Args& args, ComRule rule, const RobotModel* robot_default,
                          const ActionGrid* grid_default) {
  StepModelConfig c;
  if (args.given("robot") || robot_default == nullptr) {
    c.robot = robot_preset(args.given("robot") ? args.str("robot") : "small");
  } else {
    c.robot = *robot_default;
  }
  if (args.given("grid") || grid_default == nullptr) {
    c.grid =
        action_grid_preset(args.given("grid") ? args.str("grid") : "seed70", c.robot.grid_cell_m);
  } else {
    c.grid = *grid_default;
  }
  c.com_rule = rule;
  return StepModel(c, ReferencePath::straight(Eigen::Vector2d::Zero(), 0.0, kFlatPathLength_m));
}

}  // namespace footfall::cli
