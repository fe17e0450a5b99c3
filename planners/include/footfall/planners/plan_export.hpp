#pragma once
/// @file
/// A plan in other tools' formats: IHMC's quadruped timed-step list (the
/// JSON of `controller_msgs::msg::dds_::QuadrupedTimedStepListMessage_`, as
/// IHMC's JSON serializer writes it) and a plain CSV of the footsteps.

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "footfall/planners/plan_request.hpp"

namespace footfall::planners {

/// The files a plan can be written as: `footfall` (plan_to_json, with the
/// request, COM track and margins), `ihmc` (plan_to_ihmc_steps) or `csv`
/// (plan_to_footstep_csv).
enum class PlanFormat : std::uint8_t { kFootfall, kIhmc, kCsv };
/// The format's name, as accepted by plan_format_from_string ("ihmc").
std::string_view to_string(PlanFormat format);
/// @throws Error "unknown plan format '<name>' (expected footfall, ihmc or csv)".
PlanFormat plan_format_from_string(std::string_view name);
/// The names of the plan formats, in enum order.
std::span<const std::string_view> plan_format_names();

/// When the exported steps happen. footfall plans where the feet go and the
/// COM between steps, not when: a crawl gait in which each swing follows a
/// COM shift over the three feet that stay down.
struct StepTiming {
  double shift_s{0.4};  ///< the COM shift before each swing [s]
  double swing_s{0.6};  ///< a foot's swing [s]
  /// IHMC's `ground_clearance`, the swing height [m]; negative: the controller's default.
  double ground_clearance_m{-1.0};
  /// @throws Error naming a time that is not positive and finite, or a clearance that is not
  /// finite.
  void validate() const;
};

/// The steps after the start stance as IHMC's QuadrupedTimedStepListMessage:
/// one `quadruped_step_list` entry per step, `robot_quadrant` FRONT_LEFT 0,
/// FRONT_RIGHT 1, HIND_RIGHT 2, HIND_LEFT 3 (footfall's LF, RF, RH, LH),
/// `goal_position` in the map frame (IHMC's world frame: x forward, z up,
/// metres), and the swing's `time_interval` relative to the message's
/// arrival (`is_expressed_in_absolute_time` false): step k (1-based) swings
/// over [(k − 1)·T + shift_s, k·T] with T = shift_s + swing_s.
/// @throws Error from StepTiming::validate.
[[nodiscard]] std::string plan_to_ihmc_steps(const PlanResult& plan, const StepTiming& timing = {});

/// Every footstep, the start stance first (step 0), one row each:
/// step_index, leg, x, y, z, normal_x, normal_y, normal_z (map frame, metres).
[[nodiscard]] std::string plan_to_footstep_csv(const PlanResult& plan);

}  // namespace footfall::planners
