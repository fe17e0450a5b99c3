#include "footfall/versions.hpp"

#include <CGAL/version_macros.h>
#include <nlopt.h>

#include <Eigen/Core>
#include <sstream>

namespace footfall {

std::string version() { return "0.1.0"; }

std::string core_dependency_versions() {
  int major = 0, minor = 0, bugfix = 0;
  nlopt_version(&major, &minor, &bugfix);
  std::ostringstream out;
  out << "Eigen " << EIGEN_WORLD_VERSION << '.' << EIGEN_MAJOR_VERSION << '.' << EIGEN_MINOR_VERSION
      << ", CGAL " << CGAL_VERSION_STR << ", NLopt " << major << '.' << minor << '.' << bugfix;
  return out.str();
}

}  // namespace footfall
