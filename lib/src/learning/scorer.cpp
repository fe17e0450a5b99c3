#include "footfall/learning/scorer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {
constexpr NameTable<PolicyTarget, 2> kTargets{"policy target", {"afterstate", "value-only"}};
constexpr NameTable<ScorerKind, 4> kScorerKinds{"scorer", {"learned", "hand", "zero", "random"}};

/// The learned scorer holding its weights.
class OwningLearnedScorer final : public Scorer {
 public:
  explicit OwningLearnedScorer(std::shared_ptr<const WeightsFile> w)
      : weights_(std::move(w)), inner_(learned_scorer(*weights_)) {}

 protected:
  double do_score(const State& from, const Transition& t) const override {
    return inner_.score(from, t);
  }
  std::string_view do_name() const override { return inner_.name(); }

 private:
  std::shared_ptr<const WeightsFile> weights_;
  LearnedScorer inner_;
};

}  // namespace

std::string_view to_string(ScorerKind kind) { return kScorerKinds.name(kind); }
ScorerKind scorer_kind_from_string(std::string_view name) { return kScorerKinds.parse(name); }
std::span<const std::string_view> scorer_kind_names() { return kScorerKinds.all(); }

std::shared_ptr<const Scorer> make_scorer(ScorerKind kind,
                                          std::shared_ptr<const WeightsFile> weights,
                                          const RobotModel& robot) {
  switch (kind) {
    case ScorerKind::kLearned:
      if (!weights) throw Error("scorer '" + std::string(to_string(kind)) + "' needs weights");
      return std::make_shared<OwningLearnedScorer>(std::move(weights));
    case ScorerKind::kHand:
      return std::make_shared<HandTunedScorer>(robot);
    case ScorerKind::kZero:
      return std::make_shared<ZeroScorer>();
    case ScorerKind::kRandom:
      return std::make_shared<RandomScorer>();
  }
  throw Error("make_scorer: not a scorer kind");
}

std::string_view to_string(PolicyTarget target) { return kTargets.name(target); }
PolicyTarget policy_target_from_string(std::string_view name) { return kTargets.parse(name); }

LearnedScorer::LearnedScorer(const ValueFunction& value, double gamma, PolicyTarget target,
                             double value_floor)
    : value_(value), gamma_(gamma), target_(target), value_floor_(value_floor) {
  FOOTFALL_CHECK(gamma >= 0.0 && gamma <= 1.0, gamma);
  FOOTFALL_CHECK(!std::isnan(value_floor), value_floor);
}

double LearnedScorer::do_score(const State& /*from*/, const Transition& t) const {
  if (target_ == PolicyTarget::kValueOnly) return value_.value(t.next);
  if (t.outcome == StepOutcome::kFall) return t.reward;
  return t.reward + gamma_ * std::max(value_.value(t.next), value_floor_);
}

double ZeroScorer::do_score(const State& /*from*/, const Transition& t) const { return t.reward; }

HandTunedScorer::HandTunedScorer(const RobotModel& robot, HandTunedWeights weights)
    : robot_(robot), w_(weights) {}

double HandTunedScorer::do_score(const State& from, const Transition& t) const {
  const State& s = t.next;
  double stance = 0.0;
  for (Leg leg : kLegs) {
    stance += 0.25 * (foot_B(s.stance, s.R_WB, leg).head<2>() - robot_.hip_B(leg)).norm();
  }
  const double progress = s.path.arclength_m - from.path.arclength_m;
  double score = w_.margin * s.support.margin_m + w_.progress * progress -
                 w_.direction * (s.e1_m + s.e2_rad) - w_.stance * stance;
  if (t.outcome == StepOutcome::kFall) score += w_.fall;
  return score;
}

}  // namespace footfall
