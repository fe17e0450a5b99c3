#pragma once
/// @file
/// How a plan ended: a status, as OMPL's PlannerStatus, and a finer cause.

#include <cstdint>
#include <span>
#include <string_view>

namespace footfall::planners {

/// How a plan ended, coarsely; FailureCause says why.
enum class PlanStatus : std::uint8_t {
  kSuccess,          ///< "success": the COM is within the goal tolerance
  kFell,             ///< "fell": the chosen step's margin went below zero
  kStuck,            ///< "stuck": no reachable foothold
  kNoBodyPath,       ///< "no_body_path": OMPL found no body path
  kInvalidRequest,   ///< "invalid_request": the request is malformed
  kBudgetExhausted,  ///< "budget_exhausted": the step or time budget ran out
};
/// The status's name, as in plan files ("no_body_path").
std::string_view to_string(PlanStatus status);
/// @throws Error for an unknown name.
PlanStatus plan_status_from_string(std::string_view name);
/// Every status name, in enum order.
std::span<const std::string_view> plan_status_names();
/// The number of PlanStatus values, for per-status tables.
inline constexpr int kPlanStatusCount = 6;

/// Why a plan did not succeed: finer than the status (kStuck has two causes,
/// kBudgetExhausted two budgets).
enum class FailureCause : std::uint8_t {
  kNone,                 ///< "none": success
  kInvalidRequest,       ///< "invalid_request": malformed (NaN, off the map, bad budgets)
  kGoalBlocked,          ///< "goal_blocked": no standable body pose within the goal tolerance
  kStartBlocked,         ///< "start_blocked": the body cannot stand at or near the start
  kNoBodyPath,           ///< "no_body_path"
  kUnstableStart,        ///< "unstable_start": the start stance has a negative margin
  kNoReachableFoothold,  ///< "no_reachable_foothold": every action of the leg is masked
  kMarginBelowZero,      ///< "margin_below_zero": the best step falls
  kNoProgress,           ///< "no_progress": stuck, moving but not along the body path
  kStepBudget,           ///< "step_budget": the step budget ran out
  kTimeBudget,           ///< "time_budget": the time budget ran out
  /// "goal_unreachable": start and goal are standable but no chain of body
  /// poses joins them (a wall, a gap); refused before any foothold is ranked
  kGoalUnreachable,
};
/// The cause's name, as in plan files ("goal_unreachable").
std::string_view to_string(FailureCause cause);
/// @throws Error for an unknown name.
FailureCause failure_cause_from_string(std::string_view name);
/// Every cause name, in enum order.
std::span<const std::string_view> failure_cause_names();
/// The number of FailureCause values, for per-cause tables.
inline constexpr int kFailureCauseCount = 12;

}  // namespace footfall::planners
