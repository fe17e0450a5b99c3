#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <cstdio>
#include <memory>
#include <string>

#include "bindings.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/planners/plan_io.hpp"

namespace footfall::python {

namespace {

/// The request as Python sees it: the scorer by name plus optional weights.
struct PyPlanRequest {
  std::shared_ptr<const FootholdMap> map;
  Eigen::Vector3d start{Eigen::Vector3d::Zero()};
  Eigen::Vector2d goal{Eigen::Vector2d::Zero()};
  double goal_tolerance{0.15};
  std::string scorer{to_string(ScorerKind::kHand)};
  std::shared_ptr<const WeightsFile> weights;
  RobotModel robot{};
  std::string com{"incentre"};
  int max_steps{2000};
  double max_time{10.0};
  int lookahead_steps{planners::kDefaultLookaheadSteps};
  std::string body_planner{"rrt_connect"};
  std::string search{planners::to_string(planners::kDefaultFootstepSearch)};
  std::uint64_t seed{1};

  planners::PlanRequest to_cpp() const {
    planners::PlanRequest q;
    q.map = map;
    q.start = start;
    q.goal = goal;
    q.goal_tolerance_m = goal_tolerance;
    q.robot = robot;
    q.com_rule = com_rule_from_string(com);
    q.scorer = make_scorer(scorer_kind_from_string(scorer), weights, robot);
    q.max_steps = max_steps;
    q.max_time_s = max_time;
    q.lookahead_steps = lookahead_steps;
    q.body_path.planner = planners::body_path_planner_from_string(body_planner);
    q.search = planners::footstep_search_from_string(search);
    q.seed = seed;
    return q;
  }
};

}  // namespace

void define_planning(py::module_& m) {
  using planners::PlanResult;
  using planners::PlanStatus;
  py::enum_<PlanStatus>(m, "PlanStatus")
      .value("success", PlanStatus::kSuccess)
      .value("fell", PlanStatus::kFell)
      .value("stuck", PlanStatus::kStuck)
      .value("no_body_path", PlanStatus::kNoBodyPath)
      .value("invalid_request", PlanStatus::kInvalidRequest)
      .value("budget_exhausted", PlanStatus::kBudgetExhausted);
  using planners::FailureCause;
  {
    py::enum_<FailureCause> causes(m, "FailureCause",
                                   "Why a plan did not succeed (finer than PlanStatus).");
    for (int k = 0; k < planners::kFailureCauseCount; ++k) {
      const auto c = static_cast<FailureCause>(k);
      causes.value(std::string(planners::to_string(c)).c_str(), c);
    }
  }

  py::class_<PyPlanRequest>(m, "PlanRequest",
                            "A start pose, a goal and how to plan between them. Any field can "
                            "be given by keyword: PlanRequest(map=m, start=(x, y, yaw), "
                            "goal=(x, y)).")
      .def(py::init([](const py::kwargs& fields) {
             auto request = std::make_unique<PyPlanRequest>();
             const py::object self = py::cast(request.get(), py::return_value_policy::reference);
             const py::object type = py::type::of(self);
             const py::object property = py::module_::import("builtins").attr("property");
             for (const auto& [key, value] : fields) {
               const std::string name = py::str(key);
               if (!py::hasattr(type, name.c_str()) ||
                   !py::isinstance(type.attr(name.c_str()), property)) {
                 std::string known;
                 for (const auto& [k, v] : py::cast<py::dict>(type.attr("__dict__")))
                   if (py::isinstance(v, property)) {
                     if (!known.empty()) known += ", ";
                     known += py::str(k);
                   }
                 throw py::type_error("PlanRequest: unknown field '" + name + "' (expected " +
                                      known + ")");
               }
               self.attr(name.c_str()) = value;
             }
             return request;
           }),
           "Every field at its default, or as given by keyword.")
      .def_readwrite("map", &PyPlanRequest::map)
      .def_readwrite("start", &PyPlanRequest::start, "(x, y, yaw) [m, m, rad]")
      .def_readwrite("goal", &PyPlanRequest::goal, "(x, y) [m]")
      .def_readwrite("goal_tolerance", &PyPlanRequest::goal_tolerance)
      .def_readwrite("scorer", &PyPlanRequest::scorer,
                     ("one of footfall.scorer_names: " + join_names(scorer_kind_names())).c_str())
      .def_readwrite("weights", &PyPlanRequest::weights, "Weights for the learned scorer")
      .def_readwrite("robot", &PyPlanRequest::robot)
      .def_readwrite("com", &PyPlanRequest::com)
      .def_readwrite("max_steps", &PyPlanRequest::max_steps)
      .def_readwrite("max_time", &PyPlanRequest::max_time)
      .def_readwrite("lookahead_steps", &PyPlanRequest::lookahead_steps,
                     "Dead-end check depth (0 = the scorer alone decides)")
      .def_readwrite("body_planner", &PyPlanRequest::body_planner,
                     "'rrt_connect' or 'rrt_star' (the same path for the same seed), "
                     "'bit_star' or 'prm_star' (not reproducible: they draw from OMPL's own "
                     "random numbers)")
      .def_readwrite("search", &PyPlanRequest::search,
                     (join_names(planners::footstep_search_names()) +
                      " (greedy: the scorer alone; lookahead: with the dead-end check; astar: "
                      "anytime weighted A* in receding windows)")
                         .c_str())
      .def_readwrite("seed", &PyPlanRequest::seed)
      .def("__repr__", [](const PyPlanRequest& q) {
        return "PlanRequest(start=(" + std::to_string(q.start.x()) + ", " +
               std::to_string(q.start.y()) + "), goal=(" + std::to_string(q.goal.x()) + ", " +
               std::to_string(q.goal.y()) + "), scorer='" + q.scorer + "')";
      });

  py::class_<PlanResult>(m, "PlanResult", "What a plan gives back; `status` says how it ended.")
      .def_readonly("status", &PlanResult::status)
      .def_readonly("cause", &PlanResult::cause)
      .def_readonly("message", &PlanResult::message)
      .def_readonly("steps", &PlanResult::steps)
      .def_readonly("dead_ends_avoided", &PlanResult::dead_ends_avoided)
      .def_readonly("expansions", &PlanResult::expansions)
      .def_readonly("start_replaced", &PlanResult::start_replaced)
      .def_property_readonly(
          "start",
          [](const PlanResult& r) { return py::make_tuple(r.start.x(), r.start.y(), r.start.z()); })
      .def_readonly("body_path_fallback", &PlanResult::body_path_fallback)
      .def_readonly("distance_to_goal", &PlanResult::distance_to_goal_m)
      .def_readonly("path_length", &PlanResult::path_length_m)
      .def_property_readonly(
          "footsteps",
          [](const PlanResult& r) {
            Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> p(
                static_cast<Eigen::Index>(r.footsteps.size()), 3);
            for (std::size_t k = 0; k < r.footsteps.size(); ++k)
              p.row(static_cast<Eigen::Index>(k)) = r.footsteps[k].position_W;
            return p;
          },
          "(n, 3) foot positions in the world frame `map` [m]")
      .def_property_readonly(
          "legs",
          [](const PlanResult& r) {
            py::array_t<int> legs(static_cast<py::ssize_t>(r.footsteps.size()));
            auto v = legs.mutable_unchecked<1>();
            for (std::size_t k = 0; k < r.footsteps.size(); ++k)
              v(static_cast<py::ssize_t>(k)) = static_cast<int>(r.footsteps[k].leg);
            return legs;
          },
          "(n,) leg of each footstep: 0 LF, 1 RF, 2 LH, 3 RH")
      .def_property_readonly("com_track",
                             [](const PlanResult& r) {
                               Eigen::Matrix<double, Eigen::Dynamic, 3, Eigen::RowMajor> c(
                                   static_cast<Eigen::Index>(r.com_track.size()), 3);
                               for (std::size_t k = 0; k < r.com_track.size(); ++k)
                                 c.row(static_cast<Eigen::Index>(k)) = r.com_track[k];
                               return c;
                             })
      .def_readonly("margins", &PlanResult::margins)
      .def_readonly("scores", &PlanResult::scores)
      .def_property_readonly(
          "body_path",
          [](const PlanResult& r) {
            Eigen::Matrix<double, Eigen::Dynamic, 2, Eigen::RowMajor> p(
                static_cast<Eigen::Index>(r.body_path.size()), 2);
            for (std::size_t k = 0; k < r.body_path.size(); ++k)
              p.row(static_cast<Eigen::Index>(k)) = r.body_path[k];
            return p;
          },
          "(n, 2) reference path the body followed, (x, y) [m]")
      .def_property_readonly("seconds", [](const PlanResult& r) { return r.timings.total_s; })
      .def_property_readonly(
          "timings",
          [](const PlanResult& r) {
            py::dict d;
            d["traversability"] = r.timings.traversability_s;
            d["body_path"] = r.timings.body_path_s;
            d["footsteps"] = r.timings.footsteps_s;
            d["total"] = r.timings.total_s;
            return d;
          },
          "Seconds per stage, keyed as in the plan JSON's `timings`: traversability, "
          "body_path, footsteps, total.")
      .def("__repr__", [](const PlanResult& r) {
        return "PlanResult(" + std::string(planners::to_string(r.status)) + ", " +
               std::to_string(r.steps) + " steps)";
      });

  py::class_<planners::FootstepPlanner>(m, "FootstepPlanner",
                                        "Plans footsteps to a goal; reentrant.")
      .def(py::init<>())
      .def(
          "plan",
          [](const planners::FootstepPlanner& p, const PyPlanRequest& q) {
            const planners::PlanRequest request = q.to_cpp();
            py::gil_scoped_release release;
            return p.plan(request);
          },
          py::arg("request"),
          "A failed or invalid plan is PlanResult.status, not an exception; a scorer that "
          "cannot be made (an unknown name, 'learned' without weights) or an unknown "
          "body-planner name raises ValueError.")
      .def_static(
          "to_json",
          [](const PlanResult& r, const PyPlanRequest& q) {
            return planners::plan_to_json(r, q.to_cpp());
          },
          py::arg("result"), py::arg("request"), "The plan as footfall.plan JSON text.")
      .def_static(
          "to_ihmc_steps",
          [](const PlanResult& r, double shift_s, double swing_s, double ground_clearance_m) {
            return planners::plan_to_ihmc_steps(r, {shift_s, swing_s, ground_clearance_m});
          },
          py::arg("result"), py::kw_only(), py::arg("shift_s") = planners::StepTiming{}.shift_s,
          py::arg("swing_s") = planners::StepTiming{}.swing_s,
          py::arg("ground_clearance_m") = planners::StepTiming{}.ground_clearance_m,
          "The steps after the start stance as IHMC's QuadrupedTimedStepListMessage JSON: "
          "each swing follows a COM shift of shift_s and lasts swing_s seconds; a negative "
          "ground_clearance_m leaves the swing height to the controller. ValueError for a "
          "time that is not positive.")
      .def_static(
          "to_footstep_csv", [](const PlanResult& r) { return planners::plan_to_footstep_csv(r); },
          py::arg("result"),
          "Every footstep as CSV (step_index, leg, x, y, z, normal_x, normal_y, normal_z; the "
          "start stance is step 0).");

  m.def(
      "save_plan_picture",
      [](const std::string& path, const PyPlanRequest& q, const PlanResult& r,
         const std::string& label, int map_pixels) {
        planners::PlanRequest request;  // only what the picture shows: no scorer is made
        request.map = q.map;
        request.start = q.start;
        request.goal = q.goal;
        request.goal_tolerance_m = q.goal_tolerance;
        planners::PlanPictureOptions o;
        o.label = label;
        o.map_pixels = map_pixels;
        const planners::PictureFormat format = planners::picture_format_from_path(path);
        py::gil_scoped_release release;
        planners::write_plan_picture(path, format, request, r, o);
      },
      py::arg("path"), py::arg("request"), py::arg("result"), py::arg("label") = "",
      py::arg("map_pixels") = 900,
      "Writes the plan picture `footfall plan --png/--svg` draws (PNG or SVG by the path's "
      "extension): axes in metres, scale bar, height colour bar, invalid cells by reason, body "
      "path, footsteps by leg, start, goal, legend, and a title with status and cause.");

  m.def(
      "picture_colours",
      [] {
        const auto hex = [](const io::Rgb& c) {
          char buf[8];
          std::snprintf(buf, sizeof buf, "#%02x%02x%02x", c[0], c[1], c[2]);
          return std::string(buf);
        };
        py::dict d;
        for (Leg leg : kLegs)
          d[py::str(std::string(to_string(leg)))] = hex(planners::leg_colour(leg));
        const auto reasons = foothold_reason_names();
        for (std::size_t k = 1; k < reasons.size(); ++k)  // 0 is "valid": no tint
          d[py::str(std::string(reasons[k]))] =
              hex(planners::foothold_reason_colour(static_cast<FootholdReason>(k)));
        const planners::PictureColours& c = planners::kPictureColours;
        d["body_path"] = hex(c.body_path);
        d["com_track"] = hex(c.com_track);
        d["support_triangle"] = hex(c.support_triangle);
        d["start"] = hex(c.start);
        d["goal"] = hex(c.goal);
        return d;
      },
      "The plan picture's colours as '#rrggbb', by leg name (LF, RF, LH, RH), foothold reason "
      "(no_support, too_steep, too_rough, near_edge) and element (body_path, com_track, "
      "support_triangle, start, goal): footfall.plot draws with the same ones.");
}

}  // namespace footfall::python
