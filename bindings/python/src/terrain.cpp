#include <pybind11/eigen.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>

#include "bindings.hpp"
#include "footfall/model/foothold_presets.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall::python {

void define_terrain(py::module_& m) {
  using terrain::Terrain;
  py::class_<terrain::OctreeInfo>(m, "TerrainInfo")
      .def_readonly("resolution", &terrain::OctreeInfo::resolution_m)
      .def_readonly("leaf_count", &terrain::OctreeInfo::leaf_count)
      .def_readonly("occupied_leaf_count", &terrain::OctreeInfo::occupied_leaf_count)
      .def_readonly("min", &terrain::OctreeInfo::min_W)
      .def_readonly("max", &terrain::OctreeInfo::max_W)
      .def("__repr__", [](const terrain::OctreeInfo& i) {
        std::ostringstream o;
        o << "TerrainInfo(resolution " << i.resolution_m << " m, " << i.leaf_count << " leaves)";
        return o.str();
      });

  py::class_<Terrain>(m, "Terrain", "Terrain in an OctoMap occupancy octree.")
      .def_static(
          "load",
          [](const std::string& path) {
            py::gil_scoped_release release;
            return Terrain::load_any(path);
          },
          py::arg("path"), "Read a .bt or .ot file, or an IHMC height map (.json).")
      .def_static(
          "from_heights",
          [](const HeightGrid& heights) {
            py::gil_scoped_release release;
            return Terrain::from_heights(heights);
          },
          py::arg("heights"), "Voxelise a HeightGrid (heights round to the voxel).")
      .def_static(
          "from_heights",
          [](const HeightArray& heights, double cell, const Eigen::Vector2d& origin) {
            const HeightGrid grid = height_grid(heights, cell, origin);
            py::gil_scoped_release release;
            return Terrain::from_heights(grid);
          },
          py::arg("heights"), py::arg("cell"), py::arg("origin") = Eigen::Vector2d::Zero().eval(),
          "Voxelise an (ny, nx) array of heights [m] (row 0 at minimum y, NaN = no support), "
          "`cell` metres a side (the octree's resolution), min corner `origin` (x, y).")
      .def_static(
          "generate",
          [](const std::string& kind, double difficulty, std::uint64_t seed, double length,
             double width, double cell) {
            terrain::GeneratorOptions o;
            o.kind = terrain::terrain_kind_from_string(kind);
            o.difficulty = difficulty;
            o.seed = seed;
            o.length_m = length;
            o.width_m = width;
            o.cell_m = cell;
            py::gil_scoped_release release;
            return Terrain::from_heights(terrain::generate_heights(o));
          },
          py::arg("kind"), py::arg("difficulty") = 0.3, py::arg("seed") = 1,
          py::arg("length") = 6.0, py::arg("width") = 2.0, py::arg("cell") = 0.02,
          "A seeded generated terrain along +x: flat, slope, rough, stairs_up, stairs_down, "
          "stepping_stones, gaps, blocks or pyramid.")
      .def("save", &Terrain::save, py::arg("path"), "Write .bt or .ot (atomically).")
      .def("info", &Terrain::info)
      .def(
          "sample",
          [](const Terrain& t, double cell, double max_surface_z, const std::string& robot) {
            terrain::SampleOptions o;
            o.cell_m = cell;
            o.foothold = foothold_options(robot_preset(robot));
            if (!std::isnan(max_surface_z)) o.max_surface_z_m = max_surface_z;
            py::gil_scoped_release release;
            return std::make_shared<FootholdMap>(t.sample(o));
          },
          py::arg("cell") = 0.0, py::arg("max_surface_z") = std::nan(""),
          py::arg("robot") = "small",
          "Sample into a FootholdMap (cell 0: the octree's resolution) with the foothold "
          "thresholds of a robot preset ('small', 'medium' or 'large').")
      .def("__repr__", [](const Terrain& t) {
        return "Terrain(resolution " + std::to_string(t.resolution_m()) + " m)";
      });
  m.attr("terrain_kinds") = py::cast(std::vector<std::string>(terrain::terrain_kind_names().begin(),
                                                              terrain::terrain_kind_names().end()));
}

}  // namespace footfall::python
