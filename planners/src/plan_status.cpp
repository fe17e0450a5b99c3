#include "footfall/planners/plan_status.hpp"

#include "footfall/name_table.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<PlanStatus, kPlanStatusCount> kStatuses{
    "plan status",
    {"success", "fell", "stuck", "no_body_path", "invalid_request", "budget_exhausted"}};
constexpr NameTable<FailureCause, kFailureCauseCount> kCauses{
    "failure cause",
    {"none", "invalid_request", "goal_blocked", "start_blocked", "no_body_path", "unstable_start",
     "no_reachable_foothold", "margin_below_zero", "no_progress", "step_budget", "time_budget",
     "goal_unreachable"}};

}  // namespace

std::string_view to_string(PlanStatus status) { return kStatuses.name(status); }
PlanStatus plan_status_from_string(std::string_view name) { return kStatuses.parse(name); }
std::span<const std::string_view> plan_status_names() { return kStatuses.all(); }
std::string_view to_string(FailureCause cause) { return kCauses.name(cause); }
FailureCause failure_cause_from_string(std::string_view name) { return kCauses.parse(name); }
std::span<const std::string_view> failure_cause_names() { return kCauses.all(); }

}  // namespace footfall::planners
