#include "footfall/learning/feature_scaling.hpp"

#include <array>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {
constexpr NameTable<Scaling, 2> kTable{"feature scaling", {"raw", "scaled"}};
}  // namespace

std::string_view to_string(Scaling value) { return kTable.name(value); }
Scaling scaling_from_string(std::string_view name) { return kTable.parse(name); }
std::span<const std::string_view> scaling_names() { return kTable.all(); }

double feature_unit(FeatureKind kind, const RobotModel& robot) {
  // DESIGN.md's units for the small robot (0.3 m, 1.5 rad, 0.03 m²), with
  // lengths scaled by leg length so that a larger robot sees the same numbers.
  const double length = 0.3 * robot.leg_length_m() / 0.32;
  switch (kind) {
    case FeatureKind::kOrientation:
      return 1.0;  // 1 − cos: dimensionless, in [0, 2]
    case FeatureKind::kPathDistance:
      return length;
    case FeatureKind::kPathAngle:
      return 1.5;
    case FeatureKind::kPosition:
      return length;
    case FeatureKind::kJointAngle:
      return 1.5;
    case FeatureKind::kArea:
      return length * length / 3.0;
    case FeatureKind::kHeight:
      return length;
    case FeatureKind::kOneHot:
    case FeatureKind::kBias:
      return 1.0;
    case FeatureKind::kMargin:
      return 0.1 * length;  // 3 cm for the small robot
    case FeatureKind::kReachSlack:
      return 0.3;
    case FeatureKind::kSlope:
      return 0.3;  // ≈ 17°
    case FeatureKind::kRoughness:
      return 0.01 * length / 0.3;
    case FeatureKind::kEdgeDistance:
      return kEdgeFeatureCap_m;
    case FeatureKind::kStepHeight:
      return 0.2 * length;
  }
  return 1.0;
}

FeatureScaling make_scaling(Scaling mode, FeatureSet set, const RobotModel& robot) {
  const int n = feature_dimension(set);
  FeatureScaling s{mode, Eigen::VectorXd::Zero(n), Eigen::VectorXd::Ones(n)};
  if (mode == Scaling::kRaw) return s;
  const Stance nominal = nominal_stance(robot, Eigen::Vector2d::Zero(), 0.0, 0.0, Leg::kLH);
  const ReferencePath path = ReferencePath::straight(Eigen::Vector2d::Zero(), 0.0, 1.0);
  const auto state = make_state(robot, path, nominal);
  if (!state) throw Error("robot model '" + robot.name + "': cannot stand with feet under hips");
  FeatureVector phi;
  compute_features(set, *state, phi);
  for (int i = 0; i < n; ++i) {
    const FeatureKind kind = feature_kind(set, i);
    const bool uncentred = kind == FeatureKind::kOneHot || kind == FeatureKind::kBias;
    s.centre[i] = uncentred ? 0.0 : phi[i];
    s.scale[i] = feature_unit(kind, robot);
  }
  return s;
}

}  // namespace footfall
