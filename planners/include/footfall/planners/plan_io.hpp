#pragma once
/// @file
/// Plan I/O: versioned JSON ("footfall.plan" v1) whose top level holds
/// `status` and `message`.

#include <string>

#include "footfall/planners/plan_export.hpp"
#include "footfall/planners/plan_request.hpp"

namespace footfall::planners {

/// The plan and the request that made it as JSON text.
[[nodiscard]] std::string plan_to_json(const PlanResult& plan, const PlanRequest& request);
/// The plan as text in `format`: plan_to_json, plan_to_ihmc_steps (with
/// `timing`) or plan_to_footstep_csv.
[[nodiscard]] std::string plan_text(PlanFormat format, const PlanResult& plan,
                                    const PlanRequest& request, const StepTiming& timing = {});
/// Writes plan_text atomically (a temporary file, then a rename).
/// @throws Error naming the path, or from StepTiming::validate.
void save_plan(const std::string& path, const PlanResult& plan, const PlanRequest& request,
               PlanFormat format = PlanFormat::kFootfall, const StepTiming& timing = {});

}  // namespace footfall::planners
