// FootstepPlanner::plan with the receding-horizon A* search.
#include <algorithm>
#include <cstdio>
#include <string>

#include "dead_end_check.hpp"
#include "plan_steps.hpp"

namespace footfall::planners {

namespace {

/// The search's outcome as the planner's status and cause.
void record_outcome(const SearchResult& found, PlanResult& r) {
  switch (found.status) {
    case SearchStatus::kSuccess:
      fail(r, PlanStatus::kSuccess, FailureCause::kNone, "reached the goal");
      return;
    case SearchStatus::kNoPath:
      fail(r, PlanStatus::kStuck, FailureCause::kNoReachableFoothold,
           "the footstep search found no way on: " + found.message);
      return;
    case SearchStatus::kBudgetExhausted:
    case SearchStatus::kOpenListFull:
      fail(r, PlanStatus::kBudgetExhausted,
           found.budget == SearchBudget::kMaxTime ? FailureCause::kTimeBudget
                                                  : FailureCause::kStepBudget,
           found.message);
      return;
  }
}

}  // namespace

void walk_astar(const PlanRequest& q, const StepModel& model, const Scorer& scorer, const State& s,
                Clock::time_point t0, PlanResult& r) {
  RecedingOptions options = q.astar;
  options.max_time_s = std::max(0.0, std::min(options.max_time_s, q.max_time_s - since(t0)));
  SearchResult found;
  if (options.max_time_s > 0.0) {
    found = search_receding(model, s, q.goal, q.goal_tolerance_m, scorer, q.seed, options);
  } else {
    found.status = SearchStatus::kBudgetExhausted;
    found.budget = SearchBudget::kMaxTime;
    found.message = "the time budget ran out";
  }
  record_outcome(found, r);
  if (found.status != SearchStatus::kSuccess) {
    // Name the place: where the plan ends and what the next leg finds there.
    const State& end = found.end(s);
    Transition scratch;
    char at[64];
    std::snprintf(at, sizeof at, "; it ends at (%.2f, %.2f)", end.stance.body.p_WB.x(),
                  end.stance.body.p_WB.y());
    r.message += at + std::string(", where ") + std::string(to_string(end.stance.next_leg)) +
                 " has " + mask_summary(model, end, scratch);
  }
  const std::size_t kept =
      std::min(found.transitions.size(), static_cast<std::size_t>(q.max_steps));
  const State* prev = &s;
  for (std::size_t k = 0; k < kept; ++k) {
    const Transition& t = found.transitions[k];
    ++r.steps;
    r.scores.push_back(scorer.score(*prev, t));
    record_footstep(*q.map, t.next, prev->stance.next_leg, r.steps, r);
    record_state(t.next, r);
    prev = &t.next;
  }
  if (kept < found.transitions.size())
    fail(r, PlanStatus::kBudgetExhausted, FailureCause::kStepBudget, "the step budget ran out");
  r.expansions = found.expansions;
  r.generated = found.generated;
  r.distance_to_goal_m = (prev->stance.body.p_WB.head<2>() - q.goal).norm();
}

}  // namespace footfall::planners
