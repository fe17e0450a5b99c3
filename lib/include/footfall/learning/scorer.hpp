#pragma once
/// @file
/// Scorers rank afterstates: the learned value, a hand-tuned footstep cost,
/// and floors (reward only, random). Public functions are non-virtual; the
/// hooks are protected.

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "footfall/learning/step_model.hpp"
#include "footfall/learning/value_function.hpp"

namespace footfall {

struct WeightsFile;

/// The scorers footfall builds by name: the CLI's --scorer, a suite's scorer
/// type, Python's `scorer=`. A new scorer is one enumerator, its name in the
/// table (scorer.cpp) and its case in make_scorer.
enum class ScorerKind : std::uint8_t {
  kLearned,     ///< the TD(0)-learned value (needs weights)
  kHand,        ///< the hand-tuned footstep cost with its terrain terms
  kZero,        ///< the immediate reward only
  kRandom,      ///< every feasible action alike: the seeded tie-break picks
  kHandSimple,  ///< the hand-tuned cost without terrain terms (footfall's first `hand`)
};
/// The kind's name, as on the command line ("hand-simple").
std::string_view to_string(ScorerKind kind);
/// @throws Error "unknown scorer '<name>' (expected …)", listing every name.
ScorerKind scorer_kind_from_string(std::string_view name);
/// The names of the scorer kinds, in enum order.
std::span<const std::string_view> scorer_kind_names();

/// Ranks the afterstates of the feasible actions from one state.
class Scorer {
 public:
  virtual ~Scorer() = default;
  /// Higher is better. `from` is the state before the step, `t` one feasible action's result.
  double score(const State& from, const Transition& t) const { return do_score(from, t); }
  /// The scorer's name as used on the command line (scorer_kind_names()).
  std::string_view name() const { return do_name(); }

 protected:
  /// What score() returns: the subclass's ranking of `t` from `from`,
  /// higher is better; only the order among one state's actions matters.
  virtual double do_score(const State& from, const Transition& t) const = 0;
  /// What name() returns: one of scorer_kind_names().
  virtual std::string_view do_name() const = 0;
};

/// How a learned value turns into a choice.
enum class PolicyTarget : std::uint8_t {
  kAfterstate,  ///< "afterstate": argmax r(s,a) + γ·V̂(s') (terminal V̂ = 0)
  kValueOnly,   ///< "value-only": the report's argmax V̂(s')
};
/// The target's name, as in weights files ("afterstate").
std::string_view to_string(PolicyTarget target);
/// @throws Error naming the unknown target.
PolicyTarget policy_target_from_string(std::string_view name);

/// The TD(0)-learned value. Holds a reference: the value must outlive it.
class LearnedScorer final : public Scorer {
 public:
  /// With the afterstate target a stable afterstate's value is floored at
  /// `value_floor` (the fall reward by default): a linear value that
  /// extrapolates below what falling at once would cost must not make a
  /// known fall look better than a stable step. The value-only target (the
  /// report's argmax V(s')) is left as it is.
  LearnedScorer(const ValueFunction& value, double gamma, PolicyTarget target,
                double value_floor = RewardOptions{}.fall_reward);

 protected:
  double do_score(const State& from, const Transition& t) const override;
  std::string_view do_name() const override { return to_string(ScorerKind::kLearned); }

 private:
  const ValueFunction& value_;
  double gamma_;
  PolicyTarget target_;
  double value_floor_;
};

/// W = 0: the immediate reward only (no learning).
class ZeroScorer final : public Scorer {
 protected:
  double do_score(const State& from, const Transition& t) const override;
  std::string_view do_name() const override { return to_string(ScorerKind::kZero); }
};

/// The weights of the hand-tuned footstep cost (higher score is better).
/// The defaults are the cost without terrain terms (`hand-simple`, and the
/// report reproduction's hand-tuned strategy); terrain_hand_weights() adds
/// the terrain terms (`hand`).
struct HandTunedWeights {
  double margin{10.0};     ///< per metre of stability margin of the next triangle
  double progress{2.0};    ///< per metre of COM progress along the path
  double direction{10.0};  ///< per unit of e1 [m] + e2 [rad]
  double stance{3.0};      ///< per metre of mean foot distance from under its hip
  double fall{-100.0};     ///< added on a fall
  // Terrain terms, all read at the foot just placed (zero: no such term).
  double slope{0.0};        ///< per radian of ground slope under it (subtracted)
  double roughness{0.0};    ///< per metre of ground roughness under it (subtracted)
  double edge{0.0};         ///< per metre of edge distance under it, up to edge_cap_m (added)
  double edge_cap_m{0.0};   ///< edge distance beyond which a foothold counts as far [m]
  double step_height{0.0};  ///< per unit of |Δz| / max_step_height_m of the step (subtracted)
  double reach_slack{0.0};  ///< per unit of reach slack of the stance (added)

  /// @throws Error naming the first field that is not finite, or a terrain
  /// weight or edge_cap_m below zero.
  void validate() const;
};

/// The terrain-aware weights of the `hand` scorer, chosen by the sweep on
/// the validation suite (docs/learning.md: the command and the table).
HandTunedWeights terrain_hand_weights();

/// A classic engineered footstep cost: margin, progress, direction errors and
/// a stance term (each foot's horizontal distance from under its hip), which
/// keeps a progress-seeking scorer from outrunning its reach; with terrain
/// weights, also the slope, roughness and edge distance under the foot just
/// placed, the height of its step and the stance's reach slack.
class HandTunedScorer final : public Scorer {
 public:
  /// `kind` is the name it answers to: kHandSimple (default weights) or kHand.
  /// @throws Error when the weights are invalid or `kind` is not a hand kind.
  HandTunedScorer(const RobotModel& robot, HandTunedWeights weights = {},
                  ScorerKind kind = ScorerKind::kHandSimple);

 protected:
  double do_score(const State& from, const Transition& t) const override;
  std::string_view do_name() const override { return to_string(kind_); }

 private:
  RobotModel robot_;
  HandTunedWeights w_;
  ScorerKind kind_;
};

/// Every feasible action scores the same: the policy's seeded tie-break
/// then picks uniformly among them.
class RandomScorer final : public Scorer {
 protected:
  double do_score(const State&, const Transition&) const override { return 0.0; }
  std::string_view do_name() const override { return to_string(ScorerKind::kRandom); }
};

/// The one scorer factory. kLearned holds `weights` (shared, so the scorer
/// stays valid when the caller lets them go); kHand and kHandSimple are tuned
/// for `robot`.
/// @throws Error for kLearned without weights.
[[nodiscard]] std::shared_ptr<const Scorer> make_scorer(ScorerKind kind,
                                                        std::shared_ptr<const WeightsFile> weights,
                                                        const RobotModel& robot);

}  // namespace footfall
