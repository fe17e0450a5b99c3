#include "footfall/learning/policy.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace footfall {

Choice choose_action(const StepModel& model, const State& s, const Scorer& scorer,
                     const PolicyOptions& options, Rng& rng, Transition& chosen,
                     Transition& scratch) {
  const bool explore = rng.uniform01() < options.epsilon;
  Transition* best = &chosen;
  Transition* cur = &scratch;
  Choice choice;
  choice.explored = explore;
  double best_score = -std::numeric_limits<double>::infinity();
  int ties = 0;
  const int n = model.action_count();
  for (int a = 0; a < n; ++a) {
    if (model.step(s, a, *cur) == StepOutcome::kInfeasible) continue;
    ++choice.feasible;
    bool take = false;
    const double score = explore ? 0.0 : scorer.score(s, *cur);
    if (explore) {
      // Reservoir sampling: the k-th feasible action replaces with probability 1/k.
      take = rng.uniform_int(static_cast<std::uint32_t>(choice.feasible)) == 0;
    } else if (score > best_score + options.tie_tolerance) {
      ties = 1;
      take = true;
    } else if (std::abs(score - best_score) <= options.tie_tolerance) {
      ++ties;
      take = rng.uniform_int(static_cast<std::uint32_t>(ties)) == 0;
    }
    if (take) {
      if (!explore) best_score = std::max(best_score, score);
      std::swap(best, cur);
      choice.action = a;
      choice.score = score;
    }
  }
  if (best != &chosen && choice.action >= 0) chosen = *best;
  return choice;
}

}  // namespace footfall
