#include "footfall/model/foothold_map.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {

constexpr NameTable<FootholdReason, 5> kReasons{
    "foothold reason", {"valid", "no_support", "too_steep", "too_rough", "near_edge"}};

void check_positive(double value, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value))
    throw Error(std::string("foothold options: ") + field + " must be positive and finite, got " +
                std::to_string(value));
}

void check_non_negative(double value, const char* field) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw Error(std::string("foothold options: ") + field +
                " must be non-negative and finite, got " + std::to_string(value));
}

/// Squared Euclidean distance transform of one line (Felzenszwalb and
/// Huttenlocher, "Distance Transforms of Sampled Functions", 2012): d[q] =
/// min_p (q − p)² + f[p]. `v` and `z` are scratch of size n and n + 1.
void edt_1d(const double* f, double* d, int n, std::vector<int>& v, std::vector<double>& z) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  int k = 0;
  v[0] = 0;
  z[0] = -kInf;
  z[1] = kInf;
  for (int q = 1; q < n; ++q) {
    if (f[q] == kInf) continue;
    if (f[v[k]] == kInf) {  // no finite parabola yet: replace the placeholder
      v[k] = q;
      continue;
    }
    double s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    while (k > 0 && s <= z[k]) {
      --k;
      s = ((f[q] + q * q) - (f[v[k]] + v[k] * v[k])) / (2.0 * q - 2.0 * v[k]);
    }
    ++k;
    v[k] = q;
    z[k] = s;
    z[k + 1] = kInf;
  }
  k = 0;
  for (int q = 0; q < n; ++q) {
    while (z[k + 1] < q) ++k;
    const double dq = q - v[k];
    d[q] = f[v[k]] == kInf ? kInf : dq * dq + f[v[k]];
  }
}

/// Distance in cells from each cell centre to the nearest edge site, for a
/// grid padded by one ring of sites (outside the map there is no support).
std::vector<double> edge_distances_cells(const HeightGrid& g, double edge_height_m) {
  const int nx = g.geometry.nx, ny = g.geometry.ny;
  const int px = nx + 2, py = ny + 2;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<double> f(static_cast<std::size_t>(px) * py, 0.0);  // 0 = site
  const auto supported = [&](int i, int j) {
    return i >= 0 && j >= 0 && i < nx && j < ny && !std::isnan(g.at(i, j));
  };
  for (int j = 0; j < ny; ++j) {
    for (int i = 0; i < nx; ++i) {
      if (!supported(i, j)) continue;
      const float h = g.at(i, j);
      bool edge = false;
      constexpr std::array<std::array<int, 2>, 4> kNbrs{{{1, 0}, {-1, 0}, {0, 1}, {0, -1}}};
      for (const auto& o : kNbrs) {
        const int a = i + o[0], b = j + o[1];
        if (supported(a, b) && std::abs(g.at(a, b) - h) > edge_height_m + kHeightTolerance_m)
          edge = true;
      }
      f[static_cast<std::size_t>(j + 1) * px + (i + 1)] = edge ? 0.0 : kInf;
    }
  }
  // Columns, then rows.
  const int n = std::max(px, py);
  std::vector<double> in(n), out(n), zs(n + 1);
  std::vector<int> v(n);
  for (int i = 0; i < px; ++i) {
    for (int j = 0; j < py; ++j) in[j] = f[static_cast<std::size_t>(j) * px + i];
    edt_1d(in.data(), out.data(), py, v, zs);
    for (int j = 0; j < py; ++j) f[static_cast<std::size_t>(j) * px + i] = out[j];
  }
  std::vector<double> d(g.geometry.cell_count());
  for (int j = 0; j < py; ++j) {
    edt_1d(&f[static_cast<std::size_t>(j) * px], out.data(), px, v, zs);
    if (j == 0 || j == py - 1) continue;
    for (int i = 1; i < px - 1; ++i)
      d[static_cast<std::size_t>(j - 1) * nx + (i - 1)] = std::sqrt(out[i]);
  }
  return d;
}

/// Least-squares plane z = a·x + b·y + c through the supported cells of the
/// window around (i, j); writes the normal, slope and RMS residual.
void fit_plane(const HeightGrid& g, int i, int j, int r, FootholdCell& c) {
  const int nx = g.geometry.nx, ny = g.geometry.ny;
  const double cell = g.geometry.cell_m;
  const double h0 = g.at(i, j);
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  double zz = 0.0;
  int n = 0;
  for (int dj = -r; dj <= r; ++dj) {
    for (int di = -r; di <= r; ++di) {
      const int a = i + di, bj = j + dj;
      if (a < 0 || bj < 0 || a >= nx || bj >= ny) continue;
      const float h = g.at(a, bj);
      if (std::isnan(h)) continue;
      const Eigen::Vector3d row(di * cell, dj * cell, 1.0);  // local coordinates: well conditioned
      const double z = h - h0;
      A += row * row.transpose();
      b += row * z;
      zz += z * z;
      ++n;
    }
  }
  c.normal_x = c.normal_y = 0.0F;
  c.normal_z = 1.0F;
  c.slope_rad = c.roughness_m = 0.0F;
  if (n < 3) return;
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(A);
  if (ldlt.info() != Eigen::Success || std::abs(A.determinant()) < 1e-18) return;
  const Eigen::Vector3d p = ldlt.solve(b);
  const Eigen::Vector3d normal = Eigen::Vector3d(-p.x(), -p.y(), 1.0).normalized();
  c.normal_x = static_cast<float>(normal.x());
  c.normal_y = static_cast<float>(normal.y());
  c.normal_z = static_cast<float>(normal.z());
  c.slope_rad = static_cast<float>(std::acos(std::clamp(normal.z(), -1.0, 1.0)));
  const double rss = std::max(0.0, zz - p.dot(b));  // Σz² − βᵀAᵀz for least squares
  c.roughness_m = static_cast<float>(std::sqrt(rss / n));
}

}  // namespace

std::string_view to_string(FootholdReason reason) { return kReasons.name(reason); }
std::span<const std::string_view> foothold_reason_names() { return kReasons.all(); }

void GridGeometry::validate(std::string_view what) const {
  if (!(cell_m > 0.0) || !std::isfinite(cell_m))
    throw Error(std::string(what) + ": cell size must be positive and finite, got " +
                std::to_string(cell_m) + " m");
  if (!origin_W.allFinite()) throw Error(std::string(what) + ": origin is not finite");
  if (nx <= 0 || ny <= 0)
    throw Error(std::string(what) + ": grid is empty (" + std::to_string(nx) + " x " +
                std::to_string(ny) + " cells)");
}

HeightGrid HeightGrid::flat(const Eigen::Vector2d& origin_W, int nx, int ny, double cell_m,
                            float z_m) {
  HeightGrid g;
  g.geometry.origin_W = origin_W;
  g.geometry.cell_m = cell_m;
  g.geometry.nx = nx;
  g.geometry.ny = ny;
  g.height_m.assign(g.geometry.cell_count(), z_m);
  return g;
}

void HeightGrid::validate(std::string_view what) const {
  geometry.validate(what);
  if (height_m.size() != geometry.cell_count())
    throw Error(std::string(what) + ": " + std::to_string(height_m.size()) + " heights for a " +
                std::to_string(geometry.nx) + " x " + std::to_string(geometry.ny) + " grid");
  for (std::size_t k = 0; k < height_m.size(); ++k)
    if (std::isinf(height_m[k]))
      throw Error(std::string(what) + ": height " + std::to_string(k) + " is infinite");
}

void FootholdOptions::validate() const {
  check_positive(foot_radius_m, "foot_radius_m");
  check_positive(max_slope_rad, "max_slope_rad");
  check_positive(max_roughness_m, "max_roughness_m");
  check_positive(edge_height_m, "edge_height_m");
  check_positive(edge_distance_cap_m, "edge_distance_cap_m");
  check_non_negative(min_edge_distance_m, "min_edge_distance_m");
  check_non_negative(sensor_noise_m, "sensor_noise_m");
  check_non_negative(max_noise_estimate_m, "max_noise_estimate_m");
  check_non_negative(height_resolution_m, "height_resolution_m");
  check_non_negative(noise_allowance_sigmas, "noise_allowance_sigmas");
  if (max_bytes == 0) throw Error("foothold options: max_bytes must be positive");
}

void check_foothold_budget(const GridGeometry& geo, const FootholdOptions& options,
                           std::string_view what) {
  // The cells, a float height grid and the distance transform's scratch.
  const double need = static_cast<double>(geo.nx) * static_cast<double>(geo.ny) *
                      (sizeof(FootholdCell) + sizeof(float) + 3 * sizeof(double));
  if (need > static_cast<double>(options.max_bytes))
    throw Error(std::string(what) + ": a " + std::to_string(geo.nx) + " x " +
                std::to_string(geo.ny) + " foothold map needs about " +
                std::to_string(static_cast<long long>(need)) + " bytes, over the limit of " +
                std::to_string(options.max_bytes) + " bytes");
  const double r = std::max(1.0, std::ceil(options.foot_radius_m / geo.cell_m - 1e-9));
  const double samples =
      static_cast<double>(geo.nx) * static_cast<double>(geo.ny) * (2.0 * r + 1.0) * (2.0 * r + 1.0);
  if (samples > kMaxFitSamples)
    throw Error(std::string(what) + ": a " + std::to_string(geo.nx) + " x " +
                std::to_string(geo.ny) + " foothold map of " + std::to_string(geo.cell_m) +
                " m cells needs about " + std::to_string(static_cast<long long>(samples)) +
                " plane-fit samples, over the limit of " +
                std::to_string(static_cast<long long>(kMaxFitSamples)) + "; use a coarser cell");
}

namespace {

/// The noise σ the limits are judged against: the sensor's floor, or the
/// median plane-fit residual of the supported cells (for pure noise the RMS
/// residual of a 3-parameter fit over n points is σ·√((n − 3)/n)), capped.
double judged_noise(const std::vector<FootholdCell>& cells, int window_radius,
                    const FootholdOptions& o) {
  if (!o.estimate_noise) return o.sensor_noise_m;
  std::vector<float> residuals;
  residuals.reserve(cells.size());
  for (const FootholdCell& c : cells)
    if (!std::isnan(c.height_m)) residuals.push_back(c.roughness_m);
  if (residuals.empty()) return o.sensor_noise_m;
  const auto mid = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), mid, residuals.end());
  const double n = (2.0 * window_radius + 1.0) * (2.0 * window_radius + 1.0);
  const double estimate = *mid / std::sqrt((n - 3.0) / n);
  return std::max(o.sensor_noise_m, std::min(estimate, o.max_noise_estimate_m));
}

/// The limits after the noise and quantisation allowances (FootholdOptions).
struct JudgedLimits {
  double roughness_m;
  double edge_height_m;
};

JudgedLimits judged_limits(const FootholdOptions& o, double noise_m) {
  const double k = o.noise_allowance_sigmas;
  const double quantisation_rms = o.height_resolution_m / std::sqrt(12.0);
  return {std::sqrt(o.max_roughness_m * o.max_roughness_m + (k * noise_m) * (k * noise_m) +
                    (k * quantisation_rms) * (k * quantisation_rms)),
          std::max(o.edge_height_m, o.height_resolution_m) + k * std::sqrt(2.0) * noise_m};
}

/// Plane fits of every supported cell over windows of radius `r` cells.
void fit_planes(const HeightGrid& heights, int r, std::vector<FootholdCell>& cells) {
  const GridGeometry& geo = heights.geometry;
  for (int j = 0; j < geo.ny; ++j) {
    for (int i = 0; i < geo.nx; ++i) {
      FootholdCell& c = cells[static_cast<std::size_t>(j) * geo.nx + i];
      c.height_m = heights.at(i, j);
      if (!std::isnan(c.height_m)) fit_plane(heights, i, j, r, c);
    }
  }
}

/// The smallest window radius, from `r_foot` up to 3 × it, whose plane fit
/// has a slope standard error of at most kSlopeError under the noise σ and
/// quantisation q: σ_eff / (cell · √Σx²), σ_eff² = σ² + q²/12, Σx² over a
/// (2r + 1)² window = (2r + 1)² r (r + 1) / 3 cells².
int fit_radius(int r_foot, double cell_m, double noise_m, double resolution_m) {
  constexpr double kSlopeError = 0.1;  // rad
  const double sigma = std::sqrt(noise_m * noise_m + resolution_m * resolution_m / 12.0);
  int r = r_foot;
  const auto slope_error = [&](int radius) {
    const double w = 2.0 * radius + 1.0;
    return sigma / (cell_m * std::sqrt(w * w * radius * (radius + 1.0) / 3.0));
  };
  while (r < 3 * r_foot && slope_error(r) > kSlopeError) ++r;
  return r;
}

FootholdReason classify(const FootholdCell& c, const FootholdOptions& o, const JudgedLimits& l) {
  if (c.slope_rad > o.max_slope_rad) return FootholdReason::kTooSteep;
  if (c.roughness_m > l.roughness_m) return FootholdReason::kTooRough;
  if (c.edge_distance_m < o.min_edge_distance_m) return FootholdReason::kNearEdge;
  return FootholdReason::kValid;
}

}  // namespace

FootholdMap FootholdMap::from_heights(const HeightGrid& heights, const FootholdOptions& options,
                                      std::string_view what) {
  options.validate();
  heights.validate(what);
  const GridGeometry& geo = heights.geometry;
  check_foothold_budget(geo, options, what);
  FootholdMap map;
  map.geometry_ = geo;
  map.options_ = options;
  map.inv_cell_ = 1.0 / geo.cell_m;
  map.nx_d_ = geo.nx;
  map.ny_d_ = geo.ny;
  map.cells_.resize(geo.cell_count());
  // The fit window follows the foot, never smaller than 3 × 3 cells; a
  // first pass at that size estimates the noise, and where noise and
  // quantisation would make the window's slope unreliable it grows.
  const int r_foot =
      std::max(1, static_cast<int>(std::ceil(options.foot_radius_m / geo.cell_m - 1e-9)));
  fit_planes(heights, r_foot, map.cells_);
  map.noise_m_ = judged_noise(map.cells_, r_foot, options);
  const int r = fit_radius(r_foot, geo.cell_m, map.noise_m_, options.height_resolution_m);
  if (r != r_foot) fit_planes(heights, r, map.cells_);
  const JudgedLimits limits = judged_limits(options, map.noise_m_);
  const std::vector<double> edge = edge_distances_cells(heights, limits.edge_height_m);
  for (std::size_t k = 0; k < map.cells_.size(); ++k) {
    FootholdCell& c = map.cells_[k];
    if (std::isnan(c.height_m)) {
      c.reason = FootholdReason::kNoSupport;
      c.edge_distance_m = 0.0F;
      continue;
    }
    // A site itself is on the edge; elsewhere the edge lies half a cell
    // before the nearest site's centre.
    const double d = edge[k] == 0.0 ? 0.0 : (edge[k] - 0.5) * geo.cell_m;
    c.edge_distance_m = static_cast<float>(std::min(d, options.edge_distance_cap_m));
    c.reason = classify(c, options, limits);
  }
  return map;
}

double FootholdMap::valid_fraction() const {
  if (cells_.empty()) return 0.0;
  const auto valid =
      std::count_if(cells_.begin(), cells_.end(), [](const FootholdCell& c) { return c.valid(); });
  return static_cast<double>(valid) / static_cast<double>(cells_.size());
}

Eigen::Vector2d FootholdMap::height_range() const {
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (const auto& c : cells_) {
    if (std::isnan(c.height_m)) continue;
    lo = std::min(lo, static_cast<double>(c.height_m));
    hi = std::max(hi, static_cast<double>(c.height_m));
  }
  if (lo > hi) return Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());
  return {lo, hi};
}

FootholdMap flat_foothold_map(const Eigen::Vector2d& min_W, const Eigen::Vector2d& max_W,
                              double cell_m, double z, const FootholdOptions& options) {
  FOOTFALL_CHECK(cell_m > 0.0 && std::isfinite(cell_m), cell_m);
  FOOTFALL_CHECK((max_W - min_W).minCoeff() > 0.0 && min_W.allFinite() && max_W.allFinite(),
                 min_W.transpose(), max_W.transpose());
  HeightGrid g;
  g.geometry.origin_W = min_W;
  g.geometry.cell_m = cell_m;
  g.geometry.nx = static_cast<int>(std::ceil((max_W.x() - min_W.x()) / cell_m - 1e-9));
  g.geometry.ny = static_cast<int>(std::ceil((max_W.y() - min_W.y()) / cell_m - 1e-9));
  g.height_m.assign(g.geometry.cell_count(), static_cast<float>(z));
  return FootholdMap::from_heights(g, options, "flat foothold map");
}

}  // namespace footfall
