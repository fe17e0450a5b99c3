#pragma once
/// @file
/// Goal-directed footstep planning: a coarse body path from OMPL over a
/// traversability grid, then the greedy step loop following it with a scorer.
/// Public headers expose Eigen and footfall types only; OMPL stays in the .cpp.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/io/image.hpp"
#include "footfall/learning/scorer.hpp"
#include "footfall/learning/step_model.hpp"
#include "footfall/model/foothold_map.hpp"

namespace footfall::planners {

/// Where the body can go: a coarse grid over the foothold map.
struct TraversabilityOptions {
  double cell_m{0.1};              ///< coarse cell
  double footprint_radius_m{0.0};  ///< disc checked around a body position; 0 = from the robot
  double min_valid_fraction{0.4};  ///< of the footholds inside the disc
  double slope_weight{2.0};        ///< cost per radian of mean slope
  double roughness_weight{100.0};  ///< cost per metre of mean roughness
  /// Largest spread of foothold heights under the body, as a multiple of the
  /// robot's max_step_height_m: a wall or a deep step is not traversable.
  double max_height_spread_steps{2.0};
};

/// A coarse grid of body positions: traversable or not, and a cost ≥ 1.
class TraversabilityGrid {
 public:
  TraversabilityGrid() = default;
  static TraversabilityGrid from_footholds(const FootholdMap& map, const RobotModel& robot,
                                           const TraversabilityOptions& options = {});
  bool traversable(const Eigen::Vector2d& p_W) const;
  double cost(const Eigen::Vector2d& p_W) const;  ///< +∞ where not traversable
  const GridGeometry& geometry() const { return geometry_; }
  double valid_fraction(const Eigen::Vector2d& p_W) const;

 private:
  std::optional<std::size_t> index_of(const Eigen::Vector2d& p_W) const;  ///< none off the grid

  GridGeometry geometry_{};
  std::vector<float> fraction_, cost_;
};

/// How the body path is found.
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

struct BodyPathOptions {
  TraversabilityOptions traversability{};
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
/// tangent): RRT-Connect with a seeded state sampler and linear nearest
/// neighbours, so the same seed gives the same path in any thread, then a
/// deterministic shortcut pass. Const and reentrant.
class BodyPathPrior {
 public:
  explicit BodyPathPrior(BodyPathOptions options = {});
  BodyPath plan(const TraversabilityGrid& grid, const Eigen::Vector2d& start,
                const Eigen::Vector2d& goal, std::uint64_t seed) const;
  const BodyPathOptions& options() const { return options_; }

 private:
  BodyPathOptions options_;
};

enum class PlanStatus : std::uint8_t {
  kSuccess,          ///< "success": the COM is within the goal tolerance
  kFell,             ///< "fell": the chosen step's margin went below zero
  kStuck,            ///< "stuck": no reachable foothold
  kNoBodyPath,       ///< "no_body_path": OMPL found no body path
  kInvalidRequest,   ///< "invalid_request": the request is malformed
  kBudgetExhausted,  ///< "budget_exhausted": the step or time budget ran out
};
std::string_view to_string(PlanStatus status);
/// @throws Error for an unknown name.
PlanStatus plan_status_from_string(std::string_view name);

/// Why a plan did not succeed: finer than the status (kStuck has two causes,
/// kBudgetExhausted two budgets).
enum class FailureCause : std::uint8_t {
  kNone,                 ///< "none": success
  kInvalidRequest,       ///< "invalid_request": malformed (NaN, off the map, bad budgets)
  kGoalBlocked,          ///< "goal_blocked": the body cannot stand at the goal
  kStartBlocked,         ///< "start_blocked": a start foot has no valid foothold
  kNoBodyPath,           ///< "no_body_path"
  kUnstableStart,        ///< "unstable_start": the start stance has a negative margin
  kNoReachableFoothold,  ///< "no_reachable_foothold": every action of the leg is masked
  kMarginBelowZero,      ///< "margin_below_zero": the best step falls
  kNoProgress,           ///< "no_progress": stuck, moving but not along the body path
  kStepBudget,           ///< "step_budget": the step budget ran out
  kTimeBudget,           ///< "time_budget": the time budget ran out
};
std::string_view to_string(FailureCause cause);
/// @throws Error for an unknown name.
FailureCause failure_cause_from_string(std::string_view name);

/// A foot placement in the world frame `map` (REP-103).
struct Footstep {
  Leg leg{Leg::kLF};
  Eigen::Vector3d position_W{Eigen::Vector3d::Zero()};
  Eigen::Vector3d normal_W{Eigen::Vector3d::UnitZ()};
  int step_index{0};
};

/// PlanRequest::lookahead_steps by default, and its largest value (each level
/// may try every action).
inline constexpr int kDefaultLookaheadSteps = 2;
inline constexpr int kMaxLookaheadSteps = 4;

struct PlanRequest {
  std::shared_ptr<const FootholdMap> map{};
  Eigen::Vector3d start{Eigen::Vector3d::Zero()};  ///< x, y [m], yaw [rad]
  Eigen::Vector2d goal{Eigen::Vector2d::Zero()};   ///< x, y [m]
  double goal_tolerance_m{0.15};
  std::shared_ptr<const Scorer> scorer{};  ///< null: the hand-tuned scorer
  RobotModel robot{};
  ComRule com_rule{ComRule::kIncentre};
  std::string grid{"nav144"};  ///< action grid preset (its cell is the robot's)
  /// The step reward the scorers see; planning rewards progress.
  RewardOptions reward{.progress_per_m = kNavigationProgressReward};
  int max_steps{2000};
  double max_time_s{10.0};
  /// Stop as kStuck (kNoProgress) when the body has not moved 1 cm further
  /// along the body path in this many steps; 0 = never.
  int max_steps_without_progress{300};
  /// Dead-end check: the chosen step must be stable and leave a chain of
  /// `lookahead_steps` more stable steps (tried with the cheap screening
  /// pass); otherwise the scorer's next best is taken. A greedy scorer looks
  /// one step ahead and walks into stances it cannot leave, most often at the
  /// end of a turn. 0 = off: the scorer alone decides (a fall it picks ends
  /// the plan). At most kMaxLookaheadSteps.
  int lookahead_steps{kDefaultLookaheadSteps};
  std::uint64_t seed{1};
  BodyPathOptions body_path{};
};

struct PlanTimings {
  double traversability_s{0.0};
  double body_path_s{0.0};
  double footsteps_s{0.0};
  double total_s{0.0};
};

struct PlanResult {
  PlanStatus status{PlanStatus::kInvalidRequest};
  FailureCause cause{FailureCause::kInvalidRequest};
  std::string message;
  std::vector<Footstep> footsteps;         ///< in order; the first four are the start stance
  std::vector<Eigen::Vector3d> com_track;  ///< COM after the start and after each step
  std::vector<double> margins;             ///< per COM position [m]
  std::vector<double> scores;              ///< per step (the scorer's value)
  std::vector<Eigen::Vector2d> body_path;  ///< the reference path followed
  std::vector<std::array<Eigen::Vector2d, 3>> support_triangles;  ///< per COM position
  int steps{0};
  /// Steps where the scorer's choice fell or led into a dead end and the
  /// lookahead took another (see PlanRequest::lookahead_steps).
  int dead_ends_avoided{0};
  double distance_to_goal_m{0.0};
  double path_length_m{0.0};
  PlanTimings timings{};
};

/// Plans footsteps from a start pose to a goal. Const and reentrant: many
/// threads may plan on one shared FootholdMap. Never throws for a bad
/// request; it returns kInvalidRequest with a message.
class FootstepPlanner {
 public:
  PlanResult plan(const PlanRequest& request) const;
};

/// Plan I/O: versioned JSON ("footfall.plan" v1) whose top level holds
/// `status` and `message`. Written atomically. @throws Error naming the path.
void save_plan(const std::string& path, const PlanResult& plan, const PlanRequest& request);
std::string plan_to_json(const PlanResult& plan, const PlanRequest& request);

/// A top view of a plan over its terrain: height colour, the body path
/// (white), footsteps per leg (LF red, RF blue, LH orange, RH cyan), the COM
/// track (black) and every tenth support triangle.
io::Image draw_plan(const FootholdMap& map, const PlanResult& plan, int target_pixels = 900);

}  // namespace footfall::planners
