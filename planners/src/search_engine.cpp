#include "search_engine.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "footfall/error.hpp"
#include "footfall/model/rng.hpp"

namespace footfall::planners::detail {

namespace {

double since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

}  // namespace

SearchEngine::SearchEngine(const SearchOptions& options) : options_(options) {
  options_.validate();
  const auto max_nodes = static_cast<std::size_t>(options_.max_open) +
                         static_cast<std::size_t>(options_.max_expansions) + 2;
  nodes_.reserve(max_nodes);
  states_.reserve(static_cast<std::size_t>(options_.max_expansions) + 1);
  incons_.reserve(static_cast<std::size_t>(options_.max_open));
  heap_.reserve(static_cast<std::size_t>(options_.max_open) + 1);
  table_.reserve(max_nodes);
}

void SearchEngine::reset(const StepModel& model, const State& start, const Eigen::Vector2d& goal,
                         double goal_tolerance_m, const Scorer& scorer, std::uint64_t seed) {
  FOOTFALL_CHECK(goal.allFinite(), goal.x(), goal.y());
  FOOTFALL_CHECK(std::isfinite(goal_tolerance_m) && goal_tolerance_m > 0.0, goal_tolerance_m);
  model_ = &model;
  scorer_ = &scorer;
  heuristic_.emplace(model, goal, goal_tolerance_m, options_.step_cost,
                     options_.body_advance_scale);
  lattice_ = {start.stance.body.p_WB.head<2>(), options_.lattice_cell_m, options_.yaw_bin_rad};
  goal_tolerance_m_ = goal_tolerance_m;
  t0_ = Clock::now();
  weight_ = options_.initial_weight;
  pass_ = 0;
  serial_ = 0;
  expansions_ = generated_ = passes_ = 0;
  best_goal_ = -1;
  best_partial_ = 0;
  stop_ = SearchBudget::kNone;
  first_cost_ = final_weight_ = 0.0;
  nodes_.clear();
  states_.clear();
  incons_.clear();
  heap_.clear();
  table_.clear();
  // The seed shuffles the order successors are made in: it breaks exact ties.
  const int n = model.action_count();
  std::iota(action_order_.begin(), action_order_.begin() + n, 0);
  Rng rng(seed);
  for (int i = n - 1; i > 0; --i)
    std::swap(action_order_[static_cast<std::size_t>(i)],
              action_order_[rng.uniform_int(static_cast<std::uint32_t>(i + 1))]);
}

SearchResult SearchEngine::run(const StepModel& model, const State& start,
                               const Eigen::Vector2d& goal, double goal_tolerance_m,
                               const Scorer& scorer, std::uint64_t seed) {
  reset(model, start, goal, goal_tolerance_m, scorer, seed);
  Candidate c;
  c.distance_m = (start.stance.body.p_WB.head<2>() - goal).norm();
  c.goal = c.distance_m <= goal_tolerance_m;
  c.key = lattice_.key(start, c.goal);
  c.h = c.goal ? 0.0 : (*heuristic_)(start);
  add_node(-1, c, 0.0);
  states_.push_back(start);
  nodes_[0].state_slot = 0;
  while (true) {
    const PassEnd end = improve();
    if (end == PassEnd::kStopped || best_goal_ < 0) break;
    if (passes_++ == 0) first_cost_ = nodes_[static_cast<std::size_t>(best_goal_)].g;
    final_weight_ = weight_;
    if (weight_ <= options_.final_weight || (end == PassEnd::kEmpty && incons_.empty())) break;
    lower_weight();
  }
  return finish(start);
}

PassEnd SearchEngine::improve() {
  while (!heap_.empty()) {
    const Node& top = nodes_[static_cast<std::size_t>(heap_.top())];
    if (best_goal_ >= 0 && !(top.f < nodes_[static_cast<std::size_t>(best_goal_)].g))
      return PassEnd::kSolved;
    if (expansions_ >= options_.max_expansions) stop_ = SearchBudget::kMaxExpansions;
    if (since(t0_) > options_.max_time_s) stop_ = SearchBudget::kMaxTime;
    if (stop_ != SearchBudget::kNone) return PassEnd::kStopped;
    expand(heap_.pop(nodes_));
    if (stop_ != SearchBudget::kNone) return PassEnd::kStopped;
  }
  return best_goal_ >= 0 ? PassEnd::kSolved : PassEnd::kEmpty;
}

const State& SearchEngine::state_of(std::int32_t n) {
  Node& node = nodes_[static_cast<std::size_t>(n)];
  if (node.state_slot < 0) {
    // Stepped again from the parent's state, exactly as when it was made.
    const Node& parent = nodes_[static_cast<std::size_t>(node.parent)];
    model_->step(states_[static_cast<std::size_t>(parent.state_slot)], node.action, scratch_,
                 options_.step_pass);
    node.state_slot = static_cast<std::int32_t>(states_.size());
    states_.push_back(scratch_.next);
  }
  return states_[static_cast<std::size_t>(node.state_slot)];
}

void SearchEngine::expand(std::int32_t n) {
  ++expansions_;
  const State& s = state_of(n);  // states_ never reallocates: reserved
  Node& node = nodes_[static_cast<std::size_t>(n)];
  node.closed_pass = pass_;
  std::size_t count = 0;
  for (int k = 0; k < model_->action_count(); ++k) {
    const int a = action_order_[static_cast<std::size_t>(k)];
    if (model_->step(s, a, scratch_, options_.step_pass) != StepOutcome::kStable) continue;
    Candidate& c = candidates_[count];
    c.distance_m = (scratch_.next.stance.body.p_WB.head<2>() - heuristic_->goal_W).norm();
    c.goal = c.distance_m <= goal_tolerance_m_;
    c.key = lattice_.key(scratch_.next, c.goal);
    c.h = c.goal ? 0.0 : (*heuristic_)(scratch_.next);
    c.action = a;
    scores_[count++] = scorer_->score(s, scratch_);
  }
  generated_ += static_cast<int>(count);
  // A partial plan may only end where the search found a way on: a stance
  // without a stable successor is a dead end, however near the goal.
  if (count > 0 && better_partial(node, nodes_[static_cast<std::size_t>(best_partial_)]))
    best_partial_ = n;
  sibling_costs(std::span(scores_).first(count), options_.step_cost, options_.rank_penalty,
                std::span(order_).first(count), std::span(costs_).first(count));
  for (std::size_t k = 0; k < count && stop_ == SearchBudget::kNone; ++k)
    relax(n, candidates_[k], costs_[k]);
}

void SearchEngine::relax(std::int32_t parent, const Candidate& c, double cost) {
  const double g = nodes_[static_cast<std::size_t>(parent)].g + cost;
  const std::int32_t found = table_.find(c.key, nodes_);
  if (found >= 0) {
    Node& m = nodes_[static_cast<std::size_t>(found)];
    if (!(g < m.g)) return;
    if (m.closed_pass < 0) {  // never expanded: no state, no children; update it in place
      m.g = g;
      m.h = c.h;
      m.f = g + weight_ * c.h;
      m.parent = parent;
      m.action = static_cast<std::int16_t>(c.action);
      m.distance_m = c.distance_m;
      if (m.heap_pos >= 0) heap_.update(found, nodes_);
      if (m.goal && (best_goal_ < 0 || g < nodes_[static_cast<std::size_t>(best_goal_)].g))
        best_goal_ = found;
      return;
    }
    // Expanded: its state and its children's stay as they are, and the key
    // gets a fresh node with the better path (ARA*'s reopening).
  }
  add_node(parent, c, g);
}

std::int32_t SearchEngine::add_node(std::int32_t parent, const Candidate& c, double g) {
  if (open_count() >= static_cast<std::size_t>(options_.max_open) ||
      nodes_.size() == nodes_.capacity()) {
    stop_ = SearchBudget::kMaxOpen;
    return -1;
  }
  const auto n = static_cast<std::int32_t>(nodes_.size());
  const std::int32_t old = table_.find(c.key, nodes_);
  Node& node = nodes_.emplace_back();
  node.key = c.key;
  node.g = g;
  node.h = c.h;
  node.f = g + weight_ * c.h;
  node.distance_m = c.distance_m;
  node.parent = parent;
  node.action = static_cast<std::int16_t>(c.action);
  node.goal = c.goal;
  node.serial = serial_++;
  table_.assign(c.key, n, nodes_);
  // A key expanded in this pass waits in INCONS for the next one (ARA*).
  if (old >= 0 && nodes_[static_cast<std::size_t>(old)].closed_pass == pass_) {
    node.incons = true;
    incons_.push_back(n);
  } else {
    heap_.push(n, nodes_);
  }
  if (node.goal && (best_goal_ < 0 || g < nodes_[static_cast<std::size_t>(best_goal_)].g))
    best_goal_ = n;
  return n;
}

void SearchEngine::lower_weight() {
  weight_ = std::max(options_.final_weight, weight_ - options_.weight_decrement);
  ++pass_;
  for (std::int32_t n : incons_) {
    nodes_[static_cast<std::size_t>(n)].incons = false;
    heap_.push(n, nodes_);
  }
  incons_.clear();
  for (std::int32_t n : heap_.items()) {
    Node& node = nodes_[static_cast<std::size_t>(n)];
    node.f = node.g + weight_ * node.h;
  }
  heap_.rebuild(nodes_);
}

bool SearchEngine::better_partial(const Node& a, const Node& b) const {
  if (a.distance_m != b.distance_m) return a.distance_m < b.distance_m;
  if (a.g != b.g) return a.g < b.g;
  return a.serial < b.serial;
}

}  // namespace footfall::planners::detail
