#pragma once
/// @file
/// The reward r = r_s + r_e (report §3.2.3, DESIGN.md §2).

#include "footfall/learning/state.hpp"

namespace footfall {

/// The constants of the reward; the defaults are the report's.
struct RewardOptions {
  double fall_reward{-100.0};   ///< r_s on a fall
  double stuck_reward{-100.0};  ///< reward when no feasible action is left
  double fall_epsilon_m{0.0};   ///< a state with S_m < −ε is a fall
  /// Reward per metre the COM advances along the path in a step. 0 is the
  /// report's reward; goal-directed planning and its training use
  /// kNavigationProgressReward, without which a learned value walks in
  /// tiny steps (every stable step earns its margin, progress earns nothing).
  double progress_per_m{0.0};
  /// Subtracted from every stable step's reward: with it above the usual
  /// margin a step costs, so a value learned for navigation prefers short
  /// walks, and the trainer then ends an episode at the goal as terminal
  /// (V = 0). 0 (no cost, the goal bootstraps) is the report's setting.
  double step_cost{0.0};
};

/// RewardOptions::progress_per_m for goal-directed planning: one reward unit
/// per metre the COM advances along the path [1/m].
inline constexpr double kNavigationProgressReward = 1.0;

/// True when `s` is a fall: degenerate support or margin below −ε.
inline bool is_fall(const State& s, const RewardOptions& o) {
  return !is_stable(s.support, o.fall_epsilon_m);
}

/// r_e = −|e1 + e2| (both unsigned, so −(e1 + e2)).
inline double direction_reward(const State& s) { return -(s.e1_m + s.e2_rad); }

/// r_s + r_e: the margin when stable, the fall constant otherwise, plus r_e.
inline double step_reward(const State& s, const RewardOptions& o) {
  const double r_s = is_fall(s, o) ? o.fall_reward : s.support.margin_m;
  return r_s + direction_reward(s);
}

}  // namespace footfall
