// The SE(2) body path over the body feasibility map.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <numbers>
#include <thread>

#include "feasibility_terrain.hpp"
#include "footfall/error.hpp"
#include "footfall/planners/body_feasibility.hpp"
#include "footfall/planners/body_path.hpp"
#include "footfall/planners/footstep_planner.hpp"

namespace footfall::planners {
namespace {

using namespace test_terrain;

/// A step the body crosses head-on but cannot straddle sideways [m].
constexpr float kEdgeStepM = 0.2F;

/// Flat ground with the half y > 0 raised by `step_m`: an edge along x.
BodyFeasibilityMap edge_along_x(float step_m) {
  HeightGrid g = flat_5_by_3();
  paint(
      g, [](const Eigen::Vector2d& p) { return p.y() > 0.0; }, step_m);
  return BodyFeasibilityMap::build(FootholdMap::from_heights(g), RobotModel{});
}

BodyPathOptions with_radius(double radius_m) {
  BodyPathOptions o;
  o.turning_radius_m = radius_m;
  return o;
}

/// Every pose on the path is standable at its heading, and between them the
/// body stands all along each segment, heading along it (on arcs the chord
/// is within 0.08 rad of the heading).
void expect_walkable(const BodyFeasibilityMap& map, const BodyPath& p) {
  ASSERT_TRUE(p.found) << p.message;
  ASSERT_GE(p.poses.size(), 2U);
  ASSERT_EQ(p.poses.size(), p.points.size());
  for (const Eigen::Vector3d& q : p.poses)
    EXPECT_TRUE(map.standable(q.x(), q.y(), q.z())) << q.transpose();
  for (std::size_t k = 1; k < p.points.size(); ++k) {
    const Eigen::Vector2d d = p.points[k] - p.points[k - 1];
    const double yaw = std::atan2(d.y(), d.x());
    for (int s = 0; s <= 50; ++s) {
      const Eigen::Vector2d q = p.points[k - 1] + d * (s / 50.0);
      EXPECT_TRUE(map.standable(q.x(), q.y(), yaw)) << q.transpose() << " heading " << yaw;
    }
  }
}

/// True when a pose on the straight line a → b, heading along it, is not standable.
bool straight_line_blocked(const BodyFeasibilityMap& map, const Eigen::Vector2d& a,
                           const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  const double yaw = std::atan2(d.y(), d.x());
  for (int k = 0; k <= 200; ++k) {
    const Eigen::Vector2d p = a + d * (k / 200.0);
    if (!map.standable(p.x(), p.y(), yaw)) return true;
  }
  return false;
}

// An edge the body can cross head-on but not walk along (its feet would
// straddle it sideways): the plane seen from above (any yaw) lets a shallow
// diagonal over it through; the SE(2) path crosses it at a standable heading.
TEST(BodyPathSe2, CrossesAnEdgeOnlyAtAHeadingItCanStandAt) {
  const BodyFeasibilityMap map = edge_along_x(kEdgeStepM);
  ASSERT_FALSE(map.standable(2.5, 0.0, 0.0));                    // along the edge: no
  ASSERT_TRUE(map.standable(2.5, 0.0, 0.5 * std::numbers::pi));  // across it: yes
  const Eigen::Vector2d a(0.6, -0.5), b(4.4, 0.5);
  const TraversabilityGrid grid = TraversabilityGrid::from_feasibility(map);
  for (int k = 0; k <= 200; ++k) ASSERT_TRUE(grid.traversable(a + (b - a) * (k / 200.0)));
  ASSERT_TRUE(straight_line_blocked(map, a, b));
  const BodyPath p = BodyPathPrior(with_radius(0.9)).plan(map, {a.x(), a.y(), 0.0}, b, 3);
  expect_walkable(map, p);
  EXPECT_EQ(p.points.front(), a);
  EXPECT_EQ(p.points.back(), b);
}

// A wall across most of the map: no single turn reaches the goal, OMPL's
// RRT-Connect goes round the wall's open end, the same way for the same seed
// in any thread.
TEST(BodyPathSe2, GoesRoundAWallTheSameWayForTheSameSeed) {
  HeightGrid g = flat_5_by_3();
  paint(
      g, [](const Eigen::Vector2d& p) { return std::abs(p.x() - 2.5) < 0.1 && p.y() < 0.6; }, 1.0F);
  const BodyFeasibilityMap map =
      BodyFeasibilityMap::build(FootholdMap::from_heights(g), RobotModel{});
  const BodyPathPrior prior(with_radius(0.9));
  const Eigen::Vector3d start(1.0, -0.8, 0.0);
  const Eigen::Vector2d goal(4.0, -0.8);
  const BodyPath a = prior.plan(map, start, goal, 11);
  expect_walkable(map, a);
  EXPECT_NE(a.message.find("RRT-Connect"), std::string::npos) << a.message;
  double top = -1e9;
  for (const Eigen::Vector2d& p : a.points) top = std::max(top, p.y());
  EXPECT_GT(top, 0.6);  // round the open end
  BodyPath b;
  std::thread([&] { b = prior.plan(map, start, goal, 11); }).join();
  EXPECT_EQ(a.points, b.points);  // bit for bit
  EXPECT_EQ(a.poses, b.poses);
  EXPECT_EQ(a.cost, b.cost);
}

// The goal behind the start: the path leaves along the start heading and turns.
TEST(BodyPathSe2, TurnsToAGoalBehindInsteadOfTurningOnTheSpot) {
  const BodyFeasibilityMap map =
      BodyFeasibilityMap::build(FootholdMap::from_heights(flat_5_by_3()), RobotModel{});
  const BodyPath p = BodyPathPrior(with_radius(0.9)).plan(map, {3.0, -0.5, 0.0}, {1.0, 0.0}, 1);
  expect_walkable(map, p);
  const Eigen::Vector2d first = p.points[1] - p.points[0];
  EXPECT_LT(std::abs(std::atan2(first.y(), first.x())), 0.2);
  EXPECT_LT(std::abs(std::abs(p.poses.back().z()) - std::numbers::pi),
            1.0);  // facing −x at the end
}

TEST(BodyPathSe2, OptionsAreCheckedByName) {
  const auto message_of = [](BodyPathOptions o) -> std::string {
    try {
      o.validate();
    } catch (const Error& e) {
      return e.what();
    }
    return "";
  };
  BodyPathOptions o;
  o.cost_weight = -1.0;
  EXPECT_NE(message_of(o).find("cost_weight"), std::string::npos) << message_of(o);
  o.cost_weight = std::nan("");
  EXPECT_NE(message_of(o).find("cost_weight"), std::string::npos);
  o = {};
  o.turning_radius_m = -0.5;
  EXPECT_NE(message_of(o).find("turning_radius_m"), std::string::npos);
  EXPECT_THROW(BodyPathPrior{o}, Error);
  const BodyFeasibilityMap map =
      BodyFeasibilityMap::build(FootholdMap::from_heights(flat_5_by_3()), RobotModel{});
  try {  // 0 means "from the robot", which only FootstepPlanner knows
    (void)BodyPathPrior().plan(map, {1.0, 0.0, 0.0}, {4.0, 0.0}, 1);
    ADD_FAILURE() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("turning_radius_m"), std::string::npos) << e.what();
  }
  PlanRequest q;
  q.map = std::make_shared<FootholdMap>(FootholdMap::from_heights(flat_5_by_3()));
  q.start = {1.0, 0.0, 0.0};
  q.goal = {4.0, 0.0};
  q.body_path.cost_weight = -2.0;
  const PlanResult r = FootstepPlanner().plan(q);
  EXPECT_EQ(r.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(r.message.find("cost_weight"), std::string::npos) << r.message;
}

// Where OMPL finds nothing (a budget of one check) the plan still goes: the
// body path falls back to the straight line, a prior and not a gate.
TEST(BodyPathSe2, AFailedBodyPathFallsBackToTheStraightLine) {
  HeightGrid g = flat_5_by_3();
  paint(
      g, [](const Eigen::Vector2d& p) { return std::abs(p.x() - 2.5) < 0.1 && p.y() < 0.6; }, 1.0F);
  PlanRequest q;
  q.map = std::make_shared<FootholdMap>(FootholdMap::from_heights(g));
  q.start = {1.0, -0.8, 0.0};
  q.goal = {4.0, -0.8};
  q.body_path.max_iterations = 1;
  const PlanResult r = FootstepPlanner().plan(q);
  EXPECT_TRUE(r.body_path_fallback);
  ASSERT_EQ(r.body_path.size(), 2U);
  EXPECT_EQ(r.body_path.front(), q.start.head<2>());
  EXPECT_EQ(r.body_path.back(), q.goal);
  EXPECT_NE(r.status, PlanStatus::kInvalidRequest) << r.message;
}

}  // namespace
}  // namespace footfall::planners
