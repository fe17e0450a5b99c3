// The step loops of FootstepPlanner::plan: greedy (the report) and greedy
// with the dead-end check.
#include "dead_end_check.hpp"
#include "plan_steps.hpp"

namespace footfall::planners {

namespace {

/// Why the loop must stop before choosing a step, or false to go on.
bool stop_before_step(const PlanRequest& q, const State& s, int best_step, Clock::time_point t0,
                      PlanResult& r) {
  if ((s.stance.body.p_WB.head<2>() - q.goal).norm() <= q.goal_tolerance_m) {
    fail(r, PlanStatus::kSuccess, FailureCause::kNone, "reached the goal");
    return true;
  }
  if (r.steps >= q.max_steps) return true;  // the step budget (already the result's default)
  if (since(t0) > q.max_time_s) {
    fail(r, PlanStatus::kBudgetExhausted, FailureCause::kTimeBudget, "the time budget ran out");
    return true;
  }
  if (q.max_steps_without_progress > 0 && r.steps - best_step >= q.max_steps_without_progress) {
    fail(r, PlanStatus::kStuck, FailureCause::kNoProgress,
         "no progress along the body path in " + std::to_string(q.max_steps_without_progress) +
             " steps (step " + std::to_string(r.steps) + ")");
    return true;
  }
  return false;
}

}  // namespace

void walk_step_loop(const PlanRequest& q, const StepModel& model, const Scorer& scorer,
                    int lookahead, State s, Clock::time_point t0, PlanResult& r) {
  Rng rng(q.seed);
  Transition chosen, scratch;
  DeadEndSearch dead_end;
  dead_end.work.resize(static_cast<std::size_t>(lookahead));
  fail(r, PlanStatus::kBudgetExhausted, FailureCause::kStepBudget, "the step budget ran out");
  // Progress is the arclength along the body path: a U-turn moves away from
  // the goal while it follows its arc.
  double best_progress = s.path.arclength_m;
  int best_step = 0;
  while (!stop_before_step(q, s, best_step, t0, r)) {
    const Leg leg = s.stance.next_leg;
    const Choice c = choose_leaving_a_way_on(model, s, scorer, rng, lookahead, t0, q.max_time_s,
                                             chosen, scratch, dead_end);
    r.dead_ends_avoided += dead_end.avoided ? 1 : 0;
    if (c.action < 0) {
      fail(r, PlanStatus::kStuck, FailureCause::kNoReachableFoothold,
           "no reachable foothold for " + std::string(to_string(leg)) + " at step " +
               std::to_string(r.steps + 1) + " (" + mask_summary(model, s, scratch) + ")");
      break;
    }
    if (chosen.outcome == StepOutcome::kFall) {
      fail(r, PlanStatus::kFell, FailureCause::kMarginBelowZero,
           "margin below zero at step " + std::to_string(r.steps + 1));
      break;
    }
    s = chosen.next;
    ++r.steps;
    r.scores.push_back(c.score);
    record_footstep(*q.map, s, leg, r.steps, r);
    record_state(s, r);
    if (s.path.arclength_m > best_progress + 0.01) {
      best_progress = s.path.arclength_m;
      best_step = r.steps;
    }
  }
  r.distance_to_goal_m = (s.stance.body.p_WB.head<2>() - q.goal).norm();
}

}  // namespace footfall::planners
