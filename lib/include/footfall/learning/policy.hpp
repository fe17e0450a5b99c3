#pragma once
/// @file
/// The greedy (and ε-greedy) policy over the grid's afterstates.

#include <bitset>

#include "footfall/learning/scorer.hpp"
#include "footfall/learning/step_model.hpp"
#include "footfall/model/rng.hpp"

namespace footfall {

/// How choose_action picks among the feasible actions.
struct PolicyOptions {
  double epsilon{0.0};          ///< probability of a uniform feasible action
  double tie_tolerance{1e-12};  ///< scores this close tie; the RNG breaks ties
  /// Under the `refine` COM rule: rank all actions with the cheap screening
  /// step (incentre target), then run the NLopt refinement on the best k only.
  int refine_top_k{4};
  /// Actions to leave out (the planner's dead-end check); null: none.
  const std::bitset<kMaxActions>* excluded{nullptr};
};

/// What the policy chose.
struct Choice {
  int action{-1};        ///< −1 when no action is feasible (Stuck)
  int feasible{0};       ///< feasible actions seen
  bool explored{false};  ///< chosen uniformly (ε) rather than greedily
  double score{0.0};     ///< the scorer's score of the chosen step; 0 when explored
};

/// Scores every feasible action from `s` and writes the chosen one's
/// transition into `chosen`; `scratch` is working space. One uniform draw is
/// made for ε (always, so streams do not depend on ε), plus draws for ties.
/// Under `refine`, actions are screened first and only the best
/// `refine_top_k` (or the explored one) are refined; if none of those stays
/// feasible, the rest are tried in screening order.
Choice choose_action(const StepModel& model, const State& s, const Scorer& scorer,
                     const PolicyOptions& options, Rng& rng, Transition& chosen,
                     Transition& scratch);

}  // namespace footfall
