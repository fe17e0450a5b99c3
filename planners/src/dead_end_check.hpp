#pragma once
// Internal to footfall::planners: the step loop's dead-end check
// (PlanRequest::lookahead_steps) and the message for a stance with no way on.

#include <bitset>
#include <chrono>
#include <string>
#include <vector>

#include "footfall/learning/policy.hpp"
#include "footfall/learning/scorer.hpp"
#include "footfall/learning/step_model.hpp"
#include "footfall/model/rng.hpp"

namespace footfall::planners {

using Clock = std::chrono::steady_clock;
/// Seconds since `t0`.
double since(Clock::time_point t0);

/// Why every action from `s` is masked, most common first: "144 actions:
/// 90 stance_out_of_reach, 54 feet_cross_sides".
std::string mask_summary(const StepModel& model, const State& s, Transition& scratch);

/// Working space of choose_leaving_a_way_on, kept across steps (no
/// allocation in the step loop).
struct DeadEndSearch {
  std::bitset<kMaxActions> excluded;
  std::vector<Transition> work;  ///< one transition per lookahead level
  Transition first;
  bool avoided{false};  ///< the last call took another action than the scorer's first
};

/// The scorer's greedy choice from `s`, unless it falls or leaves no chain of
/// `lookahead` more stable steps: then the scorer's next best that does. If
/// none does (or the time budget, `max_time_s` since `t0`, is spent), the
/// first choice stands: its failure is what gets reported. Each try may step
/// every action twice over. `d.work` must hold `lookahead` transitions.
Choice choose_leaving_a_way_on(const StepModel& model, const State& s, const Scorer& scorer,
                               Rng& rng, int lookahead, Clock::time_point t0, double max_time_s,
                               Transition& chosen, Transition& scratch, DeadEndSearch& d);

}  // namespace footfall::planners
