#include "body_feasibility_detail.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <string>

#include "footfall/error.hpp"
#include "footfall/model/leg_kinematics.hpp"

namespace footfall::planners::detail {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kDirections = 16;

/// Largest r ≤ limit with the foot at r in direction θ and `height` below the
/// hip reachable, assuming the reach is star-shaped around straight down.
double reach_along(const LegReach& reach, double theta, double height, double limit) {
  const Eigen::Vector2d dir(std::cos(theta), std::sin(theta));
  const auto ok = [&](double r) { return reach.reachable({r * dir.x(), r * dir.y(), -height}); };
  if (ok(limit)) return limit;
  double lo = 0.0, hi = limit;
  for (int it = 0; it < 40; ++it) {
    const double mid = 0.5 * (lo + hi);
    (ok(mid) ? lo : hi) = mid;
  }
  return lo;
}

/// True when the foot `height` below the hip is reachable at the centre and on
/// the circle of radius `radius` (sampled in kDirections directions).
bool reachable_over(const LegReach& reach, double height, double radius) {
  if (!reach.reachable({0.0, 0.0, -height})) return false;
  for (int d = 0; d < kDirections; ++d) {
    const double theta = 2.0 * kPi * d / kDirections;
    if (!reach.reachable({radius * std::cos(theta), radius * std::sin(theta), -height}))
      return false;
  }
  return true;
}

/// out[o] = extreme of in[(o−k)·stride … (o+k)·stride] (clipped), by a monotonic deque.
template <typename Better>
void sliding(const float* in, std::ptrdiff_t stride, int n, int k, float* out, Better better,
             std::vector<int>& dq) {
  dq.clear();
  std::size_t head = 0;
  for (int i = 0; i < n + k; ++i) {
    if (i < n) {
      while (dq.size() > head && !better(in[dq.back() * stride], in[i * stride])) dq.pop_back();
      dq.push_back(i);
    }
    const int o = i - k;
    if (o < 0) continue;
    while (dq[head] < o - k) ++head;
    out[o * stride] = in[dq[head] * stride];
  }
}

/// The 2-D window extreme of `grid` (px × py, in place), rows then columns.
template <typename Better>
void window_extreme(std::vector<float>& grid, int px, int py, int k, Better better) {
  std::vector<float> line(static_cast<std::size_t>(std::max(px, py))), out(line.size());
  std::vector<int> dq;
  dq.reserve(line.size());
  for (int j = 0; j < py; ++j) {
    float* row = &grid[static_cast<std::size_t>(j) * px];
    std::copy(row, row + px, line.begin());
    sliding(line.data(), 1, px, k, row, better, dq);
  }
  for (int i = 0; i < px; ++i) {
    for (int j = 0; j < py; ++j) line[j] = grid[static_cast<std::size_t>(j) * px + i];
    sliding(line.data(), 1, py, k, out.data(), better, dq);
    for (int j = 0; j < py; ++j) grid[static_cast<std::size_t>(j) * px + i] = out[j];
  }
}

}  // namespace

LegRegion leg_region(const RobotModel& robot, double reach_fraction, bool outer) {
  const LegReach reach(robot);
  const double h0 = robot.nominal_height_m;
  if (!reach.reachable({0.0, 0.0, -h0}))
    throw Error("robot model: a foot straight under the hip at nominal_height_m " +
                std::to_string(h0) + " m is out of the leg's reach");
  LegRegion r;
  r.horizontal_reach_m = robot.leg_length_m();
  for (int d = 0; d < kDirections; ++d)
    r.horizontal_reach_m =
        std::min(r.horizontal_reach_m,
                 reach_along(reach, 2.0 * kPi * d / kDirections, h0, r.horizontal_reach_m));
  // Outer: the square around the whole reach disc, and the heights the leg
  // reaches straight under the hip (the widest range): every foothold a foot
  // could use is inside, so a pose refused with it is surely not standable.
  const double radius = outer ? r.horizontal_reach_m : reach_fraction * r.horizontal_reach_m;
  r.half_m = outer ? radius : radius / std::sqrt(2.0);
  // Star-shaped reach: the circle through the square's corners is reachable
  // at h0 up to rounding; shrink it a hair so the height scan starts inside.
  const double probe = outer ? 0.0 : radius * (1.0 - 1e-6);
  constexpr double kStep = 0.001;  // m
  r.height_min_m = r.height_max_m = h0;
  while (r.height_min_m - kStep > 0.0 && reachable_over(reach, r.height_min_m - kStep, probe))
    r.height_min_m -= kStep;
  while (r.height_max_m + kStep < robot.leg_length_m() &&
         reachable_over(reach, r.height_max_m + kStep, probe))
    r.height_max_m += kStep;
  return r;
}

double residual_spread_m(const std::array<float, 4>& support_m,
                         const std::array<Eigen::Vector2d, 4>& hips_B, double max_tan) {
  // Symmetric hips: Σx = Σy = Σxy = 0, so the slopes separate.
  double sx = 0.0, sy = 0.0, xx = 0.0, yy = 0.0;
  for (int l = 0; l < 4; ++l) {
    sx += support_m[l] * hips_B[l].x();
    sy += support_m[l] * hips_B[l].y();
    xx += hips_B[l].x() * hips_B[l].x();
    yy += hips_B[l].y() * hips_B[l].y();
  }
  const double pitch = std::clamp(sx / xx, -max_tan, max_tan);
  const double roll = std::clamp(sy / yy, -max_tan, max_tan);
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (int l = 0; l < 4; ++l) {
    const double r = support_m[l] - pitch * hips_B[l].x() - roll * hips_B[l].y();
    lo = std::min(lo, r);
    hi = std::max(hi, r);
  }
  return hi - lo;
}

double FootWindows::bytes_needed(const GridGeometry& geo, int k) {
  const double cells = (geo.nx + 2.0 * k + 1.0) * (geo.ny + 2.0 * k + 1.0);
  // Two float extreme grids, a count and a slope summed-area table, scratch lines.
  return cells * (2 * sizeof(float) + sizeof(int) + sizeof(double)) +
         4.0 * (geo.nx + geo.ny + 4.0 * k) * sizeof(float);
}

FootWindows::FootWindows(const FootholdMap& map, int k) : k_(k) {
  const GridGeometry& fg = map.geometry();
  px_ = fg.nx + 2 * k;
  py_ = fg.ny + 2 * k;
  origin_W_ = fg.origin_W - k * fg.cell_m * Eigen::Vector2d::Ones();
  inv_cell_ = 1.0 / fg.cell_m;
  inv_area_ = 1.0F / static_cast<float>((2 * k + 1) * (2 * k + 1));
  constexpr float kInf = std::numeric_limits<float>::infinity();
  const std::size_t n = static_cast<std::size_t>(px_) * py_;
  hi_.assign(n, -kInf);
  lo_.assign(n, kInf);
  const std::size_t sw = static_cast<std::size_t>(px_) + 1;
  count_.assign(sw * (py_ + 1), 0);
  slope_.assign(sw * (py_ + 1), 0.0);
  for (int j = 0; j < py_; ++j) {
    for (int i = 0; i < px_; ++i) {
      const int a = i - k, b = j - k;
      const bool on = a >= 0 && b >= 0 && a < fg.nx && b < fg.ny;
      const FootholdCell* c = on ? &map.cell(a, b) : nullptr;
      const bool valid = c != nullptr && c->valid();
      const std::size_t p = static_cast<std::size_t>(j) * px_ + i;
      if (valid) hi_[p] = lo_[p] = c->height_m;
      const std::size_t s = (j + 1) * sw + (i + 1);
      count_[s] = count_[s - 1] + count_[s - sw] - count_[s - sw - 1] + (valid ? 1 : 0);
      slope_[s] =
          slope_[s - 1] + slope_[s - sw] - slope_[s - sw - 1] + (valid ? c->slope_rad : 0.0);
    }
  }
  window_extreme(hi_, px_, py_, k, [](float a, float b) { return a > b; });
  window_extreme(lo_, px_, py_, k, [](float a, float b) { return a < b; });
  // No valid foothold in the window: NaN rather than an infinity.
  constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();
  for (std::size_t p = 0; p < n; ++p)
    if (std::isinf(hi_[p])) hi_[p] = lo_[p] = kNaN;
}

}  // namespace footfall::planners::detail
