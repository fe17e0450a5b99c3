#pragma once
/// @file
/// Learned weights as versioned JSON: the value function with its feature set
/// and scales, the robot, the action grid, the COM rule and the training
/// settings that produced it.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/learning/reward.hpp"
#include "footfall/learning/scorer.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/learning/value_function.hpp"
#include "footfall/model/action_grid.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/stability/com_rule.hpp"

namespace footfall {

/// Everything a weights file holds.
struct WeightsFile {
  ValueFunction value;  ///< the learned weights, with their feature set and scaling
  RobotModel robot{};   ///< the robot the value was trained for
  ActionGrid grid{};    ///< the action grid trained on
  ComRule com_rule{ComRule::kIncentre};  ///< the COM rule trained with
  TrainOptions training{};               ///< the options of the run (its γ and target also score)
  std::int64_t transitions{0};           ///< TD updates the run made
  bool diverged{false};  ///< the run stopped on a non-finite weight (see TrainResult::diverged)
  /// The reward the value was learned with ("reward" in the file; files
  /// without it were written before it was recorded and get the defaults).
  RewardOptions reward{};
};

/// The weights' learned scorer: their γ and target, and their training's
/// fall reward as the value floor. Holds a reference: `w` must outlive it.
LearnedScorer learned_scorer(const WeightsFile& w);

/// The format's name and version, written into every file.
inline constexpr std::string_view kWeightsFormat = "footfall.weights";
/// The version of kWeightsFormat written; reading refuses any other.
inline constexpr int kWeightsVersion = 1;

/// Serialises to JSON text (doubles round-trip exactly).
std::string weights_to_json(const WeightsFile& w);
/// Parses JSON text; `source` names the input in errors.
/// @throws Error naming the source and the problem: not JSON, another
/// format or version, an unknown feature set, a dimension that does not match
/// the feature set, a missing key, a value that is not a finite number.
[[nodiscard]] WeightsFile weights_from_json(const std::string& text, const std::string& source);

/// Writes atomically (temporary file, then rename). @throws Error on I/O failure.
void save_weights(const std::string& path, const WeightsFile& w);
/// @throws Error naming the file when it is missing, unreadable or invalid.
[[nodiscard]] WeightsFile load_weights(const std::string& path);

/// The terrain a run trained on: the file as given, its content hash and how
/// it was sampled into footholds.
struct RunTerrain {
  std::string file;         ///< the terrain file's path, as given on the command line
  std::string hash;         ///< of the file's bytes ("fnv1a64:<16 hex digits>")
  double cell_m{0.0};       ///< the foothold grid's cell (SampleOptions::cell_m) [m]
  double clearance_m{0.0};  ///< SampleOptions::ceiling_clearance_m [m]
  /// SampleOptions::max_surface_z_m when one was given [m]; none: no limit.
  std::optional<double> max_surface_z_m;
};

/// What decides a training run's result besides the weights file's own
/// robot, grid, COM rule, training options and reward: its preset, its
/// ground (flat when `terrain` is empty) and the ends of its straight path.
/// A resume must give the same.
struct RunInputs {
  std::string preset{"footfall"};     ///< the `footfall train --preset` the run was started with
  std::optional<RunTerrain> terrain;  ///< the terrain trained on; none: flat ground
  Eigen::Vector2d start_W{Eigen::Vector2d::Zero()};  ///< [m]
  Eigen::Vector2d goal_W{Eigen::Vector2d::Zero()};   ///< [m]
};

/// A training run stopped between episodes: the weights file so far plus
/// what a resume needs (episodes done, their steps, the generator state) and
/// the inputs it must be given again (`run`, "checkpoint.run" in the file).
/// Its `weights` block is a complete weights file (format footfall.weights),
/// so a checkpoint also loads with load_weights.
struct Checkpoint {
  WeightsFile weights;                       ///< the weights so far, and the run's settings
  int episodes_done{0};                      ///< episodes finished; a resume runs the rest
  std::vector<int> episode_steps;            ///< stable steps of each finished episode
  std::array<std::uint64_t, 4> rng_state{};  ///< the exploration RNG's state (Rng::state())
  RunInputs run{};  ///< what the resume must be given again, checked against it
};
/// Written atomically: an interrupted write leaves the previous checkpoint.
void save_checkpoint(const std::string& path, const Checkpoint& c);
/// @throws Error naming the file and the problem.
[[nodiscard]] Checkpoint load_checkpoint(const std::string& path);

}  // namespace footfall
