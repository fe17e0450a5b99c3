#pragma once
/// @file
/// The coarse body path from OMPL that the footstep level follows: it defines
/// the direction error. OMPL stays in body_path.cpp.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/planners/traversability.hpp"

namespace footfall::planners {

/// The OMPL planner behind the body path (docs/planning.md compares them).
enum class BodyPathPlanner : std::uint8_t {
  kRrtConnect,  ///< "rrt_connect": stops at the first path (the default)
  kRrtStar,     ///< "rrt_star": optimizes path length for optimize_time_s
  kBitStar,     ///< "bit_star": optimizes path length for optimize_time_s
  kPrmStar,     ///< "prm_star": optimizes path length for optimize_time_s
};
std::string_view to_string(BodyPathPlanner planner);
/// @throws Error for an unknown name.
BodyPathPlanner body_path_planner_from_string(std::string_view name);

/// How the body path is found. (FootstepPlanner plans it over the grid it
/// derives from the body feasibility map, TraversabilityGrid::from_feasibility.)
struct BodyPathOptions {
  BodyPathPlanner planner{BodyPathPlanner::kRrtConnect};
  /// Termination-condition checks (about one per planner iteration): the
  /// deterministic budget.
  int max_iterations{20000};
  double max_time_s{1.0};  ///< wall-clock budget; hitting it is reported
  /// An optimizing planner runs this long (at most max_time_s) and keeps its
  /// shortest path; RRT-Connect stops at its first [s].
  double optimize_time_s{0.05};
  double goal_clearance_m{0.0};
};

/// The outcome of a body-path query.
struct BodyPath {
  bool found{false};
  std::string message;
  std::vector<Eigen::Vector2d> points;  ///< start … goal, simplified
  double seconds{0.0};
  int iterations{0};
};

/// OMPL over a traversability grid in R² (the heading comes from the path's
/// tangent). The default planner, RRT-Connect, runs with a seeded state
/// sampler and linear nearest neighbours, so the same seed gives the same
/// path in any thread, then a deterministic shortcut pass (BIT* and PRM* are
/// not reproducible: docs/planning.md). Const and reentrant.
class BodyPathPrior {
 public:
  explicit BodyPathPrior(BodyPathOptions options = {});
  [[nodiscard]] BodyPath plan(const TraversabilityGrid& grid, const Eigen::Vector2d& start,
                              const Eigen::Vector2d& goal, std::uint64_t seed) const;
  const BodyPathOptions& options() const { return options_; }

 private:
  BodyPathOptions options_;
};

}  // namespace footfall::planners
