#include "footfall/planners/connectivity.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "feasibility_terrain.hpp"
#include "footfall/error.hpp"
#include "footfall/terrain/generators.hpp"

namespace footfall::planners {
namespace {

using test_terrain::band_x;
using test_terrain::flat_5_by_3;
using test_terrain::kNoSupport;

const Eigen::Vector3d kStart{1.0, 0.0, 0.0};
const Eigen::Vector2d kGoal{4.2, 0.0};
constexpr double kTolerance_m = 0.1;

class ConnectivityTest : public ::testing::TestWithParam<const char*> {
 protected:
  RobotModel robot_ = robot_preset(GetParam());
  BodyFeasibilityMap build(const HeightGrid& g) const {
    return BodyFeasibilityMap::build(FootholdMap::from_heights(g), robot_);
  }
  ConnectivityResult check(const HeightGrid& g) const {
    return check_connectivity(build(g), kStart, kGoal, kTolerance_m);
  }
  /// The foot region's half-width on flat ground (the step reach across a gap).
  double foot_half_m() const { return build(flat_5_by_3()).foot_region_half_m(); }
};

TEST_P(ConnectivityTest, FlatGroundIsConnected) {
  const ConnectivityResult r = check(flat_5_by_3());
  EXPECT_TRUE(r.connected()) << r.message;
  EXPECT_EQ(r.reason, BodyPoseReason::kStandable);
  EXPECT_LE(r.closest_distance_m, kTolerance_m);
  EXPECT_TRUE(r.message.empty());
  EXPECT_GT(r.reached_poses, 0U);
}

TEST_P(ConnectivityTest, AWallOfTwoStepsDisconnectsWithStepTooHighNearTheWall) {
  HeightGrid g = flat_5_by_3();
  const double wall_x = 2.4;
  band_x(g, wall_x, wall_x + 0.3, static_cast<float>(2.0 * robot_.max_step_height_m));
  const BodyFeasibilityMap m = build(g);
  const ConnectivityResult r = check_connectivity(m, kStart, kGoal, kTolerance_m);
  ASSERT_EQ(r.status, ConnectivityStatus::kNotConnected) << r.message;
  EXPECT_EQ(r.reason, BodyPoseReason::kStepTooHigh) << r.message;
  // The body stops with its front feet just before the wall.
  const double reach = m.yaw_radius_m() + m.foot_region_half_m() + 2.0 * m.geometry().cell_m;
  EXPECT_LT(r.closest_W.x(), wall_x);
  EXPECT_GT(r.closest_W.x(), wall_x - reach);
  EXPECT_NEAR(r.closest_distance_m, (kGoal - r.closest_W).norm(), 1e-9);
  EXPECT_NE(r.message.find("goal not connected to the start"), std::string::npos);
  EXPECT_NE(r.message.find("step higher"), std::string::npos) << r.message;
  char where[64];
  std::snprintf(where, sizeof(where), "at (%.2f, %.2f)", r.closest_W.x(), r.closest_W.y());
  EXPECT_NE(r.message.find(where), std::string::npos) << r.message;
}

TEST_P(ConnectivityTest, AGapTwiceTheLegLengthDisconnectsWithNoFootholds) {
  HeightGrid g = flat_5_by_3();
  const double gap_x = 2.0;
  band_x(g, gap_x, gap_x + 2.0 * robot_.leg_length_m(), kNoSupport);
  const ConnectivityResult r = check(g);
  ASSERT_EQ(r.status, ConnectivityStatus::kNotConnected) << r.message;
  EXPECT_EQ(r.reason, BodyPoseReason::kNoFootholds) << r.message;
  EXPECT_LT(r.closest_W.x(), gap_x);
  EXPECT_NE(r.message.find("no footholds (a gap)"), std::string::npos) << r.message;
}

TEST_P(ConnectivityTest, ARiserOfExactlyTheMaxStepStaysConnected) {
  HeightGrid g = flat_5_by_3();
  band_x(g, 2.5, 5.0, static_cast<float>(robot_.max_step_height_m));
  const ConnectivityResult r = check(g);
  EXPECT_TRUE(r.connected()) << r.message;
}

TEST_P(ConnectivityTest, ARiserOfOneAndAHalfStepsDisconnects) {
  HeightGrid g = flat_5_by_3();
  band_x(g, 2.5, 5.0, static_cast<float>(1.5 * robot_.max_step_height_m));
  const ConnectivityResult r = check(g);
  ASSERT_EQ(r.status, ConnectivityStatus::kNotConnected) << r.message;
  EXPECT_EQ(r.reason, BodyPoseReason::kStepTooHigh) << r.message;
  EXPECT_LT(r.closest_W.x(), 2.5);
}

TEST_P(ConnectivityTest, ANarrowGapIsStraddledAndSteppedOver) {
  // Narrower than a foot's region (with the edge bands either side).
  const double width = foot_half_m();
  HeightGrid g = flat_5_by_3();
  band_x(g, 2.5, 2.5 + width, kNoSupport);
  const BodyFeasibilityMap m = build(g);
  ASSERT_FALSE(m.standable_any_yaw(0.0, 0.0));  // (the map's edge is not standable)
  const ConnectivityResult r = check_connectivity(m, kStart, kGoal, kTolerance_m);
  EXPECT_TRUE(r.connected()) << r.message;
}

TEST_P(ConnectivityTest, SteppingStonesWithinReachConnectAndFarApartDoNot) {
  const double half = foot_half_m();
  HeightGrid near = flat_5_by_3(), far = flat_5_by_3();
  test_terrain::stepping_stones(near, 1.8, 3.4, half, 1.5 * half);
  test_terrain::stepping_stones(far, 1.8, 3.4, half, 2.0 * robot_.leg_length_m());
  const ConnectivityResult a = check(near);
  EXPECT_TRUE(a.connected()) << a.message;
  const ConnectivityResult b = check(far);
  ASSERT_EQ(b.status, ConnectivityStatus::kNotConnected) << b.message;
  EXPECT_EQ(b.reason, BodyPoseReason::kNoFootholds) << b.message;
}

TEST_P(ConnectivityTest, ABlockedStartIsReportedOrReplacedOntoTheNearestStandablePose) {
  HeightGrid g = flat_5_by_3();
  test_terrain::hole(g, kStart.head<2>() + robot_.hip_B(Leg::kLF), foot_half_m() + 0.04);
  const BodyFeasibilityMap m = build(g);
  const ConnectivityResult blocked = check_connectivity(m, kStart, kGoal, kTolerance_m);
  ASSERT_EQ(blocked.status, ConnectivityStatus::kStartBlocked) << blocked.message;
  EXPECT_EQ(blocked.reason, BodyPoseReason::kNoFootholds);
  EXPECT_NE(blocked.message.find("not standable"), std::string::npos) << blocked.message;
  ConnectivityOptions o;
  o.start_search_radius_m = 0.6;
  const ConnectivityResult moved = check_connectivity(m, kStart, kGoal, kTolerance_m, o);
  EXPECT_TRUE(moved.connected()) << moved.message;
  EXPECT_TRUE(moved.start_replaced);
  EXPECT_TRUE(m.standable(moved.start_W.x(), moved.start_W.y(), moved.start_W.z()));
}

TEST_P(ConnectivityTest, AGoalInAPitIsBlocked) {
  HeightGrid g = flat_5_by_3();
  test_terrain::hole(g, kGoal, robot_.leg_length_m() + robot_.body_length_m);
  const ConnectivityResult r = check(g);
  ASSERT_EQ(r.status, ConnectivityStatus::kGoalBlocked) << r.message;
  EXPECT_EQ(r.reason, BodyPoseReason::kNoFootholds);
  EXPECT_NE(r.message.find("goal is blocked"), std::string::npos) << r.message;
}

TEST_P(ConnectivityTest, ThreadsSharingTheMapGetTheSameAnswer) {
  HeightGrid g = flat_5_by_3();
  band_x(g, 2.4, 2.7, static_cast<float>(2.0 * robot_.max_step_height_m));
  const BodyFeasibilityMap m = build(g);
  const ConnectivityResult first = check_connectivity(m, kStart, kGoal, kTolerance_m);
  std::vector<ConnectivityResult> results(3);
  std::vector<std::thread> threads;
  for (auto& r : results)
    threads.emplace_back([&] { r = check_connectivity(m, kStart, kGoal, kTolerance_m); });
  for (auto& t : threads) t.join();
  for (const auto& r : results) {
    EXPECT_EQ(r.message, first.message);
    EXPECT_EQ(r.reached_poses, first.reached_poses);
  }
}

TEST_P(ConnectivityTest, GeneratedTerrainsAreNotRefused) {
  // The check is a refusal: it must not refuse the generated kinds the step
  // loop walks (the default suite's gaps, stairs, blocks, ... up to
  // difficulty 1), scaled with the robot.
  for (std::string_view kind : terrain::curriculum_kind_names())
    for (double difficulty : {0.0, 0.3, 0.6, 1.0}) {
      terrain::GeneratorOptions g;
      g.kind = terrain::terrain_kind_from_string(kind);
      g.difficulty = difficulty;
      g.scale = robot_.name == "medium" ? 2.0 : 1.0;
      const FootholdMap map = FootholdMap::from_heights(terrain::generate_heights(g));
      const BodyFeasibilityMap m = BodyFeasibilityMap::build(map, robot_);
      const double end_x = map.geometry().max_W().x() - 0.4 * g.scale;
      const ConnectivityResult r =
          check_connectivity(m, {0.4 * g.scale, 0.0, 0.0}, {end_x, 0.0}, 0.2);
      EXPECT_TRUE(r.connected()) << kind << " at " << difficulty << ": " << r.message;
    }
}

INSTANTIATE_TEST_SUITE_P(Connectivity, ConnectivityTest, ::testing::Values("small", "medium"));

TEST(Connectivity, BadInputThrowsAndStatusNamesRoundTrip) {
  const BodyFeasibilityMap m =
      BodyFeasibilityMap::build(FootholdMap::from_heights(flat_5_by_3()), RobotModel{});
  const double kNaN = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(check_connectivity(m, {kNaN, 0.0, 0.0}, kGoal, 0.1), Error);
  EXPECT_THROW(check_connectivity(m, kStart, {1.0, -kNaN}, 0.1), Error);
  EXPECT_THROW(check_connectivity(m, kStart, kGoal, -0.1), Error);
  ConnectivityOptions o;
  o.start_search_radius_m = -1.0;
  EXPECT_THROW(check_connectivity(m, kStart, kGoal, 0.1, o), Error);
  EXPECT_THROW(check_connectivity(BodyFeasibilityMap{}, kStart, kGoal, 0.1), Error);
  for (std::string_view name : connectivity_status_names())
    EXPECT_EQ(to_string(connectivity_status_from_string(name)), name);
  EXPECT_THROW(connectivity_status_from_string("maybe"), Error);
}

}  // namespace
}  // namespace footfall::planners
