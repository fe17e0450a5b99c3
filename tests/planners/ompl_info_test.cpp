#include "footfall/planners/ompl_info.hpp"

#include <gtest/gtest.h>

namespace footfall::planners {
namespace {

TEST(OmplInfo, ReportsTheLinkedOmplVersion) {
  const std::string v = ompl_version();
  EXPECT_EQ(v.rfind("OMPL 1.", 0), 0u) << v;
}

}  // namespace
}  // namespace footfall::planners
