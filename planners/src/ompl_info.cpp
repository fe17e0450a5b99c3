#include "footfall/planners/ompl_info.hpp"

#include <ompl/config.h>

#include <sstream>

namespace footfall::planners {

std::string ompl_version() {
  std::ostringstream out;
  out << "OMPL " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.' << OMPL_PATCH_VERSION;
  return out.str();
}

}  // namespace footfall::planners
