#include "footfall/planners/plan_io.hpp"

#include <nlohmann/json.hpp>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"

namespace footfall::planners {

std::string plan_to_json(const PlanResult& p, const PlanRequest& q) {
  using nlohmann::json;
  json steps = json::array();
  for (const Footstep& f : p.footsteps)
    steps.push_back({{"leg", std::string(to_string(f.leg))},
                     {"position", {f.position_W.x(), f.position_W.y(), f.position_W.z()}},
                     {"normal", {f.normal_W.x(), f.normal_W.y(), f.normal_W.z()}},
                     {"step_index", f.step_index}});
  json com = json::array(), path = json::array();
  for (const auto& c : p.com_track) com.push_back({c.x(), c.y(), c.z()});
  for (const auto& b : p.body_path) path.push_back({b.x(), b.y()});
  const json j = {
      {"format", "footfall.plan"},
      {"version", 1},
      {"status", std::string(to_string(p.status))},
      {"cause", std::string(to_string(p.cause))},
      {"message", p.message},
      {"frame_id", "map"},
      {"request",
       {{"start", {q.start.x(), q.start.y(), q.start.z()}},
        {"goal", {q.goal.x(), q.goal.y()}},
        {"goal_tolerance", q.goal_tolerance_m},
        {"robot", q.robot.name},
        {"com_rule", std::string(to_string(q.com_rule))},
        {"scorer", std::string(q.scorer ? q.scorer->name() : to_string(ScorerKind::kHandSimple))},
        {"seed", q.seed},
        {"lookahead_steps", q.lookahead_steps},
        {"search", std::string(to_string(q.search))},
        {"body_path_planner", std::string(to_string(q.body_path.planner))},
        {"max_steps", q.max_steps}}},
      {"steps", p.steps},
      {"dead_ends_avoided", p.dead_ends_avoided},
      {"expansions", p.expansions},
      {"start", {p.start.x(), p.start.y(), p.start.z()}},
      {"start_replaced", p.start_replaced},
      {"body_path_fallback", p.body_path_fallback},
      {"distance_to_goal", p.distance_to_goal_m},
      {"path_length", p.path_length_m},
      {"footsteps", steps},
      {"com_track", com},
      {"margins", p.margins},
      {"scores", p.scores},
      {"body_path", path},
      {"timings",
       {{"traversability", p.timings.traversability_s},
        {"body_path", p.timings.body_path_s},
        {"footsteps", p.timings.footsteps_s},
        {"total", p.timings.total_s}}}};
  return j.dump(1) + "\n";
}

std::string plan_text(PlanFormat format, const PlanResult& plan, const PlanRequest& request,
                      const StepTiming& timing) {
  switch (format) {
    case PlanFormat::kFootfall:
      return plan_to_json(plan, request);
    case PlanFormat::kIhmc:
      return plan_to_ihmc_steps(plan, timing);
    case PlanFormat::kCsv:
      return plan_to_footstep_csv(plan);
  }
  throw Error("unknown plan format");
}

void save_plan(const std::string& path, const PlanResult& plan, const PlanRequest& request,
               PlanFormat format, const StepTiming& timing) {
  io::write_file_atomic(path, plan_text(format, plan, request, timing));
}

}  // namespace footfall::planners
