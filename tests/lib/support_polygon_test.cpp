#include "footfall/stability/support_polygon.hpp"

#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "footfall/error.hpp"

namespace footfall {
namespace {

const Eigen::Vector2d kA{0.0, 0.0}, kB{1.0, 0.0}, kC{0.0, 1.0};

TEST(TriangleSupport, InsideMarginIsDistanceToNearestEdge) {
  const Support s = triangle_support(kA, kB, kC, {0.25, 0.25});
  EXPECT_FALSE(s.degenerate);
  EXPECT_DOUBLE_EQ(s.margin_m, 0.25);  // to x = 0 and y = 0; the hypotenuse is 0.354 away
  EXPECT_DOUBLE_EQ(s.area_m2, 0.5);
  const Support near_hyp = triangle_support(kA, kB, kC, {0.4, 0.4});
  EXPECT_NEAR(near_hyp.margin_m, 0.2 / std::sqrt(2.0), 1e-15);
}

TEST(TriangleSupport, WindingDoesNotMatter) {
  const Eigen::Vector2d p{0.2, 0.3};
  EXPECT_DOUBLE_EQ(triangle_support(kA, kB, kC, p).margin_m,
                   triangle_support(kA, kC, kB, p).margin_m);
}

TEST(TriangleSupport, OutsideIsNegative) {
  EXPECT_DOUBLE_EQ(triangle_support(kA, kB, kC, {-0.5, 0.25}).margin_m, -0.5);
  // Beyond a vertex the nearest point is the vertex.
  EXPECT_NEAR(triangle_support(kA, kB, kC, {2.0, -1.0}).margin_m, -std::sqrt(2.0), 1e-15);
  // (1, 1) is 1/√2 from the hypotenuse x + y = 1, nearest at (0.5, 0.5).
  EXPECT_NEAR(triangle_support(kA, kB, kC, {1.0, 1.0}).margin_m, -1.0 / std::sqrt(2.0), 1e-15);
}

TEST(TriangleSupport, OnEdgeIsExactlyZero) {
  EXPECT_EQ(triangle_support(kA, kB, kC, {0.5, 0.0}).margin_m, 0.0);
  EXPECT_EQ(triangle_support(kA, kB, kC, {0.5, 0.5}).margin_m, 0.0);  // on the hypotenuse
  EXPECT_EQ(triangle_support(kA, kB, kC, kB).margin_m, 0.0);          // a vertex
  // A point a hair inside the hypotenuse: the exact predicate still says inside.
  const Support hair = triangle_support(kA, kB, kC, {0.5, 0.5 - 1e-15});
  EXPECT_GT(hair.margin_m, 0.0);
}

TEST(TriangleSupport, CollinearFeetAreDegenerateAndUnstable) {
  const Support s = triangle_support(kA, kB, {2.0, 0.0}, {0.5, 0.0});
  EXPECT_TRUE(s.degenerate);
  EXPECT_EQ(s.area_m2, 0.0);
  EXPECT_FALSE(is_stable(s, 0.0));  // even with the COM on the segment
  const Support off = triangle_support(kA, kB, {2.0, 0.0}, {0.5, 0.3});
  EXPECT_DOUBLE_EQ(off.margin_m, -0.3);
}

TEST(TriangleSupport, CoincidentFeetAreDegenerate) {
  const Support two = triangle_support(kA, kA, kB, {0.5, 0.5});
  EXPECT_TRUE(two.degenerate);
  EXPECT_DOUBLE_EQ(two.margin_m, -0.5);
  const Support one = triangle_support(kA, kA, kA, {3.0, 4.0});
  EXPECT_TRUE(one.degenerate);
  EXPECT_DOUBLE_EQ(one.margin_m, -5.0);
}

TEST(TriangleSupport, StabilityUsesEpsilon) {
  const Support s = triangle_support(kA, kB, kC, {-0.01, 0.5});
  EXPECT_FALSE(is_stable(s, 0.0));
  EXPECT_TRUE(is_stable(s, 0.02));
}

TEST(PolygonSupport, RectangleMarginsAndArea) {
  const std::array<Eigen::Vector2d, 5> feet{Eigen::Vector2d{0.3, 0.2},
                                            {-0.3, 0.2},
                                            {-0.3, -0.2},
                                            {0.3, -0.2},
                                            {0.0, 0.1}};  // one interior point
  const Support centre = polygon_support(feet, {0.0, 0.0});
  EXPECT_NEAR(centre.margin_m, 0.2, 1e-15);
  EXPECT_NEAR(centre.area_m2, 0.24, 1e-15);
  EXPECT_NEAR(polygon_support(feet, {0.5, 0.0}).margin_m, -0.2, 1e-15);
  EXPECT_EQ(polygon_support(feet, {0.3, 0.0}).margin_m, 0.0);
}

TEST(PolygonSupport, DegenerateAndTooFewFeet) {
  const std::array<Eigen::Vector2d, 4> line{
      Eigen::Vector2d{0.0, 0.0}, {1.0, 1.0}, {2.0, 2.0}, {3.0, 3.0}};
  EXPECT_TRUE(polygon_support(line, {0.0, 1.0}).degenerate);
  const std::array<Eigen::Vector2d, 2> two{Eigen::Vector2d{0.0, 0.0}, {1.0, 0.0}};
  EXPECT_THROW(polygon_support(two, {0.0, 0.0}), Error);
}

TEST(TriangleCentres, IncentreHasTheLargestMargin) {
  const Eigen::Vector2d a{0.0, 0.0}, b{4.0, 0.0}, c{0.0, 3.0};  // 3-4-5: inradius 1
  const Eigen::Vector2d i = triangle_incentre(a, b, c);
  EXPECT_NEAR((i - Eigen::Vector2d(1.0, 1.0)).norm(), 0.0, 1e-15);
  const double best = triangle_support(a, b, c, i).margin_m;
  EXPECT_NEAR(best, 1.0, 1e-15);
  for (double dx : {-0.05, 0.05})
    for (double dy : {-0.05, 0.05})
      EXPECT_LT(triangle_support(a, b, c, i + Eigen::Vector2d(dx, dy)).margin_m, best);
  EXPECT_NEAR((triangle_centroid(a, b, c) - Eigen::Vector2d(4.0 / 3, 1.0)).norm(), 0.0, 1e-15);
  // Degenerate: the incentre falls back to the centroid.
  EXPECT_NEAR((triangle_incentre(a, b, {8.0, 0.0}) - Eigen::Vector2d(4.0, 0.0)).norm(), 0.0, 1e-15);
}

}  // namespace
}  // namespace footfall
