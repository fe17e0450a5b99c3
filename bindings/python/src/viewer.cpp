#include "viewer.hpp"

#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <string>

#include "footfall/planners/plan_request.hpp"
#include "footfall/viewer/plan_page.hpp"

namespace footfall::python {

void define_viewer(py::module_& m) {
  m.def(
      "view",
      [](const py::object& request, const planners::PlanResult& result, const std::string& path,
         const std::string& label, int max_vertices) {
        // Only what the page shows is read from the request (planning.cpp's
        // PlanRequest, by its fields): no scorer is made.
        planners::PlanRequest q;
        q.map = request.attr("map").cast<std::shared_ptr<const FootholdMap>>();
        q.start = request.attr("start").cast<Eigen::Vector3d>();
        q.goal = request.attr("goal").cast<Eigen::Vector2d>();
        q.goal_tolerance_m = request.attr("goal_tolerance").cast<double>();
        viewer::PlanPageOptions o;
        o.label = label;
        o.max_vertices = max_vertices;
        py::gil_scoped_release release;
        viewer::write_plan_page(path, q, result, o);
      },
      py::arg("request"), py::arg("result"), py::arg("path"), py::kw_only(), py::arg("label") = "",
      py::arg("max_vertices") = viewer::kDefaultMaxVertices,
      "Writes the plan in 3-D as one self-contained HTML page (three.js inlined; it opens "
      "from a file with no network): the terrain coloured by height or foothold validity, "
      "the footsteps by leg, the support triangles, the COM track, the body path, the start "
      "and the goal, with orbit controls and a legend. A map with more than max_vertices "
      "cells is sampled every n-th cell. ValueError for a request without a map; OSError "
      "naming the path when it cannot be written.");
}

}  // namespace footfall::python
