#include "footfall/terrain/generators.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/name_table.hpp"

namespace footfall::terrain {

namespace {

constexpr NameTable<TerrainKind, 9> kKinds{"terrain kind",
                                           {"flat", "slope", "rough", "stairs_up", "stairs_down",
                                            "stepping_stones", "gaps", "blocks", "pyramid"}};

constexpr double kEndPad_m = 0.5;
constexpr float kNoSupport = std::numeric_limits<float>::quiet_NaN();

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

std::string_view to_string(TerrainKind kind) { return kKinds.name(kind); }
TerrainKind terrain_kind_from_string(std::string_view name) { return kKinds.parse(name); }
std::span<const std::string_view> terrain_kind_names() { return kKinds.all(); }

void GeneratorOptions::validate() const {
  const auto positive = [](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw Error(std::string("terrain generator: ") + field +
                  " must be positive and finite, got " + std::to_string(v));
  };
  if (!(difficulty >= 0.0 && difficulty <= 1.0))
    throw Error("terrain generator: difficulty must lie in [0, 1], got " +
                std::to_string(difficulty));
  positive(length_m, "length_m");
  positive(width_m, "width_m");
  positive(cell_m, "cell_m");
  positive(scale, "scale");
  if (!(start_pad_m >= 0.0) || start_pad_m + kEndPad_m * scale >= length_m)
    throw Error("terrain generator: start_pad_m " + std::to_string(start_pad_m) +
                " leaves no room for the feature on a " + std::to_string(length_m) + " m terrain");
  if (length_m / cell_m > 1e5 || width_m / cell_m > 1e5)
    throw Error("terrain generator: more than 100000 cells along a side");
}

KindParameters kind_parameters(TerrainKind kind, double d, double scale) {
  KindParameters p;
  switch (kind) {
    case TerrainKind::kFlat:
      break;
    case TerrainKind::kSlope:
      p.slope_rad = std::atan(0.35 * d);
      break;
    case TerrainKind::kRough:
      p.noise_m = scale * (0.01 + 0.05 * d);
      break;
    case TerrainKind::kStairsUp:
    case TerrainKind::kStairsDown:
    case TerrainKind::kPyramid:
      p.step_height_m = scale * (0.02 + 0.055 * d);
      p.tread_m = scale * 0.30;
      break;
    case TerrainKind::kSteppingStones:
      p.stone_m = scale * (0.30 - 0.15 * d);
      p.gap_m = scale * (0.02 + 0.10 * d);
      break;
    case TerrainKind::kGaps:
      p.gap_m = scale * (0.02 + 0.10 * d);
      break;
    case TerrainKind::kBlocks:
      p.step_height_m = scale * (0.01 + 0.05 * d);
      break;
  }
  return p;
}

HeightGrid generate_heights(const GeneratorOptions& o) {
  o.validate();
  HeightGrid g;
  g.geometry.cell_m = o.cell_m;
  g.geometry.origin_W = {0.0, -0.5 * o.width_m};
  g.geometry.nx = static_cast<int>(std::lround(o.length_m / o.cell_m));
  g.geometry.ny = static_cast<int>(std::lround(o.width_m / o.cell_m));
  g.geometry.validate("terrain generator");
  g.height_m.assign(g.geometry.cell_count(), 0.0F);
  const KindParameters p = kind_parameters(o.kind, o.difficulty, o.scale);
  Rng rng(mix_seed(o.seed, static_cast<std::uint64_t>(o.kind) + 1));
  const double x0 = o.start_pad_m;                     // the feature starts here
  const double x1 = o.length_m - kEndPad_m * o.scale;  // and ends here
  const double feature = x1 - x0;

  // Per-kind state drawn once, before the cell loop.
  std::vector<Eigen::Vector4d> blocks;  // x0, y0, x1, y1
  std::vector<double> block_heights;
  if (o.kind == TerrainKind::kBlocks) {
    const int count =
        static_cast<int>(std::lround(2.5 * feature * o.width_m / (o.scale * o.scale)));
    for (int k = 0; k < count; ++k) {
      const double sx = o.scale * (0.15 + 0.25 * rng.uniform01());
      const double sy = o.scale * (0.15 + 0.25 * rng.uniform01());
      const double cx = x0 + rng.uniform01() * feature;
      const double cy = (rng.uniform01() - 0.5) * o.width_m;
      blocks.emplace_back(cx - 0.5 * sx, cy - 0.5 * sy, std::min(cx + 0.5 * sx, x1), cy + 0.5 * sy);
      block_heights.push_back(p.step_height_m * (0.5 + 0.5 * rng.uniform01()));
    }
  }
  std::vector<double> stone_dz;
  const double pitch = p.stone_m + p.gap_m;
  int stones_x = 0, stones_y = 0;
  if (o.kind == TerrainKind::kSteppingStones) {
    stones_x = static_cast<int>(std::ceil(feature / pitch)) + 1;
    stones_y = static_cast<int>(std::ceil(o.width_m / pitch)) + 1;
    for (int k = 0; k < stones_x * stones_y; ++k)
      stone_dz.push_back(0.01 * o.scale * o.difficulty * (2.0 * rng.uniform01() - 1.0));
  }
  const ValueNoise coarse(rng, o.length_m, o.width_m, 0.16 * o.scale);
  const ValueNoise fine(rng, o.length_m, o.width_m, 0.08 * o.scale);

  const double cx_pyr = 0.5 * (x0 + x1);
  const double half_pyr = 0.5 * std::min(feature, o.width_m);
  for (int j = 0; j < g.geometry.ny; ++j) {
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d c = g.geometry.centre_W(i, j);
      const double x = c.x(), y = c.y();
      const double s = std::clamp(x - x0, 0.0, feature);  // distance into the feature
      const bool inside = x >= x0 && x < x1;
      double h = 0.0;
      switch (o.kind) {
        case TerrainKind::kFlat:
          break;
        case TerrainKind::kSlope: {
          // Up for 40 % of the feature, a plateau, down for the last 40 %.
          const double ramp = 0.4 * feature, top = std::tan(p.slope_rad) * ramp;
          h = s < ramp
                  ? std::tan(p.slope_rad) * s
                  : (s < feature - ramp ? top : top - std::tan(p.slope_rad) * (s - feature + ramp));
          break;
        }
        case TerrainKind::kRough:
          if (inside) {
            // Blend in over the first 20 cm so the start pad stays flat.
            const double ramp_in = std::min(1.0, s / (0.2 * o.scale));
            h = ramp_in * 0.5 * p.noise_m * (0.7 * coarse(x, y) + 0.3 * fine(x, y));
          }
          break;
        case TerrainKind::kStairsUp:
        case TerrainKind::kStairsDown: {
          const int n = inside
                            ? static_cast<int>(std::floor(s / p.tread_m)) + 1
                            : (x >= x1 ? static_cast<int>(std::floor(feature / p.tread_m)) + 1 : 0);
          h = (o.kind == TerrainKind::kStairsUp ? 1.0 : -1.0) * n * p.step_height_m;
          break;
        }
        case TerrainKind::kPyramid: {
          const double ring = half_pyr - std::max(std::abs(x - cx_pyr), std::abs(y));
          if (ring > 0.0) {
            const int max_steps =
                std::max(1, static_cast<int>(std::floor((half_pyr - 0.3 * o.scale) / p.tread_m)));
            h = std::min(max_steps, static_cast<int>(std::floor(ring / p.tread_m)) + 1) *
                p.step_height_m;
          }
          break;
        }
        case TerrainKind::kSteppingStones:
          if (inside) {
            const double u = s / pitch, v = (y + 0.5 * o.width_m) / pitch;
            const int a = static_cast<int>(std::floor(u)), b = static_cast<int>(std::floor(v));
            const bool on_stone = (u - a) * pitch < p.stone_m && (v - b) * pitch < p.stone_m;
            h = on_stone ? stone_dz[static_cast<std::size_t>(std::min(b, stones_y - 1)) * stones_x +
                                    std::min(a, stones_x - 1)]
                         : kNoSupport;
          }
          break;
        case TerrainKind::kGaps: {
          // A gap at the start of every 0.5 m platform of the feature.
          const double platform = 0.5 * o.scale;
          if (inside && std::fmod(s, platform) < p.gap_m) h = kNoSupport;
          break;
        }
        case TerrainKind::kBlocks:
          for (std::size_t k = 0; k < blocks.size(); ++k) {
            const Eigen::Vector4d& b = blocks[k];
            if (x >= b[0] && x < b[2] && y >= b[1] && y < b[3]) h = std::max(h, block_heights[k]);
          }
          break;
      }
      g.at(i, j) = static_cast<float>(h);
    }
  }
  return g;
}

}  // namespace footfall::terrain
