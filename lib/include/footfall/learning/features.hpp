#pragma once
/// @file
/// State features φ(s) (report §3.2.1, DESIGN.md §2), by named, versioned set.

#include <Eigen/Core>
#include <span>
#include <string>
#include <string_view>

#include "footfall/learning/state.hpp"

namespace footfall {

/// Named feature sets.
enum class FeatureSet : std::uint8_t {
  kSeed35,  ///< "seed35": the report's 35 features, in its order
  kSeed23,  ///< "seed23": seed35 without the 12 joint angles
  /// "terrain39": seed23, then a bias, the margin, the reach slack, slope,
  /// roughness and edge distance under each foot, and the last step's height
  /// change (DESIGN.md §2's extended set, for walking on terrain)
  kTerrain39,
};

/// The set's name, as accepted by feature_set_from_string ("terrain39").
std::string_view to_string(FeatureSet set);
/// @throws Error naming the unknown set.
FeatureSet feature_set_from_string(std::string_view name);
/// Every set's name, in the enum's order, for help texts.
std::span<const std::string_view> feature_set_names();

/// Edge distances above this read as "far from any edge" [m].
inline constexpr double kEdgeFeatureCap_m = 0.1;

/// Largest feature dimension, so feature vectors live on the stack.
inline constexpr int kMaxFeatures = 64;
/// φ(s): a column vector of at most kMaxFeatures entries, without heap allocation.
using FeatureVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxFeatures, 1>;

/// Number of features in `set`.
int feature_dimension(FeatureSet set);

/// What a feature measures, so that scaling can pick its unit.
enum class FeatureKind : std::uint8_t {
  kOrientation,   ///< 1 − cos(angle)
  kPathDistance,  ///< e1 [m]
  kPathAngle,     ///< e2 [rad]
  kPosition,      ///< foot coordinate in the body frame [m]
  kJointAngle,    ///< [rad]
  kArea,          ///< support-triangle area [m²]
  kHeight,        ///< COM height above the mean foot height [m]
  kOneHot,        ///< which leg lifts next
  kBias,          ///< the constant 1
  kMargin,        ///< support-triangle stability margin [m]
  kReachSlack,    ///< min over legs of 1 − |hip→foot| / leg length
  kSlope,         ///< ground slope under a foot [rad]
  kRoughness,     ///< ground roughness under a foot [m]
  kEdgeDistance,  ///< distance from a foot to the nearest edge, capped at 0.1 m [m]
  kStepHeight,    ///< height change of the foot placed last [m]
};

/// Name ("foot_LF_x") and kind of feature `i` of `set`.
std::string feature_name(FeatureSet set, int i);
/// The kind of feature `i` of `set`. @throws Error when `i` is outside the set.
FeatureKind feature_kind(FeatureSet set, int i);

/// Raw (unscaled) φ(s) of `set`, written into `out` (resized, no heap).
///  0–2  1 − cos(roll), 1 − cos(pitch), 1 − cos(yaw error)
///  3–4  e1, e2
///  5–16 feet x, y, z of legs 1–4 (LF, RF, LH, RH) in the body frame
/// 17–28 joint angles of legs 1–4 (abduction, flexion, knee)  [seed35 only]
///  then support-triangle area, COM height, one-hot of the next leg (1–4);
///  terrain39 continues with bias, margin, reach slack, (slope, roughness,
///  edge distance) of legs 1–4 and the last step's height change.
void compute_features(FeatureSet set, const State& s, FeatureVector& out);

}  // namespace footfall
