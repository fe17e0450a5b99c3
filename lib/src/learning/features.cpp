#include "footfall/learning/features.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {

constexpr NameTable<FeatureSet, 3> kTable{"feature set", {"seed35", "seed23", "terrain39"}};
constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
constexpr std::array<const char*, 3> kJoints{"abduction", "flexion", "knee"};
constexpr std::array<const char*, 3> kGround{"slope", "roughness", "edge_distance"};
constexpr int kSeedTail = 6;       // area, COM height, one-hot ×4
constexpr int kTerrainExtra = 16;  // bias, margin, reach slack, 3 × 4 ground, step height

bool has_joints(FeatureSet set) { return set == FeatureSet::kSeed35; }

/// Index of the first feature after the joint block.
int tail_start(FeatureSet set) { return has_joints(set) ? 29 : 17; }

/// 1 − cos x; exactly 0 for x = ±0 (cos ±0 = 1) without the call: a level body.
double one_minus_cos(double x) { return x == 0.0 ? 0.0 : 1.0 - std::cos(x); }

}  // namespace

std::string_view to_string(FeatureSet set) { return kTable.name(set); }
FeatureSet feature_set_from_string(std::string_view name) { return kTable.parse(name); }
std::span<const std::string_view> feature_set_names() { return kTable.all(); }

int feature_dimension(FeatureSet set) {
  return tail_start(set) + kSeedTail + (set == FeatureSet::kTerrain39 ? kTerrainExtra : 0);
}

FeatureKind feature_kind(FeatureSet set, int i) {
  FOOTFALL_CHECK(i >= 0 && i < feature_dimension(set), i);
  if (i < 3) return FeatureKind::kOrientation;
  if (i == 3) return FeatureKind::kPathDistance;
  if (i == 4) return FeatureKind::kPathAngle;
  if (i < 17) return FeatureKind::kPosition;
  const int t = tail_start(set);
  if (i < t) return FeatureKind::kJointAngle;
  if (i == t) return FeatureKind::kArea;
  if (i == t + 1) return FeatureKind::kHeight;
  if (i < t + kSeedTail) return FeatureKind::kOneHot;
  const int e = i - t - kSeedTail;  // terrain39's extras
  if (e == 0) return FeatureKind::kBias;
  if (e == 1) return FeatureKind::kMargin;
  if (e == 2) return FeatureKind::kReachSlack;
  if (e == kTerrainExtra - 1) return FeatureKind::kStepHeight;
  static constexpr std::array<FeatureKind, 3> kGroundKinds{
      FeatureKind::kSlope, FeatureKind::kRoughness, FeatureKind::kEdgeDistance};
  return kGroundKinds[(e - 3) % 3];
}

std::string feature_name(FeatureSet set, int i) {
  static constexpr std::array<const char*, 3> kOrientation{"roll", "pitch", "yaw_error"};
  switch (feature_kind(set, i)) {
    case FeatureKind::kOrientation:
      return std::string("one_minus_cos_") + kOrientation[i];
    case FeatureKind::kPathDistance:
      return "e1";
    case FeatureKind::kPathAngle:
      return "e2";
    case FeatureKind::kPosition:
      return "foot_" + std::string(to_string(kLegs[(i - 5) / 3])) + "_" + kAxes[(i - 5) % 3];
    case FeatureKind::kJointAngle:
      return "joint_" + std::string(to_string(kLegs[(i - 17) / 3])) + "_" + kJoints[(i - 17) % 3];
    case FeatureKind::kArea:
      return "support_area";
    case FeatureKind::kHeight:
      return "com_height";
    case FeatureKind::kOneHot:
      return "next_" + std::string(to_string(kLegs[i - tail_start(set) - 2]));
    case FeatureKind::kBias:
      return "bias";
    case FeatureKind::kMargin:
      return "margin";
    case FeatureKind::kReachSlack:
      return "reach_slack";
    case FeatureKind::kStepHeight:
      return "step_dz";
    case FeatureKind::kSlope:
    case FeatureKind::kRoughness:
    case FeatureKind::kEdgeDistance: {
      const int e = i - tail_start(set) - kSeedTail - 3;
      return std::string(kGround[e % 3]) + "_" + std::string(to_string(kLegs[e / 3]));
    }
  }
  return "?";
}

void compute_features(FeatureSet set, const State& s, FeatureVector& out) {
  out.resize(feature_dimension(set));
  const BodyPose& body = s.stance.body;
  out[0] = one_minus_cos(body.roll_rad);
  out[1] = one_minus_cos(body.pitch_rad);
  out[2] = one_minus_cos(s.yaw_error_rad);
  out[3] = s.e1_m;
  out[4] = s.e2_rad;
  double mean_z = 0.0;
  for (Leg leg : kLegs) {
    out.segment<3>(5 + 3 * index(leg)) = foot_B(s.stance, s.R_WB, leg);
    mean_z += 0.25 * s.stance.foot(leg).z();
  }
  int k = 17;
  if (has_joints(set)) {
    for (Leg leg : kLegs) out.segment<3>(17 + 3 * index(leg)) = s.q[index(leg)];
    k = 29;
  }
  out[k] = s.support.area_m2;
  out[k + 1] = body.p_WB.z() - mean_z;
  for (Leg leg : kLegs) out[k + 2 + index(leg)] = (leg == s.stance.next_leg) ? 1.0 : 0.0;
  if (set != FeatureSet::kTerrain39) return;
  k += kSeedTail;
  out[k] = 1.0;
  out[k + 1] = s.support.margin_m;
  out[k + 2] = s.reach_slack;
  for (Leg leg : kLegs) {
    const FootGround& g = s.ground[index(leg)];
    const int j = k + 3 + 3 * index(leg);
    out[j] = g.slope_rad;
    out[j + 1] = g.roughness_m;
    out[j + 2] = std::min(static_cast<double>(g.edge_distance_m), kEdgeFeatureCap_m);
  }
  out[k + kTerrainExtra - 1] = s.step_dz_m;
}

}  // namespace footfall
