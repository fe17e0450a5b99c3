#include "footfall/learning/value_function.hpp"

#include <string>

#include "footfall/error.hpp"

namespace footfall {

ValueFunction::ValueFunction(FeatureSet set, FeatureScaling scaling, Eigen::VectorXd weights)
    : set_(set), scaling_(std::move(scaling)), weights_(std::move(weights)) {
  const auto n = static_cast<Eigen::Index>(feature_dimension(set_));
  const std::string name(to_string(set_));
  if (weights_.size() != n || scaling_.centre.size() != n || scaling_.scale.size() != n)
    throw Error("value function: feature set " + name + " has dimension " + std::to_string(n) +
                ", got " + std::to_string(weights_.size()) + " weights, " +
                std::to_string(scaling_.centre.size()) + " centres, " +
                std::to_string(scaling_.scale.size()) + " scales");
  if (!weights_.allFinite()) throw Error("value function: a weight is not finite");
  if (!scaling_.centre.allFinite() || !scaling_.scale.allFinite() ||
      (scaling_.scale.array() <= 0.0).any())
    throw Error("value function: a centre or scale is not finite, or a scale is not positive");
}

ValueFunction ValueFunction::zero(FeatureSet set, Scaling mode, const RobotModel& robot) {
  return ValueFunction(set, make_scaling(mode, set, robot),
                       Eigen::VectorXd::Zero(feature_dimension(set)));
}

void ValueFunction::features(const State& s, FeatureVector& out) const {
  compute_features(set_, s, out);
  scaling_.apply(out);
}

double ValueFunction::value(const State& s) const {
  FeatureVector phi;
  features(s, phi);
  return value(phi);
}

}  // namespace footfall
