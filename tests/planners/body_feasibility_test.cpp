#include "footfall/planners/body_feasibility.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <thread>
#include <vector>

#include "feasibility_terrain.hpp"
#include "footfall/error.hpp"

namespace footfall::planners {
namespace {

using test_terrain::flat_5_by_3;

class BodyFeasibilityTest : public ::testing::TestWithParam<const char*> {
 protected:
  RobotModel robot_ = robot_preset(GetParam());
  BodyFeasibilityMap build(const HeightGrid& g, const BodyFeasibilityOptions& o = {}) const {
    return BodyFeasibilityMap::build(FootholdMap::from_heights(g), robot_, o);
  }
};

TEST_P(BodyFeasibilityTest, FlatGroundIsStandableEverywhereAwayFromTheBorder) {
  const BodyFeasibilityMap m = build(flat_5_by_3());
  const GridGeometry& g = m.geometry();
  // A leg's region reaches yaw_radius + foot half-width from the centre; the
  // map's border band (an edge) is a few centimetres.
  const double margin = m.yaw_radius_m() + m.foot_region_half_m() + 0.06;
  int checked = 0;
  for (int j = 0; j < g.ny; ++j)
    for (int i = 0; i < g.nx; ++i) {
      const Eigen::Vector2d c = g.centre_W(i, j);
      const bool inside = c.x() > margin && c.x() < 5.0 - margin && std::abs(c.y()) < 1.5 - margin;
      if (!inside) continue;
      for (int b = 0; b < m.yaw_bins(); ++b) {
        const std::size_t k = m.index(i, j, b);
        ASSERT_TRUE(m.standable_at(k)) << c.transpose() << " bin " << b;
        EXPECT_GE(m.cost_at(k), 1.0);
        ++checked;
      }
      EXPECT_TRUE(m.standable_any_yaw(c.x(), c.y()));
    }
  EXPECT_GT(checked, 1000);
  // On the corner of the map, the outer legs' regions are wholly off it.
  EXPECT_FALSE(m.standable(0.01, -1.49, 0.0));
  EXPECT_EQ(m.reason(0.01, -1.49, 0.0), BodyPoseReason::kOffMap);
  EXPECT_EQ(m.reason(-1.0, 0.0, 0.0), BodyPoseReason::kOffMap);  // off the grid
  EXPECT_TRUE(std::isinf(m.cost(-1.0, 0.0, 0.0)));
}

TEST_P(BodyFeasibilityTest, SparseAndUnevenFootholdsCostMore) {
  HeightGrid holes = flat_5_by_3(), bumps = flat_5_by_3();
  // Small holes on a 10 cm lattice (the legs still find footholds), and the
  // same lattice raised by half a step instead.
  const auto lattice = [](const Eigen::Vector2d& p) {
    return std::fmod(p.x(), 0.1) < 0.03 && std::fmod(p.y() + 1.5, 0.1) < 0.03;
  };
  test_terrain::paint(holes, lattice, test_terrain::kNoSupport);
  test_terrain::paint(bumps, lattice, static_cast<float>(0.5 * robot_.max_step_height_m));
  const BodyFeasibilityMap flat = build(flat_5_by_3()), sparse = build(holes),
                           uneven = build(bumps);
  for (double yaw : {0.0, 0.7, 2.0}) {
    ASSERT_TRUE(sparse.standable(2.5, 0.0, yaw));
    ASSERT_TRUE(uneven.standable(2.5, 0.0, yaw));
    EXPECT_GT(sparse.cost(2.5, 0.0, yaw), flat.cost(2.5, 0.0, yaw) + 0.05) << yaw;
    EXPECT_GT(uneven.cost(2.5, 0.0, yaw), flat.cost(2.5, 0.0, yaw) + 0.05) << yaw;
  }
}

TEST_P(BodyFeasibilityTest, AGapUnderTheBodyHasNoFootholds) {
  HeightGrid g = flat_5_by_3();
  test_terrain::band_x(g, 2.0, 2.0 + 2.0 * robot_.leg_length_m(), test_terrain::kNoSupport);
  const BodyFeasibilityMap m = build(g);
  const double mid = 2.0 + robot_.leg_length_m();
  EXPECT_EQ(m.reason(mid, 0.0, 0.0), BodyPoseReason::kNoFootholds);
  EXPECT_EQ(to_string(m.reason(mid, 0.0, 1.0)), "no_footholds");
  EXPECT_FALSE(m.standable_any_yaw(mid, 0.0));
  EXPECT_TRUE(m.standable_any_yaw(1.0, 0.0));
}

TEST_P(BodyFeasibilityTest, FeetTooFarApartInHeightDoNotFit) {
  // A platform from x = 2.5: at x = 2.5 the front legs stand on it and the
  // hind legs below. The body pitches up to max_tilt_rad to follow; what is
  // left must fit the legs' height range.
  const BodyFeasibilityMap probe = build(flat_5_by_3());
  const BodyFeasibilityOptions o;
  const double fits = probe.leg_height_range_m().y() - probe.leg_height_range_m().x() +
                      robot_.body_length_m * std::tan(o.max_tilt_rad);
  HeightGrid g = flat_5_by_3();
  test_terrain::band_x(g, 2.5, 5.0, static_cast<float>(fits + 0.02));
  const BodyFeasibilityMap m = build(g);
  EXPECT_EQ(m.reason(2.5, 0.0, 0.0), BodyPoseReason::kStepTooHigh);
  EXPECT_TRUE(m.standable(1.5, 0.0, 0.0));
  EXPECT_TRUE(m.standable(3.5, 0.0, 0.0));
  // Just below, the same straddle fits; with a level body it does not.
  HeightGrid low = flat_5_by_3();
  test_terrain::band_x(low, 2.5, 5.0, static_cast<float>(fits - 0.02));
  EXPECT_TRUE(build(low).standable(2.5, 0.0, 0.0));
  BodyFeasibilityOptions level;
  level.max_tilt_rad = 0.0;
  EXPECT_EQ(build(low, level).reason(2.5, 0.0, 0.0), BodyPoseReason::kStepTooHigh);
}

TEST_P(BodyFeasibilityTest, NearestStandablePoseMovesAStartOffASmallHole) {
  const BodyFeasibilityMap flat = build(flat_5_by_3());
  // A hole under the front-left hip, a little wider than the foot's region.
  const Eigen::Vector3d start(1.5, 0.0, 0.0);
  const Eigen::Vector2d hip = start.head<2>() + robot_.hip_B(Leg::kLF);
  HeightGrid g = flat_5_by_3();
  test_terrain::hole(g, hip, flat.foot_region_half_m() + 0.04);
  const BodyFeasibilityMap m = build(g);
  ASSERT_FALSE(m.standable(start.x(), start.y(), start.z()));
  EXPECT_EQ(m.reason(start.x(), start.y(), start.z()), BodyPoseReason::kNoFootholds);
  const auto moved = m.nearest_standable(start, 0.6);
  ASSERT_TRUE(moved.has_value());
  EXPECT_TRUE(m.standable(moved->x(), moved->y(), moved->z()));
  EXPECT_GT((moved->head<2>() - start.head<2>()).norm() + std::abs(moved->z()), 0.0);
  EXPECT_LE((moved->head<2>() - start.head<2>()).norm(), 0.6);
  // Too small a radius finds nothing; a standable pose is returned as it is.
  EXPECT_FALSE(m.nearest_standable(start, 0.01).has_value());
  const Eigen::Vector3d fine(3.0, 0.2, 0.3);
  const auto kept = m.nearest_standable(fine, 0.5);
  ASSERT_TRUE(kept.has_value());
  EXPECT_TRUE(*kept == fine);
  EXPECT_TRUE(m.standable_within(start.head<2>(), 0.6));
  EXPECT_FALSE(m.standable_within({-2.0, 0.0}, 0.5));
}

TEST_P(BodyFeasibilityTest, ARegionOfInterestLimitsTheGrid) {
  const FootholdMap map = FootholdMap::from_heights(flat_5_by_3());
  const Eigen::AlignedBox2d roi(Eigen::Vector2d(1.0, -0.5), Eigen::Vector2d(2.0, 0.5));
  const BodyFeasibilityMap m = BodyFeasibilityMap::build(map, robot_, {}, roi);
  EXPECT_TRUE(m.geometry().origin_W.isApprox(roi.min()));
  EXPECT_GE(m.geometry().max_W().x(), 2.0 - 1e-9);
  EXPECT_LT(m.geometry().max_W().x(), 2.0 + m.geometry().cell_m);
  EXPECT_TRUE(m.standable(1.5, 0.0, 0.0));
  EXPECT_FALSE(m.standable(3.0, 0.0, 0.0));  // outside the region
  const Eigen::AlignedBox2d away(Eigen::Vector2d(7.0, 0.0), Eigen::Vector2d(8.0, 1.0));
  EXPECT_THROW(BodyFeasibilityMap::build(map, robot_, {}, away), Error);
}

TEST_P(BodyFeasibilityTest, ManyThreadsShareOneMap) {
  HeightGrid g = flat_5_by_3();
  test_terrain::band_x(g, 2.0, 2.3, test_terrain::kNoSupport);
  const BodyFeasibilityMap m = build(g);
  std::vector<int> counts(4, 0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (double x = 0.0; x < 5.0; x += 0.01)
        for (double yaw = 0.0; yaw < 6.2; yaw += 0.4) counts[t] += m.standable(x, 0.1, yaw);
    });
  for (auto& t : threads) t.join();
  EXPECT_GT(counts[0], 0);
  for (int c : counts) EXPECT_EQ(c, counts[0]);
}

INSTANTIATE_TEST_SUITE_P(BodyFeasibility, BodyFeasibilityTest,
                         ::testing::Values("small", "medium"));

// ---- options and limits (robot independent) ---------------------------------

TEST(BodyFeasibility, InvalidOptionsThrowNamingTheField) {
  const FootholdMap map = FootholdMap::from_heights(flat_5_by_3());
  const auto message = [&](const BodyFeasibilityOptions& o) -> std::string {
    try {
      BodyFeasibilityMap::build(map, RobotModel{}, o);
    } catch (const Error& e) {
      return e.what();
    }
    return "no error";
  };
  const auto expect_names = [&](auto set, const char* field) {
    BodyFeasibilityOptions o;
    set(o);
    EXPECT_NE(message(o).find(field), std::string::npos) << field << ": " << message(o);
  };
  expect_names([](auto& o) { o.cell_m = -0.1; }, "cell_m");
  expect_names([](auto& o) { o.cell_m = std::nan(""); }, "cell_m");
  expect_names([](auto& o) { o.yaw_bins = 0; }, "yaw_bins");
  expect_names([](auto& o) { o.reach_fraction = 0.0; }, "reach_fraction");
  expect_names([](auto& o) { o.reach_fraction = 1.5; }, "reach_fraction");
  expect_names([](auto& o) { o.max_tilt_rad = -0.1; }, "max_tilt_rad");
  expect_names([](auto& o) { o.max_tilt_rad = 2.0; }, "max_tilt_rad");
  expect_names([](auto& o) { o.density_weight = -1.0; }, "density_weight");
  expect_names([](auto& o) { o.slope_weight = std::numeric_limits<double>::infinity(); },
               "slope_weight");
  expect_names([](auto& o) { o.height_weight = std::nan(""); }, "height_weight");
  expect_names([](auto& o) { o.max_bytes = 0; }, "max_bytes");
  EXPECT_EQ(message(BodyFeasibilityOptions{}), "no error");
}

TEST(BodyFeasibility, TheMemoryLimitIsRefusedBeforeAllocating) {
  const FootholdMap map = FootholdMap::from_heights(flat_5_by_3());
  BodyFeasibilityOptions o;
  o.max_bytes = 100000;
  try {
    BodyFeasibilityMap::build(map, RobotModel{}, o);
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    const auto cells = [&](double length_m) {
      return std::to_string(static_cast<int>(std::ceil(length_m / o.cell_m)));
    };
    const std::string size = cells(5.0) + " x " + cells(3.0) + " x " + std::to_string(o.yaw_bins);
    EXPECT_NE(what.find(size), std::string::npos) << what;
    EXPECT_NE(what.find("100000"), std::string::npos) << what;
  }
  // A 1 mm grid with 360 bins would need over 100 GB: refused under the
  // default limit at once, not after trying to allocate it.
  BodyFeasibilityOptions huge;
  huge.cell_m = 0.001;
  huge.yaw_bins = 360;
  EXPECT_THROW(BodyFeasibilityMap::build(map, RobotModel{}, huge), Error);
  // Within the limit the same map builds, and its cells fit the budget.
  o.max_bytes = BodyFeasibilityOptions{}.max_bytes;
  EXPECT_LE(BodyFeasibilityMap::build(map, RobotModel{}, o).bytes(), o.max_bytes);
}

TEST(BodyFeasibility, ReasonNamesRoundTrip) {
  for (std::string_view name : body_pose_reason_names())
    EXPECT_EQ(to_string(body_pose_reason_from_string(name)), name);
  EXPECT_EQ(to_string(BodyPoseReason::kStepTooHigh), "step_too_high");
  EXPECT_THROW(body_pose_reason_from_string("blocked"), Error);
}

}  // namespace
}  // namespace footfall::planners
