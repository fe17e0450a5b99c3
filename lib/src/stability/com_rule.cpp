#include "footfall/stability/com_rule.hpp"

#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/stability/support_triangle.hpp"

namespace footfall {

namespace {
constexpr std::array<std::string_view, 3> kNames{"fixed", "centroid", "incentre"};
}

std::string_view to_string(ComRule rule) { return kNames[static_cast<std::size_t>(rule)]; }

ComRule com_rule_from_string(std::string_view name) {
  for (std::size_t i = 0; i < kNames.size(); ++i)
    if (name == kNames[i]) return static_cast<ComRule>(i);
  throw Error("unknown COM rule '" + std::string(name) +
              "' (expected fixed, centroid or incentre)");
}

std::span<const std::string_view> com_rule_names() { return kNames; }

Eigen::Vector2d com_target(ComRule rule, const std::array<Eigen::Vector3d, 4>& p_WF, Leg next_leg,
                           const Eigen::Vector2d& com_xy, double yaw_rad,
                           const ComRuleOptions& options) {
  switch (rule) {
    case ComRule::kFixed:
      return com_xy + options.fixed_step_m * Eigen::Vector2d(std::cos(yaw_rad), std::sin(yaw_rad));
    case ComRule::kCentroid: {
      const auto t = support_triangle(p_WF, next_leg);
      return triangle_centroid(t[0], t[1], t[2]);
    }
    case ComRule::kIncentre: {
      const auto t = support_triangle(p_WF, next_leg);
      return triangle_incentre(t[0], t[1], t[2]);
    }
  }
  return com_xy;
}

}  // namespace footfall
