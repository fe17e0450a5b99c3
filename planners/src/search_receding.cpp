// The receding-horizon driver of the footstep search.

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <optional>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/model/leg.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/planners/footstep_search.hpp"
#include "search_engine.hpp"

namespace footfall::planners {

namespace {

/// The point of `path` at arclength `s_m` (clamped to the path).
Eigen::Vector2d point_at(const ReferencePath& path, double s_m) {
  const auto& p = path.points();
  double walked = 0.0;
  for (std::size_t k = 1; k < p.size(); ++k) {
    const double len = (p[k] - p[k - 1]).norm();
    if (walked + len >= s_m) return p[k - 1] + (p[k] - p[k - 1]) * ((s_m - walked) / len);
    walked += len;
  }
  return p.back();
}

/// How many of the window's steps to keep: up to the first whose COM is
/// `commit_m` along the path from `s0_m`, or all of them. A window that did
/// not reach its sub-goal keeps one gait cycle less than its partial plan:
/// the partial plan's end is the least explored part of it, and the cycle
/// left over is a continuation the search has shown to exist.
std::size_t steps_to_keep(const SearchResult& w, double s0_m, double commit_m, bool keep_all) {
  if (keep_all) return w.transitions.size();
  std::size_t limit = w.transitions.size();
  if (w.status != SearchStatus::kSuccess && limit > kLegs.size()) limit -= kLegs.size();
  for (std::size_t k = 0; k < limit; ++k)
    if (w.transitions[k].next.path.arclength_m >= s0_m + commit_m) return k + 1;
  return limit;
}

void append(const SearchResult& w, std::size_t keep, SearchResult& total) {
  for (std::size_t k = 0; k < keep; ++k) {
    total.transitions.push_back(w.transitions[k]);
    total.actions.push_back(w.actions[k]);
    total.step_costs.push_back(w.step_costs[k]);
    total.cost += w.step_costs[k];
  }
}

/// Keeps the first part of window `w` (started at arclength `s0_m`) in
/// `total`; false, leaving `total`'s steps alone, when the window made no
/// progress.
bool keep_window(const SearchResult& w, double s0_m, bool last, const RecedingOptions& o,
                 SearchResult& total) {
  ++total.windows;
  total.expansions += w.expansions;
  total.generated += w.generated;
  const bool done = last && w.status == SearchStatus::kSuccess;
  const std::size_t keep = steps_to_keep(w, s0_m, o.commit_m, done);
  const bool moved = keep > 0 && w.transitions[keep - 1].next.path.arclength_m > s0_m + 0.01;
  if (!moved && !(done && keep > 0)) return false;
  append(w, keep, total);
  return true;
}

/// Drops `total`'s steps from `size` on.
void truncate(std::size_t size, SearchResult& total) {
  total.transitions.resize(size);
  total.actions.resize(size);
  total.step_costs.resize(size);
  total.cost = 0.0;
  for (double c : total.step_costs) total.cost += c;
}

/// `total`'s status when window `w` made no progress and no retry is left.
void fail_window(const SearchResult& w, SearchResult& total) {
  total.status = w.status == SearchStatus::kSuccess ? SearchStatus::kNoPath : w.status;
  total.budget = w.budget;
  total.message = "window " + std::to_string(total.windows) + " made no progress";
  if (total.retries > 0)
    total.message += " (after " + std::to_string(total.retries) + " retries with larger budgets)";
  total.message += ": " + w.message;
}

/// False, with `total`'s status set, when max_windows or max_time_s ran out.
bool budget_left(const RecedingOptions& o, double elapsed_s, SearchResult& total) {
  const bool windows = total.windows >= o.max_windows;
  if (!windows && elapsed_s <= o.max_time_s) return true;
  total.status = SearchStatus::kBudgetExhausted;
  total.budget = windows ? SearchBudget::kNone : SearchBudget::kMaxTime;
  total.message = windows ? "max_windows = " + std::to_string(o.max_windows) + " ran out"
                          : "max_time_s = " + std::to_string(o.max_time_s) + " ran out";
  return false;
}

}  // namespace

void RecedingOptions::validate() const {
  FOOTFALL_CHECK(std::isfinite(horizon_m) && horizon_m > 0.0, horizon_m);
  FOOTFALL_CHECK(std::isfinite(commit_m) && commit_m > 0.0 && commit_m <= horizon_m, commit_m,
                 horizon_m);
  FOOTFALL_CHECK(std::isfinite(subgoal_tolerance_m) && subgoal_tolerance_m > 0.0,
                 subgoal_tolerance_m);
  FOOTFALL_CHECK(max_windows > 0, max_windows);
  FOOTFALL_CHECK(max_retries >= 0, max_retries);
  FOOTFALL_CHECK(max_time_s > 0.0, max_time_s);
  window.validate();
}

SearchResult search_receding(const StepModel& model, const State& start,
                             const Eigen::Vector2d& goal, double goal_tolerance_m,
                             const Scorer& scorer, std::uint64_t seed, const RecedingOptions& o) {
  o.validate();
  FOOTFALL_CHECK(goal.allFinite(), goal.x(), goal.y());
  FOOTFALL_CHECK(std::isfinite(goal_tolerance_m) && goal_tolerance_m > 0.0, goal_tolerance_m);
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  // One engine per budget scale, made when first needed: a window that makes
  // no progress is searched again from the same stance with twice, then four
  // times the budget, and when that fails too the window before it is
  // searched again (backtracking): up to max_retries retries until the plan
  // gets farther along the path than it has been.
  std::array<std::optional<detail::SearchEngine>, kRecedingBudgetScales> engines;
  const auto engine = [&](int level) -> detail::SearchEngine& {
    auto& e = engines[static_cast<std::size_t>(level)];
    if (!e) {
      SearchOptions scaled = o.window;
      scaled.max_expansions = std::min(kMaxSearchExpansions, o.window.max_expansions << level);
      scaled.max_open = std::min(kMaxSearchOpen, o.window.max_open << level);
      e.emplace(scaled);
    }
    return *e;
  };
  SearchResult total;
  total.windows = 0;
  total.start_distance_m = (start.stance.body.p_WB.head<2>() - goal).norm();
  total.status = SearchStatus::kSuccess;
  total.message = "reached the goal";
  std::vector<std::size_t> window_starts;  // steps kept before each kept window
  int level = 0;
  int retries_left = o.max_retries;  // since the plan last got farther along the path
  double farthest_m = start.path.arclength_m;
  while (true) {
    const State& s = total.end(start);
    const double to_goal_m = (s.stance.body.p_WB.head<2>() - goal).norm();
    if (to_goal_m <= goal_tolerance_m || !budget_left(o, elapsed(), total)) break;
    const double s0 = s.path.arclength_m;
    const bool last = model.path().length_m() - s0 <= o.horizon_m || to_goal_m <= o.horizon_m;
    const Eigen::Vector2d sub = last ? goal : point_at(model.path(), s0 + o.horizon_m);
    const std::size_t before = total.transitions.size();
    const SearchResult w =
        engine(level).run(model, s, sub, last ? goal_tolerance_m : o.subgoal_tolerance_m, scorer,
                          mix_seed(seed, static_cast<std::uint64_t>(total.windows)));
    if (keep_window(w, s0, last, o, total)) {
      window_starts.push_back(before);
      level = 0;
      const double reached_m = total.end(start).path.arclength_m;
      if (reached_m > farthest_m) {
        farthest_m = reached_m;
        retries_left = o.max_retries;
      }
      continue;
    }
    if (retries_left == 0) {
      fail_window(w, total);
      break;
    }
    --retries_left;
    ++total.retries;
    if (level + 1 < kRecedingBudgetScales) {
      ++level;
    } else if (!window_starts.empty()) {
      truncate(window_starts.back(), total);
      window_starts.pop_back();
      level = 1;
    } else {
      fail_window(w, total);
      break;
    }
  }
  total.distance_to_goal_m = (total.end(start).stance.body.p_WB.head<2>() - goal).norm();
  total.seconds = elapsed();
  return total;
}

}  // namespace footfall::planners
