#include "footfall/error.hpp"

#include <gtest/gtest.h>

namespace footfall {
namespace {

TEST(FootfallCheck, PassingConditionDoesNotThrow) {
  const double cell_m = 0.02;
  EXPECT_NO_THROW(FOOTFALL_CHECK(cell_m > 0.0, cell_m));
}

TEST(FootfallCheck, MessageNamesConditionAndValues) {
  const double cell_m = -0.5;
  const int rows = 3;
  try {
    FOOTFALL_CHECK(cell_m > 0.0 && rows > 5, cell_m, rows);
    FAIL() << "no throw";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("cell_m > 0.0 && rows > 5"), std::string::npos) << what;
    EXPECT_NE(what.find("cell_m = -0.5"), std::string::npos) << what;
    EXPECT_NE(what.find("rows = 3"), std::string::npos) << what;
  }
}

TEST(FootfallCheck, SplitsNamesOnlyAtTopLevelCommas) {
  const auto f = [](int a, int b) { return a + b; };
  try {
    FOOTFALL_CHECK(f(1, 2) == 4, f(1, 2), 7);
    FAIL() << "no throw";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("f(1, 2) = 3"), std::string::npos) << what;
    EXPECT_NE(what.find("7 = 7"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace footfall
