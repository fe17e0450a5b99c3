#pragma once
// The 3-D plan page (viewer.cpp), in its own header so that bindings.hpp stays as it is.
#include "bindings.hpp"

namespace footfall::python {
void define_viewer(py::module_& m);  // view: the self-contained 3-D plan page
}  // namespace footfall::python
