#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include <memory>
#include <sstream>
#include <string>

#include "bindings.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/model/foothold_presets.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/model/stance.hpp"
#include "footfall/stability/support_polygon.hpp"

namespace footfall::python {

namespace {

/// One field of every cell as an (ny, nx) float array, row j = y index.
py::array_t<float> cell_field(const FootholdMap& map, float FootholdCell::*field) {
  const GridGeometry& g = map.geometry();
  py::array_t<float> out({g.ny, g.nx});
  auto v = out.mutable_unchecked<2>();
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) v(j, i) = map.cell(i, j).*field;
  return out;
}

}  // namespace

void define_model(py::module_& m) {
  py::enum_<Leg>(m, "Leg", "The legs, numbered as in the report: 1 = LF, 2 = RF, 3 = LH, 4 = RH.")
      .value("LF", Leg::kLF)
      .value("RF", Leg::kRF)
      .value("LH", Leg::kLH)
      .value("RH", Leg::kRH);

  py::class_<RobotModel>(m, "RobotModel", "Every number of the robot (metres, radians).")
      .def(py::init<>())
      .def_static("preset", &robot_preset, py::arg("name"), "A preset: 'small' or 'medium'.")
      .def_readwrite("name", &RobotModel::name)
      .def_readwrite("body_length", &RobotModel::body_length_m)
      .def_readwrite("body_width", &RobotModel::body_width_m)
      .def_readwrite("thigh_length", &RobotModel::thigh_length_m)
      .def_readwrite("shank_length", &RobotModel::shank_length_m)
      .def_readwrite("nominal_height", &RobotModel::nominal_height_m)
      .def_readwrite("max_step_height", &RobotModel::max_step_height_m)
      .def_readwrite("grid_cell", &RobotModel::grid_cell_m)
      .def("hip", &RobotModel::hip_B, py::arg("leg"), "Hip of a leg in the body frame [m].")
      .def("validate", &RobotModel::validate, "Raises ValueError naming a bad field.")
      .def("__repr__", [](const RobotModel& r) {
        std::ostringstream s;
        s << "RobotModel('" << r.name << "', body " << r.body_length_m << " x " << r.body_width_m
          << " m, legs " << r.thigh_length_m << " + " << r.shank_length_m << " m)";
        return s.str();
      });

  py::class_<ActionGrid>(m, "ActionGrid", "The grid of foot offsets an action indexes.")
      .def_static("preset", &action_grid_preset, py::arg("name"), py::arg("cell"),
                  "'seed70', 'seed70-zero' or 'nav144' with the given cell [m].")
      .def_readonly("columns", &ActionGrid::columns)
      .def_readonly("rows", &ActionGrid::rows)
      .def_readonly("first_row", &ActionGrid::first_row)
      .def_readonly("cell", &ActionGrid::cell_m)
      .def("__len__", &ActionGrid::size)
      .def("offset", &ActionGrid::offset_B, py::arg("action"),
           "(forward, left) offset of an action in the body frame [m].")
      .def("__repr__", [](const ActionGrid& g) {
        return "ActionGrid(" + std::to_string(g.columns) + " x " + std::to_string(g.rows) + ")";
      });

  py::class_<Stance>(m, "Stance", "Four feet in the world frame, the body, the next leg.")
      .def_static(
          "nominal",
          [](const RobotModel& r, double x, double y, double yaw) {
            return nominal_stance(r, {x, y}, yaw, 0.0, Leg::kLH);
          },
          py::arg("robot"), py::arg("x") = 0.0, py::arg("y") = 0.0, py::arg("yaw") = 0.0,
          "Feet under the hips on level ground.")
      .def_property_readonly(
          "feet",
          [](const Stance& s) {
            Eigen::Matrix<double, 4, 3, Eigen::RowMajor> f;
            for (int k = 0; k < 4; ++k) f.row(k) = s.p_WF[k].transpose();
            return f;
          },
          "(4, 3) array: LF, RF, LH, RH [m].")
      .def_property_readonly("com", [](const Stance& s) { return s.body.p_WB; })
      .def_readonly("next_leg", &Stance::next_leg)
      .def("__repr__", [](const Stance& s) {
        std::ostringstream o;
        o << "Stance(com=(" << s.body.p_WB.x() << ", " << s.body.p_WB.y() << "), next "
          << to_string(s.next_leg) << ")";
        return o.str();
      });

  m.def(
      "triangle_margin",
      [](const Eigen::Vector2d& a, const Eigen::Vector2d& b, const Eigen::Vector2d& c,
         const Eigen::Vector2d& p) { return triangle_support(a, b, c, p).margin_m; },
      py::arg("a"), py::arg("b"), py::arg("c"), py::arg("com"),
      "Signed distance [m] of the COM from the nearest edge of the support triangle "
      "(exact predicates; negative outside).");

  m.def(
      "foothold_reason_names",
      [] {
        std::vector<std::string> names;
        for (std::string_view n : foothold_reason_names()) names.emplace_back(n);
        return names;
      },
      "Why a cell is or is not a foothold, in the order of FootholdMap.reason's values.");

  py::class_<FootholdMap, std::shared_ptr<FootholdMap>>(
      m, "FootholdMap",
      "The dense 2.5-D grid of foothold candidates (immutable). Its (ny, nx) arrays have row 0 "
      "at minimum y.")
      .def_static(
          "from_heights",
          [](const HeightGrid& heights, const std::string& robot) {
            const FootholdOptions options = foothold_options(robot_preset(robot));
            py::gil_scoped_release release;
            return std::make_shared<FootholdMap>(FootholdMap::from_heights(heights, options));
          },
          py::arg("heights"), py::arg("robot") = "small",
          "Footholds from a HeightGrid, with the thresholds of a robot preset.")
      .def_static(
          "from_heights",
          [](const HeightArray& heights, double cell, const Eigen::Vector2d& origin,
             const std::string& robot) {
            const HeightGrid grid = height_grid(heights, cell, origin);
            const FootholdOptions options = foothold_options(robot_preset(robot));
            py::gil_scoped_release release;
            return std::make_shared<FootholdMap>(FootholdMap::from_heights(grid, options));
          },
          py::arg("heights"), py::arg("cell"), py::arg("origin") = Eigen::Vector2d::Zero().eval(),
          py::arg("robot") = "small",
          "Footholds straight from an (ny, nx) array of heights [m] (row 0 at minimum y, NaN = no "
          "support), `cell` metres a side, min corner `origin` (x, y); heights stay exact.")
      .def_property_readonly("origin", [](const FootholdMap& f) { return f.geometry().origin_W; })
      .def_property_readonly("cell", [](const FootholdMap& f) { return f.geometry().cell_m; })
      .def_property_readonly(
          "shape",
          [](const FootholdMap& f) { return py::make_tuple(f.geometry().ny, f.geometry().nx); })
      .def_property_readonly(
          "height", [](const FootholdMap& f) { return cell_field(f, &FootholdCell::height_m); },
          "(ny, nx) heights [m], NaN where there is no support.")
      .def_property_readonly(
          "slope", [](const FootholdMap& f) { return cell_field(f, &FootholdCell::slope_rad); },
          "(ny, nx) slopes [rad].")
      .def_property_readonly(
          "roughness",
          [](const FootholdMap& f) { return cell_field(f, &FootholdCell::roughness_m); })
      .def_property_readonly(
          "edge_distance",
          [](const FootholdMap& f) { return cell_field(f, &FootholdCell::edge_distance_m); })
      .def_property_readonly(
          "valid",
          [](const FootholdMap& f) {
            const GridGeometry& g = f.geometry();
            py::array_t<bool> out({g.ny, g.nx});
            auto v = out.mutable_unchecked<2>();
            for (int j = 0; j < g.ny; ++j)
              for (int i = 0; i < g.nx; ++i) v(j, i) = f.cell(i, j).valid();
            return out;
          },
          "(ny, nx) booleans: may a foot stand there.")
      .def_property_readonly(
          "reason",
          [](const FootholdMap& f) {
            const GridGeometry& g = f.geometry();
            py::array_t<std::uint8_t> out({g.ny, g.nx});
            auto v = out.mutable_unchecked<2>();
            for (int j = 0; j < g.ny; ++j)
              for (int i = 0; i < g.nx; ++i)
                v(j, i) = static_cast<std::uint8_t>(f.cell(i, j).reason);
            return out;
          },
          "(ny, nx) why a foot may not stand there: an index into foothold_reason_names() "
          "(0 valid, 1 no_support, 2 too_steep, 3 too_rough, 4 near_edge).")
      .def(
          "height_at",
          [](const FootholdMap& f, double x, double y) {
            const FootholdCell* c = f.at(x, y);
            return c == nullptr ? std::numeric_limits<double>::quiet_NaN()
                                : static_cast<double>(c->height_m);
          },
          py::arg("x"), py::arg("y"), "Height under (x, y), NaN off the map or without support.")
      .def("valid_fraction", &FootholdMap::valid_fraction)
      .def("__repr__", [](const FootholdMap& f) {
        std::ostringstream o;
        o << "FootholdMap(" << f.geometry().nx << " x " << f.geometry().ny << " cells of "
          << f.geometry().cell_m << " m, " << 100.0 * f.valid_fraction() << " % valid)";
        return o.str();
      });
}

}  // namespace footfall::python
