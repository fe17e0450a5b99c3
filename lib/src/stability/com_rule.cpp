#include "footfall/stability/com_rule.hpp"

#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"
#include "footfall/stability/support_triangle.hpp"

namespace footfall {

namespace {
constexpr NameTable<ComRule, 4> kTable{"COM rule", {"fixed", "centroid", "incentre", "refine"}};
}  // namespace

std::string_view to_string(ComRule value) { return kTable.name(value); }
ComRule com_rule_from_string(std::string_view name) { return kTable.parse(name); }
std::span<const std::string_view> com_rule_names() { return kTable.all(); }

Eigen::Vector2d com_target(ComRule rule, const std::array<Eigen::Vector3d, 4>& p_WF, Leg next_leg,
                           const Eigen::Vector2d& com_xy, const Eigen::Vector2d& heading,
                           const ComRuleOptions& options) {
  switch (rule) {
    case ComRule::kFixed:
      return com_xy + options.fixed_step_m * heading;
    case ComRule::kCentroid: {
      const auto t = support_triangle(p_WF, next_leg);
      return triangle_centroid(t[0], t[1], t[2]);
    }
    case ComRule::kIncentre:
    case ComRule::kRefine: {
      const auto t = support_triangle(p_WF, next_leg);
      return triangle_incentre(t[0], t[1], t[2]);
    }
  }
  return com_xy;
}

}  // namespace footfall
