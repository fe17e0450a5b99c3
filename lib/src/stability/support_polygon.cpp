#include "footfall/stability/support_polygon.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "footfall/error.hpp"

namespace footfall {

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_2;

Point to_cgal(const Eigen::Vector2d& v) { return {v.x(), v.y()}; }

/// Distance from p to segment [a, b], in plain doubles (also for a == b).
double segment_distance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                        const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (p - (a + t * ab)).norm();
}

/// Margin of p against a counter-clockwise convex polygon, exact in sign.
template <std::size_t N>
double ccw_margin(const std::array<Point, N>& poly, std::size_t n, const Point& p) {
  bool inside = true;
  bool on_boundary = false;
  double d2 = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = poly[i];
    const Point& b = poly[(i + 1) % n];
    const CGAL::Orientation side = CGAL::orientation(a, b, p);
    if (side == CGAL::RIGHT_TURN) inside = false;
    if (side == CGAL::COLLINEAR) on_boundary = true;
    d2 = std::min(d2, CGAL::to_double(CGAL::squared_distance(p, K::Segment_2(a, b))));
  }
  if (!inside) return -std::sqrt(d2);
  return on_boundary ? 0.0 : std::sqrt(d2);
}

Support degenerate_support(std::span<const Eigen::Vector2d> pts, const Eigen::Vector2d& p) {
  double d = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < pts.size(); ++i)
    for (std::size_t j = i; j < pts.size(); ++j)
      d = std::min(d, segment_distance(p, pts[i], pts[j]));
  // A segment's points have no interior: the margin is minus the distance,
  // and a COM exactly on the segment is still unstable (degenerate = true).
  return Support{.margin_m = -d, .area_m2 = 0.0, .degenerate = true};
}

}  // namespace

Support triangle_support(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                         const Eigen::Vector2d& c, const Eigen::Vector2d& p) {
  std::array<Point, 3> tri{to_cgal(a), to_cgal(b), to_cgal(c)};
  const CGAL::Orientation o = CGAL::orientation(tri[0], tri[1], tri[2]);
  if (o == CGAL::COLLINEAR) {
    const std::array<Eigen::Vector2d, 3> pts{a, b, c};
    return degenerate_support(pts, p);
  }
  if (o == CGAL::CLOCKWISE) std::swap(tri[1], tri[2]);
  const double area = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  return Support{.margin_m = ccw_margin(tri, 3, to_cgal(p)), .area_m2 = area, .degenerate = false};
}

Support polygon_support(std::span<const Eigen::Vector2d> feet, const Eigen::Vector2d& p) {
  if (feet.size() < 3 || feet.size() > 8)
    throw Error("support polygon: needs 3 to 8 feet, got " + std::to_string(feet.size()));
  std::array<Point, 8> in{};
  for (std::size_t i = 0; i < feet.size(); ++i) in[i] = to_cgal(feet[i]);
  std::array<Point, 8> hull{};
  const auto end = CGAL::convex_hull_2(in.begin(), in.begin() + feet.size(), hull.begin());
  const auto n = static_cast<std::size_t>(end - hull.begin());
  if (n < 3) return degenerate_support(feet, p);
  double area2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const Point& u = hull[i];
    const Point& v = hull[(i + 1) % n];
    area2 += u.x() * v.y() - v.x() * u.y();
  }
  return Support{
      .margin_m = ccw_margin(hull, n, to_cgal(p)), .area_m2 = 0.5 * area2, .degenerate = false};
}

int convex_hull(std::span<const Eigen::Vector2d> pts, std::array<Eigen::Vector2d, 8>& hull) {
  if (pts.size() > 8)
    throw Error("convex hull: at most 8 points, got " + std::to_string(pts.size()));
  std::array<Point, 8> in{}, out{};
  for (std::size_t i = 0; i < pts.size(); ++i) in[i] = to_cgal(pts[i]);
  const auto end = CGAL::convex_hull_2(in.begin(), in.begin() + pts.size(), out.begin());
  const int n = static_cast<int>(end - out.begin());
  for (int i = 0; i < n; ++i) hull[i] = {out[i].x(), out[i].y()};
  return n;
}

Eigen::Vector2d triangle_centroid(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                  const Eigen::Vector2d& c) {
  return (a + b + c) / 3.0;
}

Eigen::Vector2d triangle_incentre(const Eigen::Vector2d& a, const Eigen::Vector2d& b,
                                  const Eigen::Vector2d& c) {
  const double la = (b - c).norm();  // side opposite a
  const double lb = (c - a).norm();
  const double lc = (a - b).norm();
  const double sum = la + lb + lc;
  const double area2 = std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
  if (sum <= 0.0 || area2 <= 1e-15 * sum * sum) return triangle_centroid(a, b, c);
  return (la * a + lb * b + lc * c) / sum;
}

}  // namespace footfall
