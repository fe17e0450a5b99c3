#include "footfall/learning/walker.hpp"

#include <algorithm>
#include <array>

#include "footfall/error.hpp"
#include "footfall/learning/policy.hpp"

namespace footfall {

std::string_view to_string(WalkEnd end) {
  static constexpr std::array<std::string_view, 4> kNames{"cap", "fall", "stuck", "goal"};
  return kNames[static_cast<std::size_t>(end)];
}

WalkResult walk(const StepModel& model, const Scorer& scorer, const WalkOptions& options) {
  FOOTFALL_CHECK(options.max_steps >= 0, options.max_steps);
  WalkResult result;
  Rng rng(options.seed);
  Transition chosen, scratch;
  const Transition start = model.start();
  if (start.outcome == StepOutcome::kFall) {
    result.end = WalkEnd::kFall;
    result.min_margin_m = result.mean_margin_m = start.next.support.margin_m;
    return result;
  }
  State s = start.next;
  double sum = s.support.margin_m;
  result.min_margin_m = s.support.margin_m;
  if (options.record) result.track.push_back(s);
  for (; result.steps < options.max_steps; ++result.steps) {
    const Choice c = choose_action(model, s, scorer, PolicyOptions{}, rng, chosen, scratch);
    if (c.action < 0) {
      result.end = WalkEnd::kStuck;
      break;
    }
    if (chosen.outcome == StepOutcome::kFall) {
      result.end = WalkEnd::kFall;
      break;
    }
    s = chosen.next;
    result.com_fallbacks += chosen.com_fell_back ? 1 : 0;
    result.min_margin_m = std::min(result.min_margin_m, s.support.margin_m);
    sum += s.support.margin_m;
    if (options.record) result.track.push_back(s);
    result.progress_m = s.path.arclength_m - start.next.path.arclength_m;
    if (model.reached_goal(s)) {
      ++result.steps;
      result.end = WalkEnd::kGoal;
      break;
    }
  }
  result.mean_margin_m = sum / (result.steps + 1);
  return result;
}

}  // namespace footfall
