#pragma once
/// @file
/// Seeded terrain generators, selected by name. A difficulty in [0, 1] scales
/// each kind from easy to hard, as legged_gym's terrain curriculum does (Rudin
/// et al., "Learning to Walk in Minutes Using Massively Parallel Deep RL",
/// CoRL 2021): slope, step height, noise amplitude, gap width and stone size
/// all move linearly with it. Sizes suit the `small` robot; `scale` multiplies
/// every length for a bigger one.
///
/// Every terrain runs along +x: a flat start pad, then the feature, then a
/// flat end pad. The robot starts on the pad facing +x.
///
/// The hard kinds (risers onwards) take exact sizes in metres from the
/// options (`step_height_m`, `gap_m`, `corridor_width_m`), so that a suite can
/// set them from a robot's limits; `wall` and `wide_gap` are meant to be
/// infeasible (see docs/terrain.md).

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string_view>

#include "footfall/model/foothold_map.hpp"

namespace footfall::terrain {

/// The generated terrains; each name is what to_string() and
/// terrain_kind_from_string() use (suites, the CLI's `--kind`).
enum class TerrainKind : std::uint8_t {
  kFlat,            ///< "flat"
  kSlope,           ///< "slope": a ramp up, a plateau, a ramp down
  kRough,           ///< "rough": smooth value noise
  kStairsUp,        ///< "stairs_up"
  kStairsDown,      ///< "stairs_down"
  kSteppingStones,  ///< "stepping_stones": square stones over a void
  kGaps,            ///< "gaps": crosswise gaps with no support
  kBlocks,          ///< "blocks": random rectangular blocks on flat ground
  kPyramid,         ///< "pyramid": concentric steps up to a top, then down
  kRisers,          ///< "risers": long treads up, then down, with an exact rise
  kPlatforms,       ///< "platforms": flat platforms between gaps, with height changes
  kCinderBlocks,    ///< "cinder_blocks": tilted blocks stacked in layers
  kCorridor,        ///< "corridor": flat ground between 1 m walls
  kWall,            ///< "wall": one riser across the whole width
  kWideGap,         ///< "wide_gap": one gap across the whole width
};
/// The kind's name, as in the enumerators' comments ("stairs_up").
[[nodiscard]] std::string_view to_string(TerrainKind kind);
/// @throws Error naming the unknown kind and the known ones.
[[nodiscard]] TerrainKind terrain_kind_from_string(std::string_view name);
/// Every kind's name.
[[nodiscard]] std::span<const std::string_view> terrain_kind_names();
/// The nine curriculum kinds (flat … pyramid): what a suite's `"kinds": "all"`,
/// navigation training and the terrain walks cover. The hard kinds are named.
[[nodiscard]] std::span<const std::string_view> curriculum_kind_names();

/// What to generate.
struct GeneratorOptions {
  TerrainKind kind{TerrainKind::kFlat};  ///< what feature to lay out after the start pad
  double difficulty{0.3};                ///< 0 = easiest, 1 = hardest
  std::uint64_t seed{
      1};  ///< the random kinds' draw; mixed with the kind, so kinds differ at one seed
  double length_m{6.0};     ///< along x
  double width_m{2.0};      ///< along y, centred on y = 0
  double cell_m{0.02};      ///< grid cell and octree resolution
  double start_pad_m{0.8};  ///< flat ground before the feature starts
  double scale{1.0};        ///< multiplies every feature length and height
  double end_pad_m{0.0};    ///< flat ground after the feature; 0: 0.5 m × scale
  /// Overrides, in metres, not scaled; 0 takes the value from difficulty and scale.
  double step_height_m{0.0};     ///< risers, wall: rise; platforms: height change;
                                 ///< cinder_blocks: layer height
  double gap_m{0.0};             ///< platforms, wide_gap: gap width along x
  double corridor_width_m{0.0};  ///< corridor: free width between the walls

  /// @throws Error naming the field that is out of range.
  void validate() const;
};

/// The kind's parameters at a difficulty, in metres and radians (for docs and tests).
struct KindParameters {
  double slope_rad{0.0};      ///< slope: ramp angle
  double step_height_m{0.0};  ///< stairs, pyramid, blocks: rise
  double tread_m{0.0};        ///< stairs, pyramid: tread depth
  double noise_m{0.0};        ///< rough: peak-to-peak noise amplitude
  double gap_m{0.0};          ///< gaps, stepping stones: gap width
  double stone_m{0.0};        ///< stepping stones: stone side
  double platform_m{0.0};     ///< platforms: platform length along x
  double block_m{0.0};        ///< cinder blocks: block side
  double tilt_rad{0.0};       ///< cinder blocks: largest tilt of a block
  int layers{0};              ///< cinder blocks: most layers stacked
  double corridor_m{0.0};     ///< corridor: free width
};
/// The kind's parameters at `difficulty` (0 … 1), every length multiplied
/// by `scale`; those the kind does not use stay 0.
[[nodiscard]] KindParameters kind_parameters(TerrainKind kind, double difficulty,
                                             double scale = 1.0);
/// The same with the options' overrides (step_height_m, gap_m, corridor_width_m) applied.
[[nodiscard]] KindParameters kind_parameters(const GeneratorOptions& options);

/// Height of the corridor's walls [m], whatever the scale: above any preset's step.
inline constexpr double kCorridorWallHeight_m = 1.0;

/// The terrain's heights (NaN where there is no support); origin (0, −width/2).
/// @throws Error for invalid options.
[[nodiscard]] HeightGrid generate_heights(const GeneratorOptions& options);

}  // namespace footfall::terrain
