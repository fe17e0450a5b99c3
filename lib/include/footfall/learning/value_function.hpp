#pragma once
/// @file
/// The linear value V̂(s) = Wᵀ φ(s) (report eq. 1) over scaled features.

#include <Eigen/Core>

#include "footfall/learning/feature_scaling.hpp"
#include "footfall/learning/features.hpp"
#include "footfall/learning/state.hpp"

namespace footfall {

/// A feature set, its scaling and one weight per feature: the value a
/// learned scorer ranks afterstates by.
class ValueFunction {
 public:
  /// @throws Error when the scaling or weights do not match the set's
  /// dimension, or a value is not finite, or a scale is not positive.
  ValueFunction(FeatureSet set, FeatureScaling scaling, Eigen::VectorXd weights);

  /// W = 0 over `set` with the given scaling.
  static ValueFunction zero(FeatureSet set, Scaling mode, const RobotModel& robot);

  /// Scaled φ(s), the vector the weights multiply.
  void features(const State& s, FeatureVector& out) const;
  /// V̂(s) = Wᵀ φ(s).
  double value(const State& s) const;
  /// Wᵀ φ for an already computed feature vector.
  double value(const FeatureVector& phi) const { return weights_.dot(phi); }

  /// The feature set φ is computed with.
  FeatureSet feature_set() const { return set_; }
  /// The centre and scale applied to the raw features.
  const FeatureScaling& scaling() const { return scaling_; }
  /// W, one weight per feature.
  const Eigen::VectorXd& weights() const { return weights_; }
  /// W, for the TD(0) update to change in place (its size must stay).
  Eigen::VectorXd& weights() { return weights_; }

 private:
  FeatureSet set_;
  FeatureScaling scaling_;
  Eigen::VectorXd weights_;
};

}  // namespace footfall
