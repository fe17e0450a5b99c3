#include "footfall/learning/policy.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <utility>

namespace footfall {

namespace {

/// Keeps the best (score, action) pairs, highest score first, lower action on ties.
struct TopK {
  static constexpr int kMax = 8;
  std::array<double, kMax> score{};
  std::array<int, kMax> action{};
  int size{0};
  int capacity{0};

  void offer(double s, int a) {
    if (size == capacity && !(s > score[size - 1])) return;
    int i = size < capacity ? size++ : size - 1;
    for (; i > 0 && s > score[i - 1]; --i) {
      score[i] = score[i - 1];
      action[i] = action[i - 1];
    }
    score[i] = s;
    action[i] = a;
  }
};

/// Greedy or uniform choice over the actions `candidate(k)`, k < n, stepped with `pass`.
template <typename Candidates>
Choice choose_among(const StepModel& model, const State& s, const Scorer& scorer,
                    const PolicyOptions& options, Rng& rng, Transition& chosen, Transition& scratch,
                    bool explore, StepPass pass, int n, Candidates candidate, TopK* screen) {
  Transition* best = &chosen;
  Transition* cur = &scratch;
  Choice choice;
  choice.explored = explore;
  double best_score = -std::numeric_limits<double>::infinity();
  int ties = 0;
  for (int k = 0; k < n; ++k) {
    const int a = candidate(k);
    if (options.excluded != nullptr && options.excluded->test(static_cast<std::size_t>(a)))
      continue;
    if (model.step(s, a, *cur, pass) == StepOutcome::kInfeasible) continue;
    ++choice.feasible;
    bool take = false;
    // An explored choice is uniform: its score would be unused.
    const double score = explore ? 0.0 : scorer.score(s, *cur);
    if (screen != nullptr && !explore) screen->offer(score, a);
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

}  // namespace

Choice choose_action(const StepModel& model, const State& s, const Scorer& scorer,
                     const PolicyOptions& options, Rng& rng, Transition& chosen,
                     Transition& scratch) {
  const bool explore = rng.uniform01() < options.epsilon;
  const int n = model.action_count();
  const auto all = [](int k) { return k; };
  if (model.config().com_rule != ComRule::kRefine || options.refine_top_k <= 0)
    return choose_among(model, s, scorer, options, rng, chosen, scratch, explore, StepPass::kFull,
                        n, all, nullptr);
  // Screen every action cheaply, keeping the best k in rank order.
  TopK top;
  top.capacity = std::min(TopK::kMax, options.refine_top_k);
  const Choice screened = choose_among(model, s, scorer, options, rng, chosen, scratch, explore,
                                       StepPass::kScreen, n, all, &top);
  if (screened.action < 0) return screened;
  Choice refined;
  if (explore) {
    const int a = screened.action;
    refined = choose_among(
        model, s, scorer, options, rng, chosen, scratch, true, StepPass::kFull, 1,
        [a](int) { return a; }, nullptr);
  } else {
    refined = choose_among(
        model, s, scorer, options, rng, chosen, scratch, false, StepPass::kFull, top.size,
        [&top](int k) { return top.action[k]; }, nullptr);
  }
  if (refined.action < 0)  // none of the few stayed feasible once refined: try them all
    refined = choose_among(model, s, scorer, options, rng, chosen, scratch, explore,
                           StepPass::kFull, n, all, nullptr);
  refined.feasible = screened.feasible;
  return refined;
}

}  // namespace footfall
