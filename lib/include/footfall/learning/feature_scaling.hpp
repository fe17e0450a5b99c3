#pragma once
/// @file
/// Centring and scaling of features before they meet the weights (DESIGN.md §2).
/// Raw features make TD(0) worse than no learning: a foot coordinate and a
/// one-hot differ by orders of magnitude, and α·‖φ‖² decides stability.

#include <Eigen/Core>
#include <span>
#include <string_view>

#include "footfall/learning/features.hpp"
#include "footfall/model/robot_model.hpp"

namespace footfall {

/// Whether features are used raw or centred and scaled.
enum class Scaling : std::uint8_t {
  kRaw,     ///< "raw": φ as computed (the report)
  kScaled,  ///< "scaled": (φ − φ_nominal) / unit, per feature
};

/// The mode's name, as accepted by scaling_from_string ("scaled").
std::string_view to_string(Scaling scaling);
/// @throws Error naming the unknown mode.
Scaling scaling_from_string(std::string_view name);
/// Every mode's name, in the enum's order, for help texts.
std::span<const std::string_view> scaling_names();

/// Per-feature centre and scale: φ_scaled = (φ − centre) / scale.
struct FeatureScaling {
  Scaling mode{Scaling::kScaled};  ///< the mode the centre and scale were made for
  Eigen::VectorXd centre;          ///< subtracted from each raw feature, in the feature's unit
  Eigen::VectorXd scale;           ///< each centred feature is divided by this (positive)

  /// Scales `phi` in place; its size must match centre and scale.
  void apply(FeatureVector& phi) const { phi = (phi - centre).cwiseQuotient(scale); }
};

/// The unit a feature kind is divided by. For the small robot: positions, e1
/// and height 0.3 m, angles (e2, joints) 1.5 rad, area 0.03 m²; 1 − cos and the
/// one-hot are left as they are. Lengths scale with the robot's leg length.
double feature_unit(FeatureKind kind, const RobotModel& robot);

/// Centre = φ of the nominal stance (feet under the hips, COM at the centre,
/// on a straight path); the one-hot block is not centred (it acts as a per-leg
/// bias). Raw scaling is centre 0, scale 1.
FeatureScaling make_scaling(Scaling mode, FeatureSet set, const RobotModel& robot);

}  // namespace footfall
