#include "model_options.hpp"

#include <charconv>
#include <cmath>

#include "footfall/error.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/foothold_presets.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/name_table.hpp"
#include "footfall/stability/com_rule.hpp"

namespace footfall::cli {

namespace {
constexpr double kFlatPathLength_m = 1000.0;
constexpr double kEdgeInset_m = 0.4;  // default start and goal distance from the map's x edges
}  // namespace

OptionSpec robot_option(const std::string& default_robot) {
  return {"robot", "NAME", "robot preset: " + join_names(robot_preset_names()), default_robot,
          one_of([](const std::string& name) { (void)robot_preset(name); })};
}

OptionSpec grid_option(const std::string& default_grid, const std::string& note) {
  return {"grid", "NAME", "action grid: " + join_names(action_grid_names()) + note, default_grid,
          one_of([](const std::string& name) {
            (void)action_grid_preset(name, RobotModel{}.grid_cell_m);
          })};
}

OptionSpec com_option(const std::string& default_com) {
  return {"com", "RULE", "COM shift rule: " + join_names(com_rule_names()), default_com,
          one_of([](const std::string& name) { (void)com_rule_from_string(name); })};
}

std::vector<OptionSpec> sample_option_specs(const std::string& default_cell) {
  return {
      {"cell", "M", "foothold cell size [m] (default: " + default_cell + ")", "",
       number(1e-4, 10.0)},
      {"clearance", "M", "free height a surface needs above it to be walkable [m]", "0.35",
       number(1e-3, 100.0)},
      {"max-surface-z", "M", "ignore surfaces above this height (a ceiling's top) [m]", "",
       number(-1e4, 1e4)},
  };
}

std::vector<OptionSpec> model_option_specs(const std::string& default_com) {
  std::vector<OptionSpec> specs{
      robot_option(""),
      grid_option("", ""),
      com_option(default_com),
      {"terrain", "FILE",
       "walk on this terrain (.bt, .ot, or an IHMC height map .json) instead of flat ground", ""},
      {"start", "X,Y,YAW", "start pose on the terrain [m, m, rad]", ""},
      {"goal", "X,Y", "goal on the terrain [m]; the path runs straight from the start", ""},
  };
  for (auto& s : sample_option_specs()) specs.push_back(s);
  return specs;
}

std::vector<double> number_list(const Args& args, const std::string& name, std::size_t count) {
  const std::string text = args.str(name);
  std::vector<double> out;
  std::size_t a = 0;
  while (a <= text.size()) {
    std::size_t b = text.find(',', a);
    if (b == std::string::npos) b = text.size();
    double v = 0.0;
    const auto r = std::from_chars(text.data() + a, text.data() + b, v);
    if (a == b || r.ec != std::errc() || r.ptr != text.data() + b || !std::isfinite(v))
      throw Error("option '--" + name + "': '" + text +
                  "' is not a list of finite numbers separated by commas");
    out.push_back(v);
    a = b + 1;
  }
  if (count != 0 && out.size() != count)
    throw Error("option '--" + name + "': expected " + std::to_string(count) + " numbers, got " +
                std::to_string(out.size()));
  return out;
}

terrain::SampleOptions sample_options(const Args& args, double default_cell_m,
                                      const RobotModel& robot) {
  terrain::SampleOptions o;
  o.foothold = foothold_options(robot);
  o.cell_m = args.given("cell") ? args.number("cell") : default_cell_m;
  o.ceiling_clearance_m = args.number("clearance");
  if (args.given("max-surface-z")) o.max_surface_z_m = args.number("max-surface-z");
  return o;
}

terrain::Terrain load_terrain_file(const std::string& file) {
  return terrain::Terrain::load_any(file);
}

StepModel make_model(const Args& args, ComRule rule, const RobotModel* robot_default,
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
  if (!args.given("terrain")) {
    for (const char* o : {"start", "goal", "cell", "max-surface-z"})
      if (args.given(o)) throw Error(std::string("option '--") + o + "' needs --terrain");
    return StepModel(c, ReferencePath::straight(Eigen::Vector2d::Zero(), 0.0, kFlatPathLength_m));
  }
  const terrain::Terrain t = load_terrain_file(args.str("terrain"));
  auto map = std::make_shared<FootholdMap>(t.sample(sample_options(args, c.grid.cell_m, c.robot)));
  const GridGeometry& g = map->geometry();
  const double mid_y = 0.5 * (g.origin_W.y() + g.max_W().y());
  Eigen::Vector2d start(g.origin_W.x() + kEdgeInset_m, mid_y);
  double yaw = 0.0;
  if (args.given("start")) {
    const auto v = number_list(args, "start", 3);
    start = {v[0], v[1]};
    yaw = v[2];
  }
  Eigen::Vector2d goal(g.max_W().x() - kEdgeInset_m, start.y());
  if (args.given("goal")) {
    const auto v = number_list(args, "goal", 2);
    goal = {v[0], v[1]};
  } else if (args.given("start")) {
    goal = start + 2.0 * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
  }
  if ((goal - start).norm() < 1e-3)
    throw Error("options '--start' and '--goal': the goal coincides with the start");
  c.terrain = std::move(map);
  StepModel model(c, ReferencePath({start, goal}));
  return model;
}

}  // namespace footfall::cli
