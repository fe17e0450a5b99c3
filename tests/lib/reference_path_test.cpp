#include "footfall/model/reference_path.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "footfall/error.hpp"

namespace footfall {
namespace {

TEST(ReferencePath, StraightPathErrors) {
  const ReferencePath path = ReferencePath::straight({0.0, 0.0}, 0.0, 10.0);
  const PathProjection p = path.project({3.0, 0.25});
  EXPECT_DOUBLE_EQ(p.arclength_m, 3.0);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.25);
  EXPECT_DOUBLE_EQ(p.signed_distance_m, 0.25);
  EXPECT_DOUBLE_EQ(p.tangent_yaw_rad, 0.0);
  EXPECT_DOUBLE_EQ(path.project({3.0, -0.25}).signed_distance_m, -0.25);
}

TEST(ReferencePath, LShapedPathTangentAndArclength) {
  const ReferencePath path({{0.0, 0.0}, {2.0, 0.0}, {2.0, 3.0}});
  EXPECT_DOUBLE_EQ(path.length_m(), 5.0);
  const PathProjection p = path.project({2.5, 1.0});  // beside the second leg
  EXPECT_DOUBLE_EQ(p.arclength_m, 3.0);
  EXPECT_DOUBLE_EQ(p.distance_m, 0.5);
  EXPECT_NEAR(p.tangent_yaw_rad, std::numbers::pi / 2, 1e-15);
  EXPECT_LT(p.signed_distance_m, 0.0);                  // right of a path heading +y
  const PathProjection end = path.project({5.0, 7.0});  // beyond the end
  EXPECT_DOUBLE_EQ(end.arclength_m, 5.0);
  EXPECT_DOUBLE_EQ(end.distance_m, 5.0);
}

TEST(ReferencePath, RejectsBadPolylines) {
  EXPECT_THROW(ReferencePath({{0.0, 0.0}}), Error);
  EXPECT_THROW(ReferencePath({{0.0, 0.0}, {0.0, 0.0}}), Error);
  EXPECT_THROW(ReferencePath({{0.0, 0.0}, {std::nan(""), 1.0}}), Error);
  EXPECT_THROW(ReferencePath::straight({0.0, 0.0}, 0.0, -1.0), Error);
}

}  // namespace
}  // namespace footfall
