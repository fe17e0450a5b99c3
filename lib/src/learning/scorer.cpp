#include "footfall/learning/scorer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>

#include "footfall/error.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {
constexpr NameTable<PolicyTarget, 2> kTargets{"policy target", {"afterstate", "value-only"}};
constexpr NameTable<ScorerKind, 5> kScorerKinds{
    "scorer", {"learned", "hand", "zero", "random", "hand-simple"}};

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
      return std::make_shared<HandTunedScorer>(robot, terrain_hand_weights(), kind);
    case ScorerKind::kHandSimple:
      return std::make_shared<HandTunedScorer>(robot, HandTunedWeights{}, kind);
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

void HandTunedWeights::validate() const {
  const std::pair<const char*, double> all[] = {{"margin", margin},
                                                {"progress", progress},
                                                {"direction", direction},
                                                {"stance", stance},
                                                {"fall", fall}};
  for (const auto& [name, v] : all)
    if (!std::isfinite(v)) throw Error(std::string("hand weights: ") + name + " is not finite");
  const std::pair<const char*, double> terrain[] = {
      {"slope", slope},           {"roughness", roughness},     {"edge", edge},
      {"edge_cap_m", edge_cap_m}, {"step_height", step_height}, {"reach_slack", reach_slack}};
  for (const auto& [name, v] : terrain)
    if (!std::isfinite(v) || v < 0.0)
      throw Error(std::string("hand weights: ") + name + " must be finite and >= 0");
}

HandTunedWeights terrain_hand_weights() {
  // Stage 2's "edge 5 + reach slack 1 + roughness 20" of benchmarks/hand_sweep.cpp;
  // slope and step height made the validation suite worse at every weight tried.
  HandTunedWeights w;
  w.roughness = 20.0;
  w.edge = 5.0;
  w.edge_cap_m = 0.08;
  w.reach_slack = 1.0;
  return w;
}

HandTunedScorer::HandTunedScorer(const RobotModel& robot, HandTunedWeights weights, ScorerKind kind)
    : robot_(robot), w_(weights), kind_(kind) {
  w_.validate();
  if (kind != ScorerKind::kHand && kind != ScorerKind::kHandSimple)
    throw Error("HandTunedScorer: kind '" + std::string(to_string(kind)) +
                "' is not a hand-tuned scorer");
}

double HandTunedScorer::do_score(const State& from, const Transition& t) const {
  const State& s = t.next;
  double stance = 0.0;
  for (Leg leg : kLegs) {
    stance += 0.25 * (foot_B(s.stance, s.R_WB, leg).head<2>() - robot_.hip_B(leg)).norm();
  }
  const double progress = s.path.arclength_m - from.path.arclength_m;
  double score = w_.margin * s.support.margin_m + w_.progress * progress -
                 w_.direction * (s.e1_m + s.e2_rad) - w_.stance * stance;
  // The foot just placed is the one `from` lifted.
  const FootGround& g = s.ground[index(from.stance.next_leg)];
  score += -w_.slope * g.slope_rad - w_.roughness * g.roughness_m +
           w_.edge * std::min(static_cast<double>(g.edge_distance_m), w_.edge_cap_m) -
           w_.step_height * std::abs(s.step_dz_m) / robot_.max_step_height_m +
           w_.reach_slack * s.reach_slack;
  if (t.outcome == StepOutcome::kFall) score += w_.fall;
  return score;
}

}  // namespace footfall
