#include "footfall/model/action_grid.hpp"

#include <gtest/gtest.h>

#include "footfall/error.hpp"

namespace footfall {
namespace {

TEST(ActionGrid, AllSeventyActionsMatchTheReportFormula) {
  const ActionGrid grid = action_grid_preset("seed70", 0.02);
  ASSERT_EQ(grid.size(), 70);
  for (int a = 0; a < 70; ++a) {
    const int report_ax = (a % 5) - 2;  // report eq. (2): lateral
    const int report_ay = a / 5 + 1;    // report eq. (3): forward
    const Eigen::Vector2d d = grid.offset_B(a);
    EXPECT_DOUBLE_EQ(d.x(), report_ay * 0.02) << a;
    EXPECT_DOUBLE_EQ(d.y(), report_ax * 0.02) << a;
  }
  EXPECT_DOUBLE_EQ(grid.offset_B(0).x(), 0.02);
  EXPECT_DOUBLE_EQ(grid.offset_B(69).x(), 0.28);
  EXPECT_DOUBLE_EQ(grid.offset_B(69).y(), 0.04);
}

TEST(ActionGrid, ZeroRowGridOffersAStayInPlace) {
  const ActionGrid grid = action_grid_preset("seed70-zero", 0.02);
  EXPECT_EQ(grid.offset_B(2), Eigen::Vector2d(0.0, 0.0));
}

TEST(ActionGrid, RejectsOutOfRangeActionsAndBadGrids) {
  const ActionGrid grid;
  EXPECT_THROW((void)grid.offset_B(70), Error);
  EXPECT_THROW((void)grid.offset_B(-1), Error);
  EXPECT_THROW(action_grid_preset("seed71", 0.02), Error);
  EXPECT_THROW(action_grid_preset("seed70", 0.0), Error);
  EXPECT_THROW(action_grid_preset("seed70", -0.02), Error);
  EXPECT_THROW((ActionGrid{.columns = 0}.validate()), Error);
  EXPECT_THROW((ActionGrid{.columns = 100, .rows = 100}.validate()), Error);
}

}  // namespace
}  // namespace footfall
