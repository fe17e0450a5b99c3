#pragma once
/// @file
/// One planning call's input (PlanRequest) and output (PlanResult), as
/// Ruckig's input and output structs.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/learning/reward.hpp"
#include "footfall/learning/scorer.hpp"
#include "footfall/model/foothold_map.hpp"
#include "footfall/model/leg.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/planners/body_feasibility.hpp"
#include "footfall/planners/body_path.hpp"
#include "footfall/planners/footstep_search.hpp"
#include "footfall/planners/plan_status.hpp"
#include "footfall/stability/com_rule.hpp"

namespace footfall::planners {

/// A foot placement in the world frame `map` (REP-103).
struct Footstep {
  Leg leg{Leg::kLF};                                    ///< the foot placed
  Eigen::Vector3d position_W{Eigen::Vector3d::Zero()};  ///< the foot's contact point [m]
  Eigen::Vector3d normal_W{Eigen::Vector3d::UnitZ()};   ///< the ground's unit normal there
  int step_index{0};  ///< the step that placed it: 0 for the start stance, then 1, 2, …
};

/// PlanRequest::lookahead_steps by default, and its largest value (each level
/// may try every action).
inline constexpr int kDefaultLookaheadSteps = 2;
/// The largest PlanRequest::lookahead_steps: the check's cost grows with
/// the action count to this power.
inline constexpr int kMaxLookaheadSteps = 4;

/// How the footsteps are chosen along the body path.
enum class FootstepSearchKind : std::uint8_t {
  kGreedy,     ///< "greedy": the scorer's best step each time (the report; lookahead 0)
  kLookahead,  ///< "lookahead": greedy with the dead-end check (lookahead_steps)
  kAstar,      ///< "astar": anytime weighted A* in receding windows (search_receding)
};

/// The search a PlanRequest uses unless told otherwise. The A* search reaches
/// more goals on the default and hard suites, but not yet on U-turns, where
/// its windows along the turning arc make no progress (docs/footstep-search.md).
inline constexpr FootstepSearchKind kDefaultFootstepSearch = FootstepSearchKind::kLookahead;

/// The search's name, as in the enumerators' comments and plan files.
std::string_view to_string(FootstepSearchKind kind);
/// @throws Error for an unknown name.
FootstepSearchKind footstep_search_from_string(std::string_view name);
/// Every search name, in enum order, for help texts.
std::span<const std::string_view> footstep_search_names();

/// The planner's feasibility options: outer regions, so that a refusal is sure.
inline BodyFeasibilityOptions outer_feasibility_options() {
  BodyFeasibilityOptions o;
  o.outer_regions = true;
  return o;
}

/// What FootstepPlanner::plan() is asked: the map, the start and goal, and
/// the robot, scorer, search and budgets. The defaults plan for the small
/// robot with the hand-tuned scorer; only map, start and goal must be set.
struct PlanRequest {
  /// The footholds to plan on; shared, so many requests (and threads) can
  /// plan on one map. Null is an invalid request.
  std::shared_ptr<const FootholdMap> map{};
  Eigen::Vector3d start{Eigen::Vector3d::Zero()};  ///< x, y [m], yaw [rad]
  Eigen::Vector2d goal{Eigen::Vector2d::Zero()};   ///< x, y [m]
  /// The plan succeeds when the body's x–y is this near the goal [m]; > 0.
  double goal_tolerance_m{0.15};
  /// Null: `hand-simple`, the hand-tuned cost without terrain terms.
  std::shared_ptr<const Scorer> scorer{};
  RobotModel robot{};  ///< the legs and body; the default is the "small" preset
  /// Where the COM goes in each support triangle; the incentre, the
  /// report's rule, keeps it furthest from every edge.
  ComRule com_rule{ComRule::kIncentre};
  std::string grid{"nav144"};  ///< action grid preset (its cell is the robot's)
  /// The step reward the scorers see; planning rewards progress.
  RewardOptions reward{.progress_per_m = kNavigationProgressReward};
  /// Step budget, > 0: a plan that has not arrived after this many steps
  /// ends as kBudgetExhausted (kStepBudget).
  int max_steps{2000};
  /// Wall-clock budget for the whole plan [s], > 0; hitting it ends as
  /// kBudgetExhausted (kTimeBudget).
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
  /// How footsteps are chosen; lookahead_steps applies to kLookahead only.
  FootstepSearchKind search{kDefaultFootstepSearch};
  /// The kAstar search's windows and budgets (its time is also bounded by max_time_s).
  RecedingOptions astar{};
  /// Seeds the body path's sampler and the step loop's random draws (see
  /// FootstepPlanner::plan() on reproducibility).
  std::uint64_t seed{1};
  BodyPathOptions body_path{};  ///< the OMPL body path's planner and budgets
  /// Where the body can stand: built once per request over the start–goal
  /// region; refuses unreachable goals before any foothold is ranked.
  BodyFeasibilityOptions feasibility{outer_feasibility_options()};
  /// A start whose feet cannot stand where asked is moved to the nearest
  /// pose within this distance and 20° of its yaw where they can (least
  /// change first: |shift| / radius + |turn| / 20°); < 0 = a quarter of the
  /// body length, 0 = never moved [m].
  double start_replace_radius_m{-1.0};
};

/// Where a plan's time went [s]: traversability, body path and search.
struct PlanTimings {
  double traversability_s{0.0};  ///< the body feasibility map and the connectivity check
  double body_path_s{0.0};       ///< the body path: SE(2), then the R² retry where that found none
  /// The footstep search (PlanRequest::search: a step loop or A*), start stance included.
  double footsteps_s{0.0};
  double total_s{0.0};  ///< the whole plan() call
};

/// What FootstepPlanner::plan() returns: how it ended, the footsteps and
/// COM track walked so far (also when it did not arrive), and its timings.
struct PlanResult {
  PlanStatus status{PlanStatus::kInvalidRequest};     ///< how the plan ended; ok() for kSuccess
  FailureCause cause{FailureCause::kInvalidRequest};  ///< why, finer than status; kNone on success
  std::string message;  ///< a readable account of the end ("reached the goal", the refusal)
  std::vector<Footstep> footsteps;         ///< in order; the first four are the start stance
  std::vector<Eigen::Vector3d> com_track;  ///< COM after the start and after each step
  std::vector<double> margins;             ///< per COM position [m]
  std::vector<double> scores;              ///< per step (the scorer's value)
  std::vector<Eigen::Vector2d> body_path;  ///< the reference path followed
  std::vector<std::array<Eigen::Vector2d, 3>> support_triangles;  ///< per COM position
  int steps{0};  ///< steps walked after the start stance
  /// Steps where the scorer's choice fell or led into a dead end and the
  /// lookahead took another (see PlanRequest::lookahead_steps).
  int dead_ends_avoided{0};
  double distance_to_goal_m{0.0};  ///< the body's x–y from the goal at the end [m]
  double path_length_m{0.0};       ///< length of the body path followed [m]
  /// The search's work (kAstar; 0 for the step loops): nodes expanded and
  /// stable successors evaluated.
  int expansions{0};
  int generated{0};  ///< stable successors evaluated by kAstar (see expansions)
  /// The start the walk began from (x, y [m], yaw [rad]): the request's, or
  /// the nearby pose it was moved to (see start_replace_radius_m).
  Eigen::Vector3d start{Eigen::Vector3d::Zero()};
  bool start_replaced{false};  ///< `start` differs from the request's
  /// The body path is a straight line because OMPL found none over the
  /// feasibility grid, although the connectivity check joined start and goal.
  bool body_path_fallback{false};
  PlanTimings timings{};  ///< where the time went

  /// True when the plan reached the goal.
  [[nodiscard]] bool ok() const { return status == PlanStatus::kSuccess; }
};

}  // namespace footfall::planners
