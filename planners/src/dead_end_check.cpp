#include "dead_end_check.hpp"

#include <algorithm>
#include <array>

namespace footfall::planners {

namespace {

/// True when some action from `s` leads to a stable state from which the
/// same holds `depth − 1` more times (depth-first, stops at the first way on).
/// `work` holds one transition per level.
bool leaves_a_way_on(const StepModel& model, const State& s, int depth,
                     std::vector<Transition>& work) {
  if (depth <= 0) return true;
  Transition& t = work[static_cast<std::size_t>(depth - 1)];
  for (int a = 0; a < model.action_count(); ++a) {
    if (model.step(s, a, t, StepPass::kScreen) != StepOutcome::kStable) continue;
    if (leaves_a_way_on(model, t.next, depth - 1, work)) return true;
  }
  return false;
}

}  // namespace

double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string mask_summary(const StepModel& model, const State& s, Transition& scratch) {
  std::array<int, kMaskReasonCount> count{};
  for (int a = 0; a < model.action_count(); ++a) {
    model.step(s, a, scratch);
    ++count[static_cast<std::size_t>(scratch.masked_by)];
  }
  std::array<int, kMaskReasonCount> order{};
  for (int k = 0; k < kMaskReasonCount; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return count[a] > count[b]; });
  std::string out = std::to_string(model.action_count()) + " actions:";
  bool first = true;
  for (int k : order) {
    if (count[k] == 0) continue;
    out += (first ? " " : ", ") + std::to_string(count[k]) + " " +
           std::string(to_string(static_cast<MaskReason>(k)));
    first = false;
  }
  return out;
}

Choice choose_leaving_a_way_on(const StepModel& model, const State& s, const Scorer& scorer,
                               Rng& rng, int lookahead, Clock::time_point t0, double max_time_s,
                               Transition& chosen, Transition& scratch, DeadEndSearch& d) {
  d.avoided = false;
  PolicyOptions options{};
  Choice c = choose_action(model, s, scorer, options, rng, chosen, scratch);
  const auto safe = [&](const Transition& t) {
    return t.outcome == StepOutcome::kStable && leaves_a_way_on(model, t.next, lookahead, d.work);
  };
  if (lookahead <= 0 || c.action < 0 || safe(chosen)) return c;
  const Choice first = c;
  d.first = chosen;
  d.excluded.reset();
  options.excluded = &d.excluded;
  do {
    d.excluded.set(static_cast<std::size_t>(c.action));
    c = since(t0) > max_time_s ? Choice{}
                               : choose_action(model, s, scorer, options, rng, chosen, scratch);
  } while (c.action >= 0 && !safe(chosen));
  if (c.action >= 0) {
    d.avoided = true;
    return c;
  }
  chosen = d.first;
  return first;
}

}  // namespace footfall::planners
