#include "footfall/learning/features.hpp"

#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {

constexpr NameTable<FeatureSet, 2> kTable{"feature set", {"seed35", "seed23"}};
constexpr std::array<const char*, 3> kAxes{"x", "y", "z"};
constexpr std::array<const char*, 3> kJoints{"abduction", "flexion", "knee"};

bool has_joints(FeatureSet set) { return set == FeatureSet::kSeed35; }

/// Index of the first feature after the joint block.
int tail_start(FeatureSet set) { return has_joints(set) ? 29 : 17; }

}  // namespace

std::string_view to_string(FeatureSet set) { return kTable.name(set); }
FeatureSet feature_set_from_string(std::string_view name) { return kTable.parse(name); }
std::span<const std::string_view> feature_set_names() { return kTable.all(); }

int feature_dimension(FeatureSet set) { return tail_start(set) + 6; }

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
  return FeatureKind::kOneHot;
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
  }
  return "?";
}

void compute_features(FeatureSet set, const State& s, FeatureVector& out) {
  out.resize(feature_dimension(set));
  const BodyPose& body = s.stance.body;
  out[0] = 1.0 - std::cos(body.roll_rad);
  out[1] = 1.0 - std::cos(body.pitch_rad);
  out[2] = 1.0 - std::cos(s.yaw_error_rad);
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
}

}  // namespace footfall
