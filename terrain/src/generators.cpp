#include "footfall/terrain/generators.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <numbers>
#include <string>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/name_table.hpp"
#include "kind_heights.hpp"

namespace footfall::terrain {

namespace {

constexpr NameTable<TerrainKind, 15> kKinds{
    "terrain kind",
    {"flat", "slope", "rough", "stairs_up", "stairs_down", "stepping_stones", "gaps", "blocks",
     "pyramid", "risers", "platforms", "cinder_blocks", "corridor", "wall", "wide_gap"}};
constexpr std::size_t kCurriculumKinds = 9;

constexpr double kEndPad_m = 0.5;
/// 200 MB of heights: a fine voxel over a large map would exhaust memory.
constexpr double kMaxCells = 5e7;

double effective_end_pad_m(const GeneratorOptions& o) {
  return o.end_pad_m > 0.0 ? o.end_pad_m : kEndPad_m * o.scale;
}

bool applies_to(TerrainKind kind, std::initializer_list<TerrainKind> kinds) {
  return std::find(kinds.begin(), kinds.end(), kind) != kinds.end();
}

/// An override in metres: 0 (unset) or within [0, hi); only for the kinds that read it.
void check_override(const GeneratorOptions& o, double v, const char* field, double hi,
                    std::initializer_list<TerrainKind> kinds) {
  if (!(v >= 0.0 && v < hi))
    throw Error(std::string("terrain generator: ") + field + " must lie in [0, " +
                std::to_string(hi) + "), got " + std::to_string(v));
  if (v > 0.0 && !applies_to(o.kind, kinds))
    throw Error(std::string("terrain generator: ") + field + " does not apply to kind '" +
                std::string(to_string(o.kind)) + "'");
}

detail::HeightFunction height_function(const GeneratorOptions& o, const KindParameters& p,
                                       const detail::FeatureSpan& f, Rng& rng) {
  using namespace detail;
  switch (o.kind) {
    case TerrainKind::kFlat:
      return [](double, double) { return 0.0; };
    case TerrainKind::kSlope:
      return slope_heights(p, f);
    case TerrainKind::kRough:
      return rough_heights(p, f, rng);
    case TerrainKind::kStairsUp:
      return stairs_heights(p, f, 1.0);
    case TerrainKind::kStairsDown:
      return stairs_heights(p, f, -1.0);
    case TerrainKind::kSteppingStones:
      return stepping_stone_heights(p, f, o.difficulty, rng);
    case TerrainKind::kGaps:
      return gap_heights(p, f);
    case TerrainKind::kBlocks:
      return block_heights(p, f, rng);
    case TerrainKind::kPyramid:
      return pyramid_heights(p, f);
    case TerrainKind::kRisers:
      return riser_heights(p, f);
    case TerrainKind::kPlatforms:
      return platform_heights(p, f, rng);
    case TerrainKind::kCinderBlocks:
      return cinder_block_heights(p, f, rng);
    case TerrainKind::kCorridor:
      return corridor_heights(p, f);
    case TerrainKind::kWall:
      return wall_heights(p, f);
    case TerrainKind::kWideGap:
      return wide_gap_heights(p, f);
  }
  throw Error("terrain generator: unknown kind");
}

}  // namespace

std::string_view to_string(TerrainKind kind) { return kKinds.name(kind); }
TerrainKind terrain_kind_from_string(std::string_view name) { return kKinds.parse(name); }
std::span<const std::string_view> terrain_kind_names() { return kKinds.all(); }
std::span<const std::string_view> curriculum_kind_names() {
  return kKinds.all().first(kCurriculumKinds);
}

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
  if (!(end_pad_m >= 0.0) || !std::isfinite(end_pad_m))
    throw Error("terrain generator: end_pad_m must be finite and not negative, got " +
                std::to_string(end_pad_m));
  const double feature = length_m - start_pad_m - effective_end_pad_m(*this);
  if (!(start_pad_m >= 0.0) || !(feature > 0.0))
    throw Error("terrain generator: start_pad_m " + std::to_string(start_pad_m) +
                " leaves no room for the feature on a " + std::to_string(length_m) + " m terrain");
  const double cells = (length_m / cell_m) * (width_m / cell_m);
  if (length_m / cell_m > 1e5 || width_m / cell_m > 1e5 || cells > kMaxCells) {
    char text[300];
    std::snprintf(text, sizeof text,
                  "terrain generator: length_m x width_m / cell_m²: a %g m x %g m terrain of %g m "
                  "cells has %.4g cells, over the limit of %.0f cells (and 100000 along a side)",
                  length_m, width_m, cell_m, cells, kMaxCells);
    throw Error(text);
  }
  using K = TerrainKind;
  check_override(*this, step_height_m, "step_height_m", 1.0,
                 {K::kRisers, K::kPlatforms, K::kCinderBlocks, K::kWall});
  check_override(*this, gap_m, "gap_m", feature, {K::kPlatforms, K::kWideGap});
  check_override(*this, corridor_width_m, "corridor_width_m", width_m, {K::kCorridor});
}

KindParameters kind_parameters(TerrainKind kind, double difficulty, double scale) {
  KindParameters parameters;
  switch (kind) {
    case TerrainKind::kFlat:
      break;
    case TerrainKind::kSlope:
      parameters.slope_rad = std::atan(0.35 * difficulty);
      break;
    case TerrainKind::kRough:
      parameters.noise_m = scale * (0.01 + 0.05 * difficulty);
      break;
    case TerrainKind::kStairsUp:
    case TerrainKind::kStairsDown:
    case TerrainKind::kPyramid:
      parameters.step_height_m = scale * (0.02 + 0.055 * difficulty);
      parameters.tread_m = scale * 0.30;
      break;
    case TerrainKind::kSteppingStones:
      parameters.stone_m = scale * (0.30 - 0.15 * difficulty);
      parameters.gap_m = scale * (0.02 + 0.10 * difficulty);
      break;
    case TerrainKind::kGaps:
      parameters.gap_m = scale * (0.02 + 0.10 * difficulty);
      break;
    case TerrainKind::kBlocks:
      parameters.step_height_m = scale * (0.01 + 0.05 * difficulty);
      break;
    case TerrainKind::kRisers:
      parameters.step_height_m = scale * (0.04 + 0.04 * difficulty);
      parameters.tread_m = scale * (0.6 - 0.2 * difficulty);
      break;
    case TerrainKind::kPlatforms:
      parameters.platform_m = scale * (0.8 - 0.2 * difficulty);
      parameters.gap_m = scale * (0.04 + 0.12 * difficulty);
      parameters.step_height_m = scale * 0.08 * difficulty;
      break;
    case TerrainKind::kCinderBlocks:
      parameters.block_m = scale * 0.4;
      parameters.step_height_m = scale * 0.15;
      parameters.tilt_rad = difficulty * 15.0 * std::numbers::pi / 180.0;
      parameters.layers = 1 + static_cast<int>(std::lround(2.0 * difficulty));
      break;
    case TerrainKind::kCorridor:
      parameters.corridor_m = scale * (0.5 - 0.24 * difficulty);
      break;
    case TerrainKind::kWall:
      parameters.step_height_m = scale * 0.16;
      break;
    case TerrainKind::kWideGap:
      parameters.gap_m = scale * 0.48;
      break;
  }
  return parameters;
}

KindParameters kind_parameters(const GeneratorOptions& o) {
  KindParameters p = kind_parameters(o.kind, o.difficulty, o.scale);
  if (o.step_height_m > 0.0) p.step_height_m = o.step_height_m;
  if (o.gap_m > 0.0) p.gap_m = o.gap_m;
  if (o.corridor_width_m > 0.0) p.corridor_m = o.corridor_width_m;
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
  Rng rng(mix_seed(o.seed, static_cast<std::uint64_t>(o.kind) + 1));
  const detail::FeatureSpan span{.x0_m = o.start_pad_m,
                                 .x1_m = o.length_m - effective_end_pad_m(o),
                                 .length_x_m = o.length_m,
                                 .width_m = o.width_m,
                                 .scale = o.scale};
  const detail::HeightFunction height = height_function(o, kind_parameters(o), span, rng);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d c = g.geometry.centre_W(i, j);
      g.at(i, j) = static_cast<float>(height(c.x(), c.y()));
    }
  return g;
}

}  // namespace footfall::terrain
