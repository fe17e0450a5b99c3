#pragma once
// One define_x per area of the library; module.cpp calls them.
#include <pybind11/pybind11.h>

namespace footfall::python {

namespace py = pybind11;

void define_errors(py::module_& m);    // footfall::Error → ValueError / OSError
void define_model(py::module_& m);     // RobotModel, ActionGrid, Stance, the margin, FootholdMap
void define_terrain(py::module_& m);   // Terrain: load, generate, info, sample
void define_learning(py::module_& m);  // features, training, weights, scorers, walks
void define_planning(py::module_& m);  // FootstepPlanner, PlanRequest, PlanResult
void define_bench(py::module_& m);     // Suite, run_suite, BenchResult, merge_bench, read_runs

}  // namespace footfall::python
