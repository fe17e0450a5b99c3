#pragma once
// Navigation training and the scorer comparison on generated terrain.

#include <cstdint>
#include <string>
#include <vector>

#include "footfall/learning/weights_io.hpp"
#include "footfall/planners/footstep_planner.hpp"

namespace footfall::cli {

/// A file under data/: in $FOOTFALL_DATA_DIR, else the installed
/// share/footfall beside the tool, else the source tree's data/.
std::string data_file(const std::string& relative);
/// data/weights/navigation.json, found as data_file finds it.
std::string default_weights_path();

struct NavigationOptions {
  int trajectories_per_terrain{40};
  int step_cap{300};
  double progress_per_m{kNavigationProgressReward};
  double step_cost{0.0};
  double gamma{0.95};
  /// −5, not the report's −100: at −100 (and −10, −20) the fall term swamps
  /// the value and the learned scorer dawdles (docs/benchmarks.md).
  double fall_reward{-5.0};
  double alpha{0.005};
  std::uint64_t seed{1};
};

/// TD(0) over every generated kind, difficulty 0 then 0.3 then 0.6 (a
/// curriculum), each with a random straight start–goal pair; one value
/// carried through. terrain39 features, nav144 grid, the side check on.
WeightsFile train_navigation(const NavigationOptions& options, bool quiet);

struct CompareOptions {
  std::string weights_path;
  std::vector<double> difficulties{0.3, 0.6, 1.0};
  int pairs{10};
  int max_steps{600};
  int lookahead_steps{planners::kDefaultLookaheadSteps};
  std::uint64_t seed{1};
  int threads{2};
};

/// Plans every (kind, difficulty, pair) with the learned, hand-tuned, zero
/// and random scorers and prints success rates and median steps.
int compare_scorers(const CompareOptions& options, bool quiet, const std::string& json_path);

}  // namespace footfall::cli
