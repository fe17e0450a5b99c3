#pragma once
/// @file
/// Versions of footfall and of the libraries footfall::core was built against.

#include <string>

namespace footfall {

/// footfall's own version, "major.minor.patch".
std::string version();
/// "Eigen 3.4.0, CGAL 5.5.1, NLopt 2.7.1": what footfall::core links.
std::string core_dependency_versions();

}  // namespace footfall
