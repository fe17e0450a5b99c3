// The footstep search's result: the plan read back along the parents, and
// the status and message.

#include <algorithm>
#include <cstdio>
#include <string>

#include "search_engine.hpp"

namespace footfall::planners::detail {

namespace {

std::string metres(double m) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f m", m);
  return buf;
}

}  // namespace

void SearchEngine::fill_plan(std::int32_t end, const State& start, SearchResult& r) const {
  std::vector<std::int32_t> chain;
  for (std::int32_t n = end; n >= 0; n = nodes_[static_cast<std::size_t>(n)].parent)
    chain.push_back(n);
  std::reverse(chain.begin(), chain.end());
  r.transitions.resize(chain.size() - 1);
  r.actions.resize(chain.size() - 1);
  r.step_costs.resize(chain.size() - 1);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    // Every parent was expanded, so its state is stored; the step is made
    // again from it exactly as the search made it.
    const Node& parent = nodes_[static_cast<std::size_t>(chain[k - 1])];
    const Node& node = nodes_[static_cast<std::size_t>(chain[k])];
    model_->step(states_[static_cast<std::size_t>(parent.state_slot)], node.action,
                 r.transitions[k - 1], options_.step_pass);
    r.actions[k - 1] = node.action;
    r.step_costs[k - 1] = node.g - parent.g;
  }
  r.cost = nodes_[static_cast<std::size_t>(end)].g;
  r.distance_to_goal_m = (r.end(start).stance.body.p_WB.head<2>() - heuristic_->goal_W).norm();
}

SearchResult SearchEngine::finish(const State& start) const {
  SearchResult r;
  r.budget = stop_;
  r.expansions = expansions_;
  r.generated = generated_;
  r.passes = passes_;
  r.final_weight = final_weight_;
  r.first_cost = first_cost_;
  r.start_distance_m = (start.stance.body.p_WB.head<2>() - heuristic_->goal_W).norm();
  fill_plan(best_goal_ >= 0 ? best_goal_ : best_partial_, start, r);
  const std::string where = "; the plan ends " + metres(r.distance_to_goal_m) +
                            " from the goal (the start was " + metres(r.start_distance_m) + ")";
  if (best_goal_ >= 0) {
    r.status = SearchStatus::kSuccess;
    r.message = "reached the goal in " + std::to_string(r.actions.size()) + " steps at weight " +
                std::to_string(final_weight_);
    if (stop_ != SearchBudget::kNone)
      r.message += " (" + std::string(to_string(stop_)) + " cut the weight schedule)";
  } else if (stop_ == SearchBudget::kMaxOpen) {
    r.status = SearchStatus::kOpenListFull;
    r.message = "the open list reached max_open = " + std::to_string(options_.max_open) + where;
  } else if (stop_ == SearchBudget::kMaxExpansions) {
    r.status = SearchStatus::kBudgetExhausted;
    r.message = "max_expansions = " + std::to_string(options_.max_expansions) + " ran out" + where;
  } else if (stop_ == SearchBudget::kMaxTime) {
    r.status = SearchStatus::kBudgetExhausted;
    r.message = "max_time_s = " + std::to_string(options_.max_time_s) + " ran out" + where;
  } else {
    r.status = SearchStatus::kNoPath;
    r.message = "no plan reaches the goal: the open list ran empty after " +
                std::to_string(expansions_) + " expansions" + where;
  }
  r.seconds = since_start();
  return r;
}

}  // namespace footfall::planners::detail
