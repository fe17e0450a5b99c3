// The footfall Python module: a table of contents. Each area binds itself in
// its own file; this one only calls them, in dependency order.
#include "bindings.hpp"
#include "viewer.hpp"

PYBIND11_MODULE(_footfall, m) {
  m.doc() =
      "footfall: quadruped footstep planning on uneven terrain with a TD(0)-learned value.\n"
      "Frames and units follow REP-103 (x forward, y left, z up; metres, radians).\n"
      "Grid arrays are (ny, nx): row 0 at minimum y, column 0 at minimum x.";
  footfall::python::define_errors(m);
  footfall::python::define_heights(m);
  footfall::python::define_model(m);
  footfall::python::define_terrain(m);
  footfall::python::define_learning(m);
  footfall::python::define_planning(m);
  footfall::python::define_bench(m);
  footfall::python::define_experiments(m);
  footfall::python::define_viewer(m);
  m.attr("_source_data_dir") = FOOTFALL_SOURCE_DATA_DIR;
}
