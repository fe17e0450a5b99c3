// A plan as IHMC's quadruped timed-step list and as a CSV of footsteps.
#include "footfall/planners/plan_export.hpp"

#include <array>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <sstream>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<PlanFormat, 3> kFormats{"plan format", {"footfall", "ihmc", "csv"}};

/// IHMC's RobotQuadrant bytes (QuadrupedStepMessage): FRONT_LEFT 0,
/// FRONT_RIGHT 1, HIND_RIGHT 2, HIND_LEFT 3.
int ihmc_quadrant(Leg leg) {
  switch (leg) {
    case Leg::kLF:
      return 0;
    case Leg::kRF:
      return 1;
    case Leg::kRH:
      return 2;
    case Leg::kLH:
      return 3;
  }
  return 0;
}

nlohmann::ordered_json point(const Eigen::Vector3d& p) {
  return {{"x", p.x()}, {"y", p.y()}, {"z", p.z()}};
}

/// The CSV's columns, written once: the header and every row come from here.
struct CsvColumn {
  std::string_view name;
  std::function<void(std::ostream&, const Footstep&)> write;
};

const std::array<CsvColumn, 8>& csv_columns() {
  static const std::array<CsvColumn, 8> columns{{
      {"step_index", [](std::ostream& o, const Footstep& f) { o << f.step_index; }},
      {"leg", [](std::ostream& o, const Footstep& f) { o << to_string(f.leg); }},
      {"x", [](std::ostream& o, const Footstep& f) { o << f.position_W.x(); }},
      {"y", [](std::ostream& o, const Footstep& f) { o << f.position_W.y(); }},
      {"z", [](std::ostream& o, const Footstep& f) { o << f.position_W.z(); }},
      {"normal_x", [](std::ostream& o, const Footstep& f) { o << f.normal_W.x(); }},
      {"normal_y", [](std::ostream& o, const Footstep& f) { o << f.normal_W.y(); }},
      {"normal_z", [](std::ostream& o, const Footstep& f) { o << f.normal_W.z(); }},
  }};
  return columns;
}

}  // namespace

std::string_view to_string(PlanFormat format) { return kFormats.name(format); }
PlanFormat plan_format_from_string(std::string_view name) { return kFormats.parse(name); }
std::span<const std::string_view> plan_format_names() { return kFormats.all(); }

void StepTiming::validate() const {
  const auto positive = [](double v, const char* what) {
    if (!(std::isfinite(v) && v > 0.0))
      throw Error(std::string("step timing: ") + what + " must be positive and finite, got " +
                  std::to_string(v));
  };
  positive(shift_s, "shift_s");
  positive(swing_s, "swing_s");
  if (!std::isfinite(ground_clearance_m))
    throw Error("step timing: ground_clearance_m must be finite");
}

std::string plan_to_ihmc_steps(const PlanResult& plan, const StepTiming& timing) {
  timing.validate();
  using nlohmann::ordered_json;
  ordered_json steps = ordered_json::array();
  const double cycle = timing.shift_s + timing.swing_s;
  int k = 0;
  for (std::size_t i = 4; i < plan.footsteps.size(); ++i, ++k) {
    const Footstep& f = plan.footsteps[i];
    const double start = k * cycle + timing.shift_s;
    steps.push_back(
        {{"sequence_id", 0},
         {"time_interval",
          {{"sequence_id", 0}, {"start_time", start}, {"end_time", start + timing.swing_s}}},
         {"quadruped_step_message",
          {{"sequence_id", 0},
           {"robot_quadrant", ihmc_quadrant(f.leg)},
           {"goal_position", point(f.position_W)},
           {"ground_clearance", timing.ground_clearance_m},
           {"trajectory_type", 0}}}});  // TRAJECTORY_TYPE_DEFAULT
  }
  const ordered_json message = {{"sequence_id", 0},
                                {"quadruped_step_list", steps},
                                {"is_expressed_in_absolute_time", false},
                                {"queueing_properties",
                                 {{"sequence_id", 0},
                                  {"execution_mode", 0},  // OVERRIDE
                                  {"message_id", 0},
                                  {"previous_message_id", 0},
                                  {"execution_delay_time", 0.0},
                                  {"stream_integration_duration", 0.0}}},
                                {"are_steps_adjustable", true},
                                {"offset_steps_height_with_execution_error", false}};
  const ordered_json doc = {
      {"controller_msgs::msg::dds_::QuadrupedTimedStepListMessage_", message}};
  return doc.dump(1) + "\n";
}

std::string plan_to_footstep_csv(const PlanResult& plan) {
  std::ostringstream out;
  out.precision(9);
  const auto& columns = csv_columns();
  for (std::size_t c = 0; c < columns.size(); ++c) out << (c ? "," : "") << columns[c].name;
  out << '\n';
  for (const Footstep& f : plan.footsteps) {
    for (std::size_t c = 0; c < columns.size(); ++c) {
      if (c) out << ',';
      columns[c].write(out, f);
    }
    out << '\n';
  }
  return out.str();
}

}  // namespace footfall::planners
