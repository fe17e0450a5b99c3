#include "footfall/learning/scorer.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {
constexpr NameTable<PolicyTarget, 2> kTargets{"policy target", {"afterstate", "value-only"}};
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
