// A plan as IHMC's quadruped timed-step list and as a CSV of footsteps.
#include "footfall/planners/plan_export.hpp"

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>

#include "footfall/planners/footstep_planner.hpp"
#include "footfall/planners/plan_io.hpp"
#include "test_support.hpp"

namespace footfall::planners {
namespace {

using testing::expect_error;
using testing::read_text;
using testing::TempDir;

/// One short plan on flat ground, made once.
const std::pair<PlanRequest, PlanResult>& flat_plan() {
  static const auto made = [] {
    PlanRequest q;
    q.map = std::make_shared<FootholdMap>(
        FootholdMap::from_heights(HeightGrid::flat({0.0, -1.5}, 200, 150, 0.02)));
    q.start = {1.0, 0.0, 0.0};
    q.goal = {2.2, 0.0};
    PlanResult r = FootstepPlanner().plan(q);
    return std::make_pair(q, std::move(r));
  }();
  return made;
}

TEST(PlanExport, IhmcStepsAreTheStepsAfterTheStartStanceWithTheirQuadrantsAndSwings) {
  const PlanResult& r = flat_plan().second;
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  ASSERT_GT(r.footsteps.size(), 8u);
  const StepTiming timing{.shift_s = 0.25, .swing_s = 0.5, .ground_clearance_m = 0.08};
  const nlohmann::json doc = nlohmann::json::parse(plan_to_ihmc_steps(r, timing));
  const nlohmann::json& m = doc.at("controller_msgs::msg::dds_::QuadrupedTimedStepListMessage_");
  EXPECT_FALSE(m.at("is_expressed_in_absolute_time").get<bool>());
  const nlohmann::json& steps = m.at("quadruped_step_list");
  ASSERT_EQ(steps.size(), r.footsteps.size() - 4);
  // IHMC's RobotQuadrant: FRONT_LEFT 0, FRONT_RIGHT 1, HIND_RIGHT 2, HIND_LEFT 3.
  const auto quadrant = [](Leg leg) {
    return leg == Leg::kLF ? 0 : leg == Leg::kRF ? 1 : leg == Leg::kRH ? 2 : 3;
  };
  for (std::size_t k = 0; k < steps.size(); ++k) {
    const Footstep& f = r.footsteps[k + 4];
    const nlohmann::json& step = steps[k].at("quadruped_step_message");
    EXPECT_EQ(step.at("robot_quadrant").get<int>(), quadrant(f.leg)) << k;
    EXPECT_DOUBLE_EQ(step.at("goal_position").at("x").get<double>(), f.position_W.x());
    EXPECT_DOUBLE_EQ(step.at("goal_position").at("y").get<double>(), f.position_W.y());
    EXPECT_DOUBLE_EQ(step.at("goal_position").at("z").get<double>(), f.position_W.z());
    EXPECT_DOUBLE_EQ(step.at("ground_clearance").get<double>(), 0.08);
    const nlohmann::json& t = steps[k].at("time_interval");
    EXPECT_NEAR(t.at("start_time").get<double>(), 0.75 * static_cast<double>(k) + 0.25, 1e-12);
    EXPECT_NEAR(t.at("end_time").get<double>() - t.at("start_time").get<double>(), 0.5, 1e-12);
  }
}

TEST(PlanExport, TheFootstepCsvHoldsEveryFootstepTheStartStanceFirst) {
  const PlanResult& r = flat_plan().second;
  std::istringstream csv(plan_to_footstep_csv(r));
  std::string line;
  std::getline(csv, line);
  EXPECT_EQ(line, "step_index,leg,x,y,z,normal_x,normal_y,normal_z");
  std::size_t rows = 0;
  while (std::getline(csv, line)) {
    ASSERT_LT(rows, r.footsteps.size());
    const Footstep& f = r.footsteps[rows];
    std::istringstream fields(line);
    std::string index, leg, x, y, z;
    std::getline(fields, index, ',');
    std::getline(fields, leg, ',');
    std::getline(fields, x, ',');
    std::getline(fields, y, ',');
    std::getline(fields, z, ',');
    EXPECT_EQ(std::stoi(index), f.step_index);
    EXPECT_EQ(leg, to_string(f.leg));
    EXPECT_NEAR(std::stod(x), f.position_W.x(), 1e-8);
    EXPECT_NEAR(std::stod(y), f.position_W.y(), 1e-8);
    EXPECT_NEAR(std::stod(z), f.position_W.z(), 1e-8);
    ++rows;
  }
  EXPECT_EQ(rows, r.footsteps.size());
  EXPECT_EQ(r.footsteps.front().step_index, 0);
}

TEST(PlanExport, SavePlanWritesTheFormatAskedFor) {
  const auto& [q, r] = flat_plan();
  const TempDir dir;
  for (const std::string_view name : plan_format_names()) {
    const PlanFormat format = plan_format_from_string(name);
    const std::string path = dir.file("plan." + std::string(name));
    save_plan(path, r, q, format);
    EXPECT_EQ(read_text(path), plan_text(format, r, q)) << name;
  }
  EXPECT_NE(plan_text(PlanFormat::kFootfall, r, q).find("footfall.plan"), std::string::npos);
}

TEST(PlanExport, BadTimingsAndFormatsAreRefusedByName) {
  const PlanResult& r = flat_plan().second;
  expect_error(
      [&] {
        (void)plan_to_ihmc_steps(r, {.shift_s = 0.4, .swing_s = 0.0, .ground_clearance_m = -1.0});
      },
      {"swing_s", "positive"});
  expect_error(
      [&] {
        (void)plan_to_ihmc_steps(
            r, {.shift_s = std::nan(""), .swing_s = 0.5, .ground_clearance_m = -1.0});
      },
      {"shift_s"});
  expect_error([&] { (void)plan_format_from_string("xml"); },
               {"plan format 'xml'", "footfall, ihmc or csv"});
}

}  // namespace
}  // namespace footfall::planners
