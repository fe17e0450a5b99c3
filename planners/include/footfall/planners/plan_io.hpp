#pragma once
/// @file
/// Plan I/O: versioned JSON ("footfall.plan" v1) whose top level holds
/// `status` and `message`.

#include <string>

#include "footfall/planners/plan_request.hpp"

namespace footfall::planners {

/// The plan and the request that made it as JSON text.
[[nodiscard]] std::string plan_to_json(const PlanResult& plan, const PlanRequest& request);
/// Writes plan_to_json atomically (a temporary file, then a rename).
/// @throws Error naming the path.
void save_plan(const std::string& path, const PlanResult& plan, const PlanRequest& request);

}  // namespace footfall::planners
