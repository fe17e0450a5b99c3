// Height functions of the nine curriculum kinds.

#include "kind_heights.hpp"

#include <Eigen/Core>
#include <cmath>
#include <memory>
#include <vector>

namespace footfall::terrain::detail {

namespace {

/// Smooth value noise in [−1, 1]: random values on a lattice of pitch
/// `pitch`, blended with a smoothstep.
class ValueNoise {
 public:
  ValueNoise(Rng& rng, double extent_x, double extent_y, double pitch)
      : pitch_(pitch),
        nx_(static_cast<int>(std::ceil(extent_x / pitch)) + 2),
        ny_(static_cast<int>(std::ceil(extent_y / pitch)) + 2),
        v_(static_cast<std::size_t>(nx_) * ny_) {
    for (double& v : v_) v = 2.0 * rng.uniform01() - 1.0;
  }
  double operator()(double x, double y) const {
    const double u = x / pitch_, w = y / pitch_;
    const int i = std::clamp(static_cast<int>(std::floor(u)), 0, nx_ - 2);
    const int j = std::clamp(static_cast<int>(std::floor(w)), 0, ny_ - 2);
    const double fx = smooth(u - i), fy = smooth(w - j);
    const auto at = [&](int a, int b) { return v_[static_cast<std::size_t>(b) * nx_ + a]; };
    const double lo = at(i, j) + fx * (at(i + 1, j) - at(i, j));
    const double hi = at(i, j + 1) + fx * (at(i + 1, j + 1) - at(i, j + 1));
    return lo + fy * (hi - lo);
  }

 private:
  static double smooth(double t) {
    t = std::clamp(t, 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
  }
  double pitch_;
  int nx_, ny_;
  std::vector<double> v_;
};

}  // namespace

HeightFunction slope_heights(const KindParameters& p, const FeatureSpan& f) {
  // Up for 40 % of the feature, a plateau, down for the last 40 %.
  return [p, f](double x, double) {
    const double s = f.into(x), feature = f.length_m(), t = std::tan(p.slope_rad);
    const double ramp = 0.4 * feature, top = t * ramp;
    return s < ramp ? t * s : (s < feature - ramp ? top : top - t * (s - feature + ramp));
  };
}

HeightFunction rough_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng) {
  auto coarse = std::make_shared<ValueNoise>(rng, f.length_x_m, f.width_m, 0.16 * f.scale);
  auto fine = std::make_shared<ValueNoise>(rng, f.length_x_m, f.width_m, 0.08 * f.scale);
  return [p, f, coarse, fine](double x, double y) {
    if (!f.inside(x)) return 0.0;
    // Blend in over the first 20 cm so the start pad stays flat.
    const double ramp_in = std::min(1.0, f.into(x) / (0.2 * f.scale));
    return ramp_in * 0.5 * p.noise_m * (0.7 * (*coarse)(x, y) + 0.3 * (*fine)(x, y));
  };
}

HeightFunction stairs_heights(const KindParameters& p, const FeatureSpan& f, double sign) {
  return [p, f, sign](double x, double) {
    const int n = f.inside(x)   ? static_cast<int>(std::floor(f.into(x) / p.tread_m)) + 1
                  : x >= f.x1_m ? static_cast<int>(std::floor(f.length_m() / p.tread_m)) + 1
                                : 0;
    return sign * n * p.step_height_m;
  };
}

HeightFunction pyramid_heights(const KindParameters& p, const FeatureSpan& f) {
  const double cx = 0.5 * (f.x0_m + f.x1_m);
  const double half = 0.5 * std::min(f.length_m(), f.width_m);
  const int max_steps =
      std::max(1, static_cast<int>(std::floor((half - 0.3 * f.scale) / p.tread_m)));
  return [p, cx, half, max_steps](double x, double y) {
    const double ring = half - std::max(std::abs(x - cx), std::abs(y));
    if (ring <= 0.0) return 0.0;
    return std::min(max_steps, static_cast<int>(std::floor(ring / p.tread_m)) + 1) *
           p.step_height_m;
  };
}

HeightFunction stepping_stone_heights(const KindParameters& p, const FeatureSpan& f,
                                      double difficulty, Rng& rng) {
  const double pitch = p.stone_m + p.gap_m;
  const int nx = static_cast<int>(std::ceil(f.length_m() / pitch)) + 1;
  const int ny = static_cast<int>(std::ceil(f.width_m / pitch)) + 1;
  auto dz = std::make_shared<std::vector<double>>();
  for (int k = 0; k < nx * ny; ++k)
    dz->push_back(0.01 * f.scale * difficulty * (2.0 * rng.uniform01() - 1.0));
  return [p, f, pitch, nx, ny, dz](double x, double y) {
    if (!f.inside(x)) return 0.0;
    const double u = f.into(x) / pitch, v = (y + 0.5 * f.width_m) / pitch;
    const int a = static_cast<int>(std::floor(u)), b = static_cast<int>(std::floor(v));
    const bool on_stone = (u - a) * pitch < p.stone_m && (v - b) * pitch < p.stone_m;
    return on_stone
               ? (*dz)[static_cast<std::size_t>(std::min(b, ny - 1)) * nx + std::min(a, nx - 1)]
               : kNoSupport;
  };
}

HeightFunction gap_heights(const KindParameters& p, const FeatureSpan& f) {
  // A gap at the start of every 0.5 m platform of the feature.
  return [p, f](double x, double) {
    const double platform = 0.5 * f.scale;
    return f.inside(x) && std::fmod(f.into(x), platform) < p.gap_m ? kNoSupport : 0.0;
  };
}

HeightFunction block_heights(const KindParameters& p, const FeatureSpan& f, Rng& rng) {
  struct Block {
    Eigen::Vector4d box;  // x0, y0, x1, y1
    double height_m;
  };
  auto blocks = std::make_shared<std::vector<Block>>();
  const double feature = f.length_m();
  const int count = static_cast<int>(std::lround(2.5 * feature * f.width_m / (f.scale * f.scale)));
  for (int k = 0; k < count; ++k) {
    const double sx = f.scale * (0.15 + 0.25 * rng.uniform01());
    const double sy = f.scale * (0.15 + 0.25 * rng.uniform01());
    const double cx = f.x0_m + rng.uniform01() * feature;
    const double cy = (rng.uniform01() - 0.5) * f.width_m;
    const Eigen::Vector4d box(cx - 0.5 * sx, cy - 0.5 * sy, std::min(cx + 0.5 * sx, f.x1_m),
                              cy + 0.5 * sy);
    blocks->push_back({box, p.step_height_m * (0.5 + 0.5 * rng.uniform01())});
  }
  return [blocks](double x, double y) {
    double h = 0.0;
    for (const Block& b : *blocks)
      if (x >= b.box[0] && x < b.box[2] && y >= b.box[1] && y < b.box[3])
        h = std::max(h, b.height_m);
    return h;
  };
}

}  // namespace footfall::terrain::detail
