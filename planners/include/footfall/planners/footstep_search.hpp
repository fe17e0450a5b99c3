#pragma once
/// @file
/// A best-first footstep search over the StepModel's transitions: weighted A*
/// with an anytime schedule in the manner of ARA*, on a lattice of quantised
/// stances, and a receding-horizon driver that searches window by window
/// along the reference path.
///
/// Edge cost. Every stable step costs `step_cost` plus a penalty from the
/// scorer's ranking of the step among its stable siblings (the other stable
/// steps from the same state): `rank_penalty · (siblings scoring strictly
/// higher) / (stable siblings)`, in [0, rank_penalty). Only the order of the
/// scores enters, so every scorer maps the same way whatever its scale: the
/// hand-tuned cost, the immediate reward (ZeroScorer), the learned
/// r + γ·V̂(s') (a discounted return in reward units, not a cost-to-go in
/// steps: it can neither be summed along a path nor bound one, so it ranks
/// and nothing more) and RandomScorer (every step ties: rank 0, the search
/// then minimises the number of steps; the seed orders the ties).
///
/// Heuristic, in steps times `step_cost`, the larger of two counts:
/// - feet: a goal state has its COM within the tolerance t of the goal and
///   each foot within the leg length L (horizontally) of its hip, itself
///   within max|hip_B| of the COM, so every foot lies within
///   R = t + L + max|hip_B| of the goal; a step moves one foot by at most r,
///   the action grid's longest offset. So at least
///   Σ_feet max(0, |foot − goal| − R) / r steps remain: a proven lower bound.
/// - COM: max(0, |COM − goal| − t) / (body_advance_scale · r): the COM's
///   own distance at an assumed COM advance per step. This part is an
///   estimate, not a proof: a single step can move the COM across the support
///   diagonal (from one triangle's incentre to the next), up to 1.3 r in the
///   tests' walks over gaps and stones (one test keeps that figure true), but
///   over a gait cycle it advances far less: in A* plans of 40 m on flat
///   ground and of 0.18 m risers, 0.24–0.25 r per step on average, 0.51–0.59 r
///   at the 95th percentile (medium and large robots). Near the goal, where
///   every foot is within R, this part is what guides the search. The default
///   scale 0.5 assumes about twice the mean advance, so it rarely overestimates
///   the steps left; at scale 1 the large robot's windows spent their whole
///   budget on flat ground (5.3 s for 40 m, against 0.27 s at 0.5).
/// The feet part drops by at most one step's cost per step; the COM part can
/// drop by up to 1.3 / 0.5 = 2.6 on a single step at the default scale, so a
/// pass at weight w is not bounded by w times the lattice optimum near the
/// goal (it is with the feet part alone); the schedule's weight is a knob,
/// not a guarantee.

#include <Eigen/Core>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/learning/scorer.hpp"
#include "footfall/learning/state.hpp"
#include "footfall/learning/step_model.hpp"

namespace footfall::planners {

/// Largest max_expansions SearchOptions accepts (memory is reserved against it).
inline constexpr int kMaxSearchExpansions = 1'000'000;
/// Largest max_open SearchOptions accepts.
inline constexpr int kMaxSearchOpen = 20'000'000;

/// Settings of one search. An aggregate: set the fields you need.
struct SearchOptions {
  double initial_weight{5.0};        ///< heuristic weight of the first pass, ≥ 1
  double final_weight{1.0};          ///< the schedule stops here, in [1, initial_weight]
  double weight_decrement{1.0};      ///< weight drop between passes, > 0
  int max_expansions{20'000};        ///< nodes expanded over all passes
  double max_time_s{1.0};            ///< wall time over all passes
  int max_open{200'000};             ///< cap on the open list (plus ARA*'s INCONS list)
  double lattice_cell_m{0.04};       ///< feet are quantised on this grid for duplicate detection
  double yaw_bin_rad{0.0872664626};  ///< body yaw bin of the lattice key (5°)
  double step_cost{1.0};             ///< constant cost of every step, > 0
  double rank_penalty{2.0};          ///< cost of the scorer's worst-ranked sibling, ≥ 0
  /// The COM's advance per step that the heuristic assumes, as a multiple
  /// of the longest foot move, in (0, 4] (see the file comment).
  double body_advance_scale{0.5};
  StepPass step_pass{StepPass::kScreen};  ///< how candidates are stepped (and the plan reported)

  /// @throws Error naming the field that is out of range.
  void validate() const;
};

/// How a search ended.
enum class SearchStatus : std::uint8_t {
  kSuccess,          ///< "success": a plan reaches the goal
  kNoPath,           ///< "no_path": the open list ran empty before the goal
  kBudgetExhausted,  ///< "budget_exhausted": expansions or time ran out first
  kOpenListFull,     ///< "open_list_full": the open list reached max_open
};
/// The status's name, as accepted by search_status_from_string ("no_path").
std::string_view to_string(SearchStatus status);
/// @throws Error for an unknown name.
SearchStatus search_status_from_string(std::string_view name);

/// Which budget stopped a search (kNone when none did).
enum class SearchBudget : std::uint8_t {
  kNone,           ///< "none"
  kMaxExpansions,  ///< "max_expansions"
  kMaxTime,        ///< "max_time_s"
  kMaxOpen,        ///< "max_open"
};
/// The budget's name: the SearchOptions field it stands for ("max_time_s"), or "none".
std::string_view to_string(SearchBudget budget);
/// @throws Error for an unknown name.
SearchBudget search_budget_from_string(std::string_view name);

/// The outcome. On success the plan ends at the goal; otherwise it ends at
/// the expanded state nearest the goal (the best partial plan).
struct SearchResult {
  SearchStatus status{SearchStatus::kNoPath};  ///< how the search ended
  SearchBudget budget{SearchBudget::kNone};    ///< set even on success when the schedule was cut
  /// For people: the steps and weight reached, or which budget ran out and where.
  std::string message;
  std::vector<Transition> transitions;  ///< the steps in order; transitions[k].next is after step k
  std::vector<int> actions;             ///< the action of each step
  std::vector<double> step_costs;       ///< the search's cost of each step
  double distance_to_goal_m{0.0};       ///< from the plan's last COM to the goal (x, y)
  double start_distance_m{0.0};         ///< from the start COM to the goal
  double cost{0.0};                     ///< of the returned plan (the best solution when found)
  double first_cost{0.0};               ///< of the first solution (0 without one)
  double final_weight{0.0};             ///< weight of the last completed pass (0: none completed)
  int passes{0};                        ///< completed passes of the weight schedule
  int expansions{0};                    ///< nodes expanded, over all passes (and windows)
  int generated{0};                     ///< stable successors evaluated
  int windows{1};                       ///< searches run (the receding driver runs several)
  int retries{0};       ///< windows searched again after one made no progress (receding driver)
  double seconds{0.0};  ///< wall time spent searching [s]

  /// expansions / seconds; 0 when no time was measured [1/s].
  double expansions_per_second() const { return seconds > 0.0 ? expansions / seconds : 0.0; }
  /// The state the plan ends in (`start` when it has no step).
  const State& end(const State& start) const {
    return transitions.empty() ? start : transitions.back().next;
  }
};

/// Searches from `start` until the COM is within `goal_tolerance_m` of `goal`
/// (x, y in the world frame). Weighted A* with weight initial_weight; while
/// a solution exists and budget remains, the weight drops by
/// weight_decrement down to final_weight and the search goes on as ARA*
/// does, reusing its g-values: OPEN keeps its nodes, states improved after
/// their expansion in the pass (INCONS) join it, and f is recomputed.
/// Successors are the stable transitions over all actions (falls and masked
/// actions are dropped). Duplicates meet on a lattice: the four feet on a
/// `lattice_cell_m` grid around the start COM, the next leg, the body yaw
/// bin and whether the state is at the goal; the best g per key is kept. The open list pops the
/// least f, then the greater g, then the earlier node; successors are generated in an action order
/// shuffled by `seed`, so one seed gives one plan, bit for bit (unless max_time_s cuts the search).
/// Never throws for planning outcomes: they are statuses.
/// @throws Error when the options, goal or tolerance are invalid.
SearchResult search_footsteps(const StepModel& model, const State& start,
                              const Eigen::Vector2d& goal, double goal_tolerance_m,
                              const Scorer& scorer, std::uint64_t seed,
                              const SearchOptions& options = {});

/// Budget scales of a receding window: 1×, 2× and 4× its expansions and open list.
inline constexpr int kRecedingBudgetScales = 3;

/// Settings of the receding-horizon driver.
struct RecedingOptions {
  double horizon_m{3.0};  ///< each window's sub-goal lies this far ahead along the path
  double commit_m{2.5};   ///< steps are kept until the COM has advanced this far, ≤ horizon_m
  double subgoal_tolerance_m{0.1};  ///< tolerance at a sub-goal (the last window uses the goal's)
  /// Windows searched before the driver stops (budget_exhausted), > 0.
  int max_windows{10'000};
  /// Windows searched again after a window made no progress, until the plan
  /// gets farther along the path than before: first from the same stance
  /// with 2× and 4× the window's budgets, then from the start of the window
  /// before (backtracking), ≥ 0.
  int max_retries{8};
  /// Over all windows: a safety net, like every time budget here (a search
  /// it cuts is not reproducible); the plan's own max_time_s also caps it.
  double max_time_s{60.0};
  /// Each window's search: one pass at weight 5 (only its first part is
  /// kept, so refining it would buy little). Its expansion budget is the one
  /// that binds, so the same seed gives the same plan on a loaded machine; its
  /// 10 s of wall time only stop a runaway.
  SearchOptions window{.initial_weight = 5.0,
                       .final_weight = 5.0,
                       .max_expansions = 4'000,
                       .max_time_s = 10.0,
                       .max_open = 100'000};

  /// @throws Error naming the field that is out of range.
  void validate() const;
};

/// Walks `model.path()` window by window: the sub-goal is the path point
/// horizon_m ahead of the COM's arclength (the goal itself once it is within
/// the horizon), the window's plan is kept up to the first step whose COM has
/// advanced commit_m along the path (all of it in the last window), and the
/// search starts again from there. A window that fails keeps the same first
/// part of its best partial plan, less its last gait cycle (four steps); the
/// partial plan ends at the expanded stance nearest the sub-goal that has a
/// stable successor. Work grows linearly with the path length.
/// A window that advances less than 1 cm along the path is searched again
/// (up to max_retries times until the plan gets farther than before): from the same stance with 2×
/// then 4× the window's expansion and open-list budgets, then from the start of the window before
/// it with 2× (its kept steps dropped). The result concatenates the kept
/// steps; expansions, generated nodes and windows (failed ones included) add
/// up. It ends with the last window's status when no retry is left (kNoPath
/// if that window succeeded), or with kBudgetExhausted when max_time_s
/// (budget kMaxTime) or max_windows (budget kNone) runs out.
/// @throws Error when the options, goal or tolerance are invalid.
SearchResult search_receding(const StepModel& model, const State& start,
                             const Eigen::Vector2d& goal, double goal_tolerance_m,
                             const Scorer& scorer, std::uint64_t seed,
                             const RecedingOptions& options = {});

}  // namespace footfall::planners
