#include <string>

#include "bindings.hpp"
#include "footfall/error.hpp"

namespace footfall::python {

void define_errors(py::module_& m) {
  // Bad input becomes ValueError; a file that cannot be read or written
  // (footfall names files in quotes after "file", "map" or "cannot write")
  // becomes OSError. Both carry footfall's message.
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const Error& e) {
      const std::string what = e.what();
      const bool io = what.find("no such file") != std::string::npos ||
                      what.find("cannot write") != std::string::npos ||
                      what.find("cannot read") != std::string::npos ||
                      what.find("cannot open") != std::string::npos;
      if (io)
        PyErr_SetString(PyExc_OSError, e.what());
      else
        PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.attr("__version__") = "0.1.0";
}

}  // namespace footfall::python
