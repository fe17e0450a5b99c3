#pragma once
// One define_x per area of the library; module.cpp calls them.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <Eigen/Core>

namespace footfall {
struct HeightGrid;
}

namespace footfall::python {

namespace py = pybind11;

/// A height array from Python: (ny, nx), row 0 at minimum y (heights.cpp).
using HeightArray = py::array_t<double, py::array::c_style | py::array::forcecast>;
/// The HeightGrid over `heights` with that cell and min corner.
/// @throws Error naming "heights" for a bad shape, cell, origin or height.
HeightGrid height_grid(const HeightArray& heights, double cell, const Eigen::Vector2d& origin);

void define_errors(py::module_& m);       // footfall::Error → ValueError / OSError
void define_heights(py::module_& m);      // HeightGrid from numpy, the height-map readers
void define_model(py::module_& m);        // RobotModel, ActionGrid, Stance, the margin, FootholdMap
void define_terrain(py::module_& m);      // Terrain: load, generate, info, sample
void define_learning(py::module_& m);     // features, training, weights, scorers, walks
void define_planning(py::module_& m);     // FootstepPlanner, PlanRequest, PlanResult
void define_bench(py::module_& m);        // Suite, run_suite, BenchResult, merge_bench, read_runs
void define_experiments(py::module_& m);  // the terrain-kinds runs, navigation training

}  // namespace footfall::python
