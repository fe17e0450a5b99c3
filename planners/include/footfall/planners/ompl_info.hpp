#pragma once
/// @file
/// What footfall::planners was built against. OMPL itself stays in the .cpp.

#include <string>

namespace footfall::planners {

/// "OMPL 1.5.2".
std::string ompl_version();

}  // namespace footfall::planners
