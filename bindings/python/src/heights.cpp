// Height grids as numpy arrays, and the height-map readers. One row order
// everywhere in Python: an (ny, nx) array's row 0 is the minimum y and column
// 0 the minimum x, as FootholdMap.height has it. Files keep their own order
// (a PGM or CSV's first row is +y); the readers turn it into this one.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <sstream>
#include <string>

#include "bindings.hpp"
#include "footfall/error.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/terrain/heightmap.hpp"

namespace footfall::python {

HeightGrid height_grid(const HeightArray& heights, double cell, const Eigen::Vector2d& origin) {
  if (heights.ndim() != 2)
    throw Error("heights: expected a 2-D array (ny, nx), row 0 at minimum y; got " +
                std::to_string(heights.ndim()) + " dimensions");
  HeightGrid g;
  g.geometry.origin_W = origin;
  g.geometry.cell_m = cell;
  g.geometry.ny = static_cast<int>(heights.shape(0));
  g.geometry.nx = static_cast<int>(heights.shape(1));
  if (static_cast<py::ssize_t>(g.geometry.ny) != heights.shape(0) ||
      static_cast<py::ssize_t>(g.geometry.nx) != heights.shape(1))
    throw Error("heights: the array is too large for a height grid");
  g.geometry.validate("heights");
  const auto v = heights.unchecked<2>();
  g.height_m.resize(g.geometry.cell_count());
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) g.at(i, j) = static_cast<float>(v(j, i));
  g.validate("heights");
  return g;
}

void define_heights(py::module_& m) {
  py::class_<HeightGrid>(m, "HeightGrid",
                         "Heights on a regular x-y grid [m], NaN where there is no support. "
                         "`heights` is (ny, nx): row 0 at minimum y, column 0 at minimum x; "
                         "`origin` is the grid's min corner (x, y).")
      .def(py::init(&height_grid), py::arg("heights"), py::arg("cell"),
           py::arg("origin") = Eigen::Vector2d::Zero().eval())
      .def_property_readonly(
          "heights",
          [](const HeightGrid& g) {
            py::array_t<float> out({g.geometry.ny, g.geometry.nx});
            auto v = out.mutable_unchecked<2>();
            for (int j = 0; j < g.geometry.ny; ++j)
              for (int i = 0; i < g.geometry.nx; ++i) v(j, i) = g.at(i, j);
            return out;
          },
          "(ny, nx) heights [m], row 0 at minimum y (a copy)")
      .def_property_readonly("cell", [](const HeightGrid& g) { return g.geometry.cell_m; })
      .def_property_readonly("origin", [](const HeightGrid& g) { return g.geometry.origin_W; })
      .def_property_readonly(
          "shape", [](const HeightGrid& g) { return py::make_tuple(g.geometry.ny, g.geometry.nx); })
      .def("__repr__", [](const HeightGrid& g) {
        std::ostringstream o;
        o << "HeightGrid(" << g.geometry.nx << " x " << g.geometry.ny << " cells of "
          << g.geometry.cell_m << " m, origin (" << g.geometry.origin_W.x() << ", "
          << g.geometry.origin_W.y() << "))";
        return o.str();
      });

  m.def(
      "read_heightmap",
      [](const std::string& path, double cell, double z_scale, const Eigen::Vector2d& origin,
         double z_offset) {
        terrain::HeightmapImport import;
        import.cell_m = cell;
        import.z_scale_m = z_scale;
        import.origin_W = origin;
        import.z_offset_m = z_offset;
        py::gil_scoped_release release;
        return terrain::read_heightmap(path, import);
      },
      py::arg("path"), py::arg("cell") = 0.02, py::arg("z_scale") = 1.0,
      py::arg("origin") = Eigen::Vector2d::Zero().eval(), py::arg("z_offset") = 0.0,
      "Read a PGM (height = grey / max grey * z_scale) or CSV (metres; an empty field is no "
      "support) height map. The file's first row is +y; the HeightGrid's row 0 is minimum y.");
  m.def(
      "read_ihmc_heightmap",
      [](const std::string& path) {
        py::gil_scoped_release release;
        return terrain::read_ihmc_heightmap(path);
      },
      py::arg("path"), "Read an IHMC footstep-planner height map (.json) into a HeightGrid.");
}

}  // namespace footfall::python
