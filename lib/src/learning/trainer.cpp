#include "footfall/learning/trainer.hpp"

#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/learning/policy.hpp"

namespace footfall {

void TrainOptions::validate() const {
  FOOTFALL_CHECK(std::isfinite(alpha) && alpha > 0.0, alpha);
  FOOTFALL_CHECK(gamma >= 0.0 && gamma <= 1.0, gamma);
  FOOTFALL_CHECK(epsilon >= 0.0 && epsilon <= 1.0, epsilon);
  FOOTFALL_CHECK(trajectories >= 0, trajectories);
  FOOTFALL_CHECK(max_transitions >= 0, max_transitions);
  FOOTFALL_CHECK(step_cap > 0, step_cap);
}

namespace {

constexpr double kDivergenceBound = 1e100;

/// One episode's learning loop; returns false when training must stop
/// (divergence or the transition budget).
struct EpisodeRunner {
  const StepModel& model;
  const TrainOptions& options;
  TrainState& state;  // its value is learned, its RNG drawn, its counts kept
  Transition chosen{}, scratch{};
  FeatureVector phi_s{}, phi_next{};
  Eigen::VectorXd before{};  // last finite weights, kept to undo a diverging step

  bool update(double delta) {
    before = state.value.weights();
    td0_update(state.value.weights(), phi_s, delta, options.alpha, options.update);
    ++state.transitions;
    if (!state.value.weights().allFinite() ||
        state.value.weights().cwiseAbs().maxCoeff() > kDivergenceBound) {
      state.value.weights() = before;
      state.diverged = true;
      return false;
    }
    return true;
  }

  bool budget_left() const {
    return options.max_transitions == 0 || state.transitions < options.max_transitions;
  }

  /// Runs one episode; returns its stable steps, or −1 when training must stop.
  int run() {
    const LearnedScorer scorer(state.value, options.gamma, options.target);
    const PolicyOptions policy{.epsilon = options.epsilon};
    const Transition start = model.start();
    if (start.outcome == StepOutcome::kFall) return 0;
    State s = start.next;
    state.value.features(s, phi_s);
    for (int step = 0; step < options.step_cap; ++step) {
      if (!budget_left()) return -1;
      const Choice c = choose_action(model, s, scorer, policy, state.rng, chosen, scratch);
      if (c.action < 0) {  // Stuck: terminal, with the stuck reward
        return update(td_error(model.config().reward.stuck_reward, 0.0, state.value.value(phi_s),
                               options.gamma, true))
                   ? step
                   : -1;
      }
      // With a step cost the goal is terminal too (see RewardOptions::step_cost).
      const bool goal = model.reached_goal(chosen.next);
      const bool terminal =
          chosen.outcome == StepOutcome::kFall || (goal && model.config().reward.step_cost > 0.0);
      state.value.features(chosen.next, phi_next);
      const double v_next = terminal ? 0.0 : state.value.value(phi_next);
      if (!update(
              td_error(chosen.reward, v_next, state.value.value(phi_s), options.gamma, terminal)))
        return -1;
      // Arriving ends the episode. Without a step cost the update above
      // bootstrapped, as at the step cap: a terminal goal (V = 0) would teach
      // the value to avoid it, since every stable step earns a positive margin.
      if (goal) return step + 1;
      if (terminal) return step;
      s = chosen.next;
      phi_s = phi_next;
    }
    return options.step_cap;  // cut by the cap: the last update bootstrapped
  }
};

}  // namespace

TrainState initial_train_state(const StepModel& model, const TrainOptions& options) {
  return TrainState{ValueFunction::zero(options.features, options.scaling, model.config().robot),
                    Rng(options.seed),
                    0,
                    {},
                    0,
                    false};
}

void train_td0_from(
    const StepModel& model, const TrainOptions& options, TrainState& state,
    const std::function<bool(const TrainProgress&, const TrainState&)>& after_episode) {
  options.validate();
  FOOTFALL_CHECK(state.episodes_done >= 0 && state.episodes_done <= options.trajectories,
                 state.episodes_done, options.trajectories);
  EpisodeRunner runner{model, options, state};
  bool stop = state.diverged;
  while (!stop && state.episodes_done < options.trajectories) {
    const int steps = runner.run();
    state.episode_steps.push_back(steps < 0 ? 0 : steps);
    ++state.episodes_done;
    stop = steps < 0;
    if (after_episode && !after_episode(TrainProgress{state.episodes_done, options.trajectories,
                                                      steps < 0 ? 0 : steps, state.transitions},
                                        state))
      return;
  }
}

TrainResult train_td0(const StepModel& model, const TrainOptions& options, ValueFunction initial,
                      const std::function<void(const TrainProgress&)>& on_episode) {
  TrainState state = initial_train_state(model, options);
  state.value = std::move(initial);
  train_td0_from(model, options, state, [&](const TrainProgress& p, const TrainState&) {
    if (on_episode) on_episode(p);
    return true;
  });
  return TrainResult{std::move(state.value), std::move(state.episode_steps), state.transitions,
                     state.diverged};
}

TrainResult train_td0(const StepModel& model, const TrainOptions& options,
                      const std::function<void(const TrainProgress&)>& on_episode) {
  return train_td0(model, options,
                   ValueFunction::zero(options.features, options.scaling, model.config().robot),
                   on_episode);
}

}  // namespace footfall
