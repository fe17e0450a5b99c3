#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <memory>

#include "bindings.hpp"
#include "footfall/error.hpp"
#include "footfall/learning/features.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/learning/walker.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"

namespace footfall::python {

namespace {

StepModel walk_model(std::shared_ptr<const FootholdMap> map, const RobotModel& robot,
                     const std::string& com, const std::string& grid, const Eigen::Vector2d& start,
                     const Eigen::Vector2d& goal) {
  StepModelConfig c;
  c.robot = robot;
  c.grid = action_grid_preset(grid, robot.grid_cell_m);
  c.com_rule = com_rule_from_string(com);
  c.terrain = std::move(map);
  if (!c.terrain) return StepModel(c, ReferencePath::straight(start, 0.0, 1000.0));
  return StepModel(c, ReferencePath({start, goal}));
}

}  // namespace

void define_learning(py::module_& m) {
  py::class_<WeightsFile, std::shared_ptr<WeightsFile>>(
      m, "Weights", "A learned linear value with its robot, grid, COM rule and training options.")
      .def_static(
          "load",
          [](const std::string& path) { return std::make_shared<WeightsFile>(load_weights(path)); },
          py::arg("path"))
      .def(
          "save", [](const WeightsFile& w, const std::string& path) { save_weights(path, w); },
          py::arg("path"), "Write versioned JSON (atomically).")
      .def_property_readonly("values", [](const WeightsFile& w) { return w.value.weights(); })
      .def_property_readonly(
          "feature_set",
          [](const WeightsFile& w) { return std::string(to_string(w.value.feature_set())); })
      .def_property_readonly("feature_names",
                             [](const WeightsFile& w) {
                               std::vector<std::string> names;
                               for (int i = 0; i < feature_dimension(w.value.feature_set()); ++i)
                                 names.push_back(feature_name(w.value.feature_set(), i));
                               return names;
                             })
      .def_readonly("transitions", &WeightsFile::transitions)
      .def_readonly("diverged", &WeightsFile::diverged)
      .def_readonly("robot", &WeightsFile::robot)
      .def("__repr__", [](const WeightsFile& w) {
        return "Weights(" + std::string(to_string(w.value.feature_set())) + ", " +
               std::to_string(w.transitions) + " transitions)";
      });

  m.def(
      "train",
      [](std::shared_ptr<const FootholdMap> map, const Eigen::Vector2d& start,
         const Eigen::Vector2d& goal, int trajectories, int step_cap, std::uint64_t seed,
         const std::string& features, double alpha, const std::string& com, const RobotModel& robot,
         const std::function<void(int, int)>& progress) {
        const StepModel model = walk_model(map, robot, com, "seed70", start, goal);
        TrainOptions t;
        t.trajectories = trajectories;
        t.step_cap = step_cap;
        t.seed = seed;
        t.features = feature_set_from_string(features);
        t.alpha = alpha;
        TrainResult r = [&] {
          py::gil_scoped_release release;
          return train_td0(model, t, [&](const TrainProgress& p) {
            if (!progress) return;
            py::gil_scoped_acquire acquire;
            progress(p.trajectory, p.trajectories);
          });
        }();
        return std::make_shared<WeightsFile>(WeightsFile{
            std::move(r.value), model.config().robot, model.config().grid, model.config().com_rule,
            t, r.transitions, r.diverged, model.config().reward});
      },
      py::arg("map") = nullptr, py::arg("start") = Eigen::Vector2d(0.4, 0.0),
      py::arg("goal") = Eigen::Vector2d(5.6, 0.0), py::arg("trajectories") = 100,
      py::arg("step_cap") = 300, py::arg("seed") = 1, py::arg("features") = "seed35",
      py::arg("alpha") = 0.05, py::arg("com") = "incentre", py::arg("robot") = RobotModel{},
      py::arg("progress") = nullptr,
      "TD(0) on a foothold map (or flat ground when map is None) along the straight path "
      "start -> goal. progress(done, total) is called after each trajectory. The GIL is "
      "released while training.");

  m.def(
      "walk",
      [](std::shared_ptr<const FootholdMap> map, const std::string& scorer,
         std::shared_ptr<const WeightsFile> weights, const Eigen::Vector2d& start,
         const Eigen::Vector2d& goal, int max_steps, const std::string& com,
         const RobotModel& robot, std::uint64_t seed) {
        const StepModel model =
            walk_model(map, weights ? weights->robot : robot, com, "seed70", start, goal);
        const auto s = make_scorer(scorer_kind_from_string(scorer), weights, model.config().robot);
        WalkResult w;
        {
          py::gil_scoped_release release;
          w = walk(model, *s, WalkOptions{.max_steps = max_steps, .seed = seed});
        }
        py::dict d;
        d["steps"] = w.steps;
        d["end"] = std::string(to_string(w.end));
        d["progress"] = w.progress_m;
        d["min_margin"] = w.min_margin_m;
        d["mean_margin"] = w.mean_margin_m;
        return d;
      },
      py::arg("map") = nullptr, py::arg("scorer") = std::string(to_string(ScorerKind::kHand)),
      py::arg("weights") = nullptr, py::arg("start") = Eigen::Vector2d(0.4, 0.0),
      py::arg("goal") = Eigen::Vector2d(5.6, 0.0), py::arg("max_steps") = 1000,
      py::arg("com") = "incentre", py::arg("robot") = RobotModel{}, py::arg("seed") = 1,
      ("A greedy walk with a scorer (" + join_names(scorer_kind_names()) +
       "; learned needs weights); returns steps, end ('cap', 'fall', 'stuck', 'goal'), progress "
       "and margins.")
          .c_str());
  m.attr("scorer_names") =
      py::cast(std::vector<std::string>(scorer_kind_names().begin(), scorer_kind_names().end()));

  m.def(
      "features",
      [](const std::string& set, const RobotModel& robot) {
        const Stance st = nominal_stance(robot, {0.0, 0.0}, 0.0, 0.0, Leg::kLH);
        const auto s = make_state(robot, ReferencePath::straight({0.0, 0.0}, 0.0, 1.0), st);
        if (!s) throw Error("robot model '" + robot.name + "': cannot stand with feet under hips");
        FeatureVector phi;
        compute_features(feature_set_from_string(set), *s, phi);
        std::vector<std::string> names;
        for (int i = 0; i < phi.size(); ++i)
          names.push_back(feature_name(feature_set_from_string(set), i));
        return py::make_tuple(Eigen::VectorXd(phi), names);
      },
      py::arg("set") = "seed35", py::arg("robot") = RobotModel{},
      "The raw features of the robot's nominal stance and their names.");
}

}  // namespace footfall::python
