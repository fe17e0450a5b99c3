#pragma once
/// @file
/// Where the COM moves between steps, with all four feet down (DESIGN.md §2).

#include <Eigen/Core>
#include <array>
#include <span>
#include <string_view>

#include "footfall/model/leg.hpp"

namespace footfall {

/// COM shift rules, selectable by name.
enum class ComRule : std::uint8_t {
  kFixed,     ///< "fixed": the report's +1 cm forward along the heading each step
  kCentroid,  ///< "centroid": to the centroid of the next support triangle
  kIncentre,  ///< "incentre": to the incentre of the next support triangle
  kRefine,    ///< "refine": NLopt max–min over the next two triangles (com_refine.hpp)
};

/// The rule's name, as accepted by com_rule_from_string ("incentre").
std::string_view to_string(ComRule rule);
/// @throws Error naming the unknown rule and the known ones.
ComRule com_rule_from_string(std::string_view name);
/// Every rule's name, in the enum's order, for help texts.
std::span<const std::string_view> com_rule_names();

/// The parameters of the COM rules that have any.
struct ComRuleOptions {
  double fixed_step_m{0.01};  ///< forward shift of the `fixed` rule [m]
};

/// The point (x-y in W) a rule moves the COM to, before any reach fallback.
/// For `refine` this is its screening target, the incentre; the refined point
/// itself needs the robot and comes from refine_com (StepModel does both).
/// @param rule the rule to apply; @param p_WF feet after the foot has landed;
/// @param next_leg the leg that lifts next; @param com_xy current COM;
/// @param heading unit vector (cos yaw, sin yaw); @param options the rules'
/// parameters (only `fixed` reads them).
Eigen::Vector2d com_target(ComRule rule, const std::array<Eigen::Vector3d, 4>& p_WF, Leg next_leg,
                           const Eigen::Vector2d& com_xy, const Eigen::Vector2d& heading,
                           const ComRuleOptions& options);

}  // namespace footfall
