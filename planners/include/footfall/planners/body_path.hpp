#pragma once
/// @file
/// The coarse body path from OMPL that the footstep level follows: it defines
/// the direction error. OMPL stays in body_path.cpp.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/planners/body_feasibility.hpp"
#include "footfall/planners/traversability.hpp"

namespace footfall::planners {

/// The OMPL planner behind the body path (docs/planning.md compares them).
enum class BodyPathPlanner : std::uint8_t {
  kRrtConnect,  ///< "rrt_connect": stops at the first path (the default)
  kRrtStar,     ///< "rrt_star": optimizes path length for optimize_time_s
  kBitStar,     ///< "bit_star": optimizes path length for optimize_time_s
  kPrmStar,  ///< "prm_star": optimizes path length for optimize_time_s (R² only: refused in SE(2))
};
/// The planner's name, as in the enumerators' comments and plan files.
std::string_view to_string(BodyPathPlanner planner);
/// @throws Error for an unknown name.
BodyPathPlanner body_path_planner_from_string(std::string_view name);

/// How the body path is found. FootstepPlanner plans it in SE(2) over the
/// body feasibility map (docs/body-feasibility.md, "The body path").
struct BodyPathOptions {
  /// Which OMPL planner; RRT-Connect, as it stops at its first path and is
  /// reproducible (see BodyPathPrior).
  BodyPathPlanner planner{BodyPathPlanner::kRrtConnect};
  /// Termination-condition checks (about one per planner iteration): the
  /// deterministic budget.
  int max_iterations{20000};
  double max_time_s{1.0};  ///< wall-clock budget; hitting it is reported
  /// An optimizing planner runs this long (at most max_time_s) and keeps its
  /// shortest path; RRT-Connect stops at its first [s].
  double optimize_time_s{0.05};
  double goal_clearance_m{0.0};  ///< not read by the planners: kept for source compatibility [m]
  /// SE(2) objective: a path costs its length plus cost_weight × the integral
  /// of (feasibility cost − 1) along it, so 0 is the shortest standable path.
  double cost_weight{1.0};
  /// Largest radius of the body path's turns [m]: the path starts along the
  /// start heading and turns at this radius, or half or a quarter of it where
  /// the goal is too near or the ground too narrow. 0 = 2.5 × the robot's
  /// body length (FootstepPlanner fills it in).
  double turning_radius_m{0.0};

  /// @throws Error naming the field that is out of range.
  void validate() const;
};

/// The outcome of a body-path query.
struct BodyPath {
  bool found{false};                    ///< a path from start to goal was found
  std::string message;                  ///< how it was found (planner, iterations) or why not
  std::vector<Eigen::Vector2d> points;  ///< start … goal, simplified
  /// The SE(2) path (x, y [m], yaw [rad]) behind `points`, where planned in
  /// SE(2); `points` are its positions with straight runs merged.
  std::vector<Eigen::Vector3d> poses;
  double cost{0.0};     ///< objective of the SE(2) path (length + weighted cost) [m]
  double seconds{0.0};  ///< wall-clock time of the query [s]
  int iterations{0};    ///< OMPL termination checks spent; 0 for a direct turn
};

/// The body path from OMPL. The default planner, RRT-Connect, runs with a
/// seeded state sampler and linear nearest neighbours, so the same seed gives
/// the same path in any thread, then a deterministic shortcut pass (BIT* and
/// PRM* are not reproducible: docs/planning.md). Const and reentrant.
class BodyPathPrior {
 public:
  /// @throws Error naming the option that is out of range.
  explicit BodyPathPrior(BodyPathOptions options = {});
  /// In SE(2) over `map`: every pose on the path is standable at the path's
  /// heading (the body walks forward, turning at options().turning_radius_m
  /// or a half or a quarter of it), from `start_W` (x, y, yaw) to `goal_W` at
  /// any standable yaw, minimising the objective. First the direct turns
  /// (one per radius and goal yaw), then OMPL.
  /// @throws Error when options().turning_radius_m is not positive.
  [[nodiscard]] BodyPath plan(const BodyFeasibilityMap& map, const Eigen::Vector3d& start_W,
                              const Eigen::Vector2d& goal_W, std::uint64_t seed) const;
  /// In R² over a traversability grid (the heading comes from the path's
  /// tangent), for callers holding only a grid.
  [[nodiscard]] BodyPath plan(const TraversabilityGrid& grid, const Eigen::Vector2d& start,
                              const Eigen::Vector2d& goal, std::uint64_t seed) const;
  /// The validated options the prior was built with.
  const BodyPathOptions& options() const { return options_; }

 private:
  BodyPathOptions options_;
};

}  // namespace footfall::planners
