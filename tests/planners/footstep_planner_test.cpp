#include "footfall/planners/footstep_planner.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <memory>
#include <numbers>
#include <sstream>
#include <thread>

#include "footfall/error.hpp"
#include "footfall/learning/state.hpp"
#include "footfall/learning/weights_io.hpp"
#include "footfall/stability/support_polygon.hpp"

namespace footfall::planners {
namespace {

/// A flat 8 m × 6 m map at 2 cm, optionally with a wall or a gap across x = 4
/// from y = −3 to y = 1.5 (open above).
HeightGrid flat_8_by_6() { return HeightGrid::flat({0.0, -3.0}, 400, 300, 0.02); }

std::shared_ptr<FootholdMap> map(char obstacle = ' ') {
  HeightGrid g = flat_8_by_6();
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d p = g.geometry.centre_W(i, j);
      if (std::abs(p.x() - 4.0) < 0.2 && p.y() < 1.5) {
        if (obstacle == 'w') g.at(i, j) = 1.0F;  // a 1 m wall
        if (obstacle == 'g') g.at(i, j) = std::numeric_limits<float>::quiet_NaN();
      }
    }
  return std::make_shared<FootholdMap>(FootholdMap::from_heights(g));
}

PlanRequest request(std::shared_ptr<FootholdMap> m, Eigen::Vector3d start, Eigen::Vector2d goal) {
  PlanRequest q;
  q.map = std::move(m);
  q.start = start;
  q.goal = goal;
  return q;
}

/// True when the path crosses the obstacle band where the body could not
/// straddle it: more than a footprint radius (0.2 m) from the band's open end.
bool crosses_blocked_band(const std::vector<Eigen::Vector2d>& path) {
  for (std::size_t k = 1; k < path.size(); ++k)
    for (int s = 0; s <= 100; ++s) {
      const Eigen::Vector2d p = path[k - 1] + (path[k] - path[k - 1]) * (s / 100.0);
      if (std::abs(p.x() - 4.0) < 0.2 && p.y() < 1.3) return true;
    }
  return false;
}

TEST(BodyPathPrior, GoesAroundAWallAndAGapTheSameWayForTheSameSeed) {
  const RobotModel robot;
  for (char obstacle : {'w', 'g'}) {
    const auto m = map(obstacle);
    const TraversabilityGrid grid = TraversabilityGrid::from_footholds(*m, robot);
    EXPECT_FALSE(grid.traversable({4.0, -1.0}));
    EXPECT_TRUE(grid.traversable({2.0, -1.0}));
    const BodyPathPrior prior;
    const BodyPath a = prior.plan(grid, {2.0, -1.0}, {6.0, -1.0}, 7);
    ASSERT_TRUE(a.found) << a.message;
    EXPECT_FALSE(crosses_blocked_band(a.points)) << obstacle;
    EXPECT_EQ(a.points.front(), Eigen::Vector2d(2.0, -1.0));
    EXPECT_EQ(a.points.back(), Eigen::Vector2d(6.0, -1.0));
    for (const auto& p : a.points) EXPECT_TRUE(grid.traversable(p));
    const BodyPath b = prior.plan(grid, {2.0, -1.0}, {6.0, -1.0}, 7);
    EXPECT_EQ(a.points, b.points);  // bit for bit
    // No way through when the opening is closed as well.
    const BodyPath none = prior.plan(grid, {2.0, -1.0}, {4.0, -1.0}, 7);
    EXPECT_FALSE(none.found);
  }
}

TEST(BodyPathPrior, TheOptimizingPlannersGoAroundTheWallToo) {
  const auto m = map('w');
  const TraversabilityGrid grid = TraversabilityGrid::from_footholds(*m, RobotModel{});
  const BodyPath first = BodyPathPrior().plan(grid, {2.0, -1.0}, {6.0, -1.0}, 7);
  ASSERT_TRUE(first.found);
  double rrt_connect = 0.0;
  for (std::size_t k = 1; k < first.points.size(); ++k)
    rrt_connect += (first.points[k] - first.points[k - 1]).norm();
  for (BodyPathPlanner p :
       {BodyPathPlanner::kRrtStar, BodyPathPlanner::kBitStar, BodyPathPlanner::kPrmStar}) {
    // Budgeted in checks, not seconds, so a slow (sanitized) build finds the same.
    BodyPathOptions o;
    o.planner = p;
    o.max_iterations = 3000;
    o.max_time_s = o.optimize_time_s = 1e3;
    const BodyPathPrior prior(o);
    const BodyPath a = prior.plan(grid, {2.0, -1.0}, {6.0, -1.0}, 7);
    ASSERT_TRUE(a.found) << to_string(p) << ": " << a.message;
    EXPECT_FALSE(crosses_blocked_band(a.points)) << to_string(p);
    EXPECT_EQ(a.points.front(), Eigen::Vector2d(2.0, -1.0));
    EXPECT_EQ(a.points.back(), Eigen::Vector2d(6.0, -1.0));  // the goal itself, not its region
    for (const auto& q : a.points) EXPECT_TRUE(grid.traversable(q));
    double length = 0.0;
    for (std::size_t k = 1; k < a.points.size(); ++k)
      length += (a.points[k] - a.points[k - 1]).norm();
    EXPECT_LT(length, 1.25 * rrt_connect) << to_string(p);  // no detour
    // RRT* (no goal bias) draws only from the seeded sampler: reproducible.
    // BIT* and PRM* use OMPL's own RNGs (and PRM* a second thread): not.
    if (p == BodyPathPlanner::kRrtStar) {
      EXPECT_EQ(prior.plan(grid, {2.0, -1.0}, {6.0, -1.0}, 7).points, a.points);
    }
  }
  EXPECT_EQ(body_path_planner_from_string("bit_star"), BodyPathPlanner::kBitStar);
  EXPECT_THROW(body_path_planner_from_string("astar"), Error);
}

TEST(ReferencePathErrors, E1AndE2OnHandMadePaths) {
  // An L-shaped path: along +x to (2, 0), then along +y.
  const ReferencePath path({{0.0, 0.0}, {2.0, 0.0}, {2.0, 2.0}});
  Stance st = nominal_stance(RobotModel{}, {1.0, 0.3}, 0.2, 0.0, Leg::kLH);
  State s;
  s.stance = st;
  complete_state(path, s);
  EXPECT_NEAR(s.e1_m, 0.3, 1e-9);    // 0.3 m left of the first leg
  EXPECT_NEAR(s.e2_rad, 0.2, 1e-9);  // heading 0.2 rad off its tangent
  st = nominal_stance(RobotModel{}, {2.4, 1.0}, 1.0, 0.0, Leg::kLH);
  s.stance = st;
  complete_state(path, s);
  EXPECT_NEAR(s.e1_m, 0.4, 1e-9);                         // right of the second leg
  EXPECT_NEAR(s.e2_rad, std::abs(1.0 - M_PI / 2), 1e-9);  // its tangent is +y
  EXPECT_NEAR(s.path.arclength_m, 3.0, 1e-9);
}

/// Every state's margin recomputed from the plan's own footsteps and COM.
void expect_stable_everywhere(const PlanResult& r) {
  std::array<Eigen::Vector3d, 4> feet{};
  ASSERT_GE(r.footsteps.size(), 4u);
  for (int k = 0; k < 4; ++k) feet[index(r.footsteps[k].leg)] = r.footsteps[k].position_W;
  ASSERT_EQ(r.com_track.size(), r.footsteps.size() - 3);
  for (std::size_t step = 0; step < r.com_track.size(); ++step) {
    if (step > 0) {
      const Footstep& f = r.footsteps[3 + step];
      feet[index(f.leg)] = f.position_W;
    }
    // The next leg to lift is the one after the last placed, in 1-4-2-3 order.
    const Leg last = step == 0 ? Leg::kRF : r.footsteps[3 + step].leg;  // start: LH lifts first
    const Leg next = next_in_sequence(last);
    std::array<Eigen::Vector2d, 3> tri;
    int n = 0;
    for (Leg leg : kLegs)
      if (leg != next) tri[n++] = feet[index(leg)].head<2>();
    const Support sup = triangle_support(tri[0], tri[1], tri[2], r.com_track[step].head<2>());
    EXPECT_GE(sup.margin_m, 0.0) << "state " << step;
    EXPECT_NEAR(sup.margin_m, r.margins[step], 1e-9) << "state " << step;
  }
}

TEST(FootstepPlanner, FlatGroundThreeAheadOneLeftSucceedsWithEveryMarginNonNegative) {
  const PlanResult r = FootstepPlanner().plan(request(map(), {1.0, 0.0, 0.0}, {4.0, 1.0}));
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  EXPECT_LE(r.distance_to_goal_m, 0.15);
  EXPECT_GT(r.steps, 20);
  EXPECT_EQ(static_cast<int>(r.scores.size()), r.steps);
  expect_stable_everywhere(r);
  // Footsteps are in the world frame and on the ground the map gives.
  for (const Footstep& f : r.footsteps) EXPECT_EQ(f.position_W.z(), 0.0);
}

TEST(FootstepPlanner, AUTurnToAGoalBehindSucceeds) {
  const PlanResult r = FootstepPlanner().plan(request(map(), {4.0, 0.0, 0.0}, {1.0, 0.5}));
  ASSERT_EQ(r.status, PlanStatus::kSuccess) << r.message;
  expect_stable_everywhere(r);
  // The body turned around: the last heading points along −x.
  const auto& f = r.footsteps;
  Eigen::Vector2d front = Eigen::Vector2d::Zero(), hind = Eigen::Vector2d::Zero();
  std::array<Eigen::Vector3d, 4> last{};
  for (const Footstep& s : f) last[index(s.leg)] = s.position_W;
  front = 0.5 * (last[index(Leg::kLF)] + last[index(Leg::kRF)]).head<2>();
  hind = 0.5 * (last[index(Leg::kLH)] + last[index(Leg::kRH)]).head<2>();
  EXPECT_LT((front - hind).x(), 0.0);
}

// Goals all around a start facing +x, near and far, ahead, aside and
// behind: the planner turns (an arc toward the goal's side, tighter ones for
// near goals aside and behind) and the dead-end check keeps the greedy scorer out of
// stances it cannot leave at the end of a turn.
const std::vector<Eigen::Vector2d> kGoalsAllAround{
    {1.5, 0.0}, {1.0, 0.5},  {4.0, -2.5}, {4.0, 2.5},  {6.5, -1.0},
    {7.0, 0.0}, {5.0, 1.0},  {7.0, 2.5},  {4.0, -1.5}, {2.0, -2.0},
    {2.0, 2.0}, {1.0, -2.0}, {3.0, 0.3},  {3.5, -0.8}, {4.1, 0.55}};

TEST(FootstepPlanner, TurnsToGoalsAllAroundTheStart) {
  const auto m = map();
  const FootstepPlanner planner;
  int avoided = 0;
  for (const Eigen::Vector2d& goal : kGoalsAllAround) {
    PlanRequest q = request(m, {4.0, 0.0, 0.0}, goal);
    const PlanResult r = planner.plan(q);
    ASSERT_EQ(r.status, PlanStatus::kSuccess) << goal.transpose() << ": " << r.message;
    EXPECT_LE(r.distance_to_goal_m, q.goal_tolerance_m);
    expect_stable_everywhere(r);
    // Well off the start heading (> 45°), the body path leaves along it: the
    // robot is not asked to turn on the spot.
    const Eigen::Vector2d first = r.body_path[1] - r.body_path[0];
    const Eigen::Vector2d bearing = goal - Eigen::Vector2d(4.0, 0.0);
    if (std::abs(std::atan2(bearing.y(), bearing.x())) > 0.8) {
      EXPECT_LT(std::abs(std::atan2(first.y(), first.x())), 0.2) << goal.transpose();
    }
    avoided += r.dead_ends_avoided;
  }
  EXPECT_GT(avoided, 0);  // the check did something on these turns
}

TEST(FootstepPlanner, LookaheadZeroLeavesTheScorerAloneAndIsChecked) {
  const auto m = map();
  const FootstepPlanner planner;
  int greedy_successes = 0;
  for (const Eigen::Vector2d& goal : kGoalsAllAround) {
    PlanRequest q = request(m, {4.0, 0.0, 0.0}, goal);
    q.lookahead_steps = 0;
    const PlanResult r = planner.plan(q);
    EXPECT_EQ(r.dead_ends_avoided, 0);
    greedy_successes += r.status == PlanStatus::kSuccess;
  }
  // The greedy scorer alone does not turn to every goal (measured: 10 of 15).
  EXPECT_LT(greedy_successes, static_cast<int>(kGoalsAllAround.size()));
  PlanRequest q = request(m, {1.0, 0.0, 0.0}, {6.0, 0.0});
  for (int bad : {-1, kMaxLookaheadSteps + 1}) {
    q.lookahead_steps = bad;
    const PlanResult r = planner.plan(q);
    EXPECT_EQ(r.status, PlanStatus::kInvalidRequest);
    EXPECT_NE(r.message.find("lookahead_steps"), std::string::npos) << r.message;
  }
}

TEST(FootstepPlanner, ANoReachableFootholdMessageCountsWhyEachActionIsMasked) {
  // The random scorer without the dead-end check walks into such a stance;
  // find one among a few seeds (deterministic: the same seed, the same plan).
  const auto m = map();
  const auto random = make_scorer(ScorerKind::kRandom, nullptr, RobotModel{});
  std::string message;
  for (std::uint64_t seed = 1; seed <= 40 && message.empty(); ++seed) {
    PlanRequest q = request(m, {1.0, 0.0, 0.0}, {6.0, 1.0});
    q.scorer = random;
    q.lookahead_steps = 0;
    q.seed = seed;
    const PlanResult r = FootstepPlanner().plan(q);
    if (r.cause == FailureCause::kNoReachableFoothold) message = r.message;
  }
  ASSERT_FALSE(message.empty()) << "no seed got stuck with every action masked";
  // "... (144 actions: 66 swing_out_of_reach, 61 feet_cross_sides, ...)": the counts add up.
  const std::size_t at = message.find("(144 actions:");
  ASSERT_NE(at, std::string::npos) << message;
  std::istringstream in(message.substr(at + 13));
  int total = 0, count = 0;
  std::string reason;
  while (in >> count >> reason) {
    total += count;
    if (!reason.empty() && (reason.back() == ',' || reason.back() == ')')) reason.pop_back();
    EXPECT_NE(reason, "none") << message;
  }
  EXPECT_EQ(total, 144) << message;
}

TEST(FootstepPlanner, InvalidRequestsReturnAStatusAndAMessageNeverAThrow) {
  const auto m = map('w');
  const FootstepPlanner planner;
  const auto status = [&](PlanRequest q, PlanStatus expected, const std::string& needle) {
    PlanResult r;
    EXPECT_NO_THROW(r = planner.plan(q));
    EXPECT_EQ(r.status, expected) << r.message;
    EXPECT_NE(r.message.find(needle), std::string::npos) << r.message;
  };
  status(request(m, {-2.0, 0.0, 0.0}, {6.0, 0.0}), PlanStatus::kInvalidRequest,
         "start is off the map");
  status(request(m, {1.0, 0.0, 0.0}, {9.0, 0.0}), PlanStatus::kInvalidRequest,
         "goal is off the map");
  // A goal on top of the 1 m wall: the body could stand there, but never get up.
  status(request(m, {1.0, 0.0, 0.0}, {4.0, -1.0}), PlanStatus::kNoBodyPath, "not connected");
  EXPECT_EQ(planner.plan(request(m, {1.0, 0.0, 0.0}, {4.0, -1.0})).cause,
            FailureCause::kGoalUnreachable);
  status(request(m, {std::nan(""), 0.0, 0.0}, {6.0, 0.0}), PlanStatus::kInvalidRequest,
         "not finite");
  status(request(m, {1.0, 0.0, 0.0}, {std::nan(""), 0.0}), PlanStatus::kInvalidRequest,
         "not finite");
  status(request(nullptr, {1.0, 0.0, 0.0}, {6.0, 0.0}), PlanStatus::kInvalidRequest,
         "no foothold map");
  PlanRequest q = request(m, {1.0, 0.0, 0.0}, {6.0, 0.0});
  q.max_steps = 0;
  status(q, PlanStatus::kInvalidRequest, "step budget");
  q = request(m, {1.0, 0.0, 0.0}, {6.0, 0.0});
  q.robot.thigh_length_m = 0.0;
  status(q, PlanStatus::kInvalidRequest, "thigh_length_m");
  q = request(m, {1.0, 0.0, 0.0}, {6.0, 0.0});
  q.max_steps = 5;
  status(q, PlanStatus::kBudgetExhausted, "step budget ran out");
  q = request(m, {1.0, 0.0, 0.0}, {6.0, 0.0});
  q.max_time_s = 1e-9;  // spent before the first step
  status(q, PlanStatus::kBudgetExhausted, "time budget ran out");
  EXPECT_EQ(planner.plan(q).cause, FailureCause::kTimeBudget);
  // A goal enclosed by gaps: no body path.
  const auto enclosed = [] {
    HeightGrid g = flat_8_by_6();
    for (int j = 0; j < g.geometry.ny; ++j)
      for (int i = 0; i < g.geometry.nx; ++i)
        if (std::abs(g.geometry.centre_W(i, j).x() - 4.0) < 0.3) g.at(i, j) = std::nanf("");
    return std::make_shared<FootholdMap>(FootholdMap::from_heights(g));
  }();
  // The gap is 0.6 m wide: wider than the small robot's stride, refused
  // before a foothold is ranked, naming where the body gets to.
  status(request(enclosed, {1.0, 0.0, 0.0}, {6.0, 0.0}), PlanStatus::kNoBodyPath,
         "at (3.72, 0.00); beyond it: no footholds (a gap)");
  // Found by fuzz_plan_request: a finite but absurd body (1e200 m) overflowed
  // the footprint's cell count (undefined behaviour, caught by UBSan's
  // float-cast-overflow check in the asan preset). Nothing is traversable.
  q = request(m, {1.0, 0.0, 0.0}, {6.0, 0.0});
  q.robot.body_length_m = 1e200;
  const PlanResult huge = planner.plan(q);
  EXPECT_NE(huge.status, PlanStatus::kSuccess) << huge.message;
  EXPECT_FALSE(huge.message.empty());
}

TEST(FootstepPlanner, EightThreadsOnOneMapPlanTheSameAsSerial) {
  const auto m = map('w');
  const std::vector<PlanRequest> requests{
      request(m, {1.0, -1.0, 0.0}, {6.0, -1.0}), request(m, {1.0, 2.0, 0.0}, {6.0, 2.0}),
      request(m, {6.5, 2.0, 3.1}, {1.5, 2.2}),   request(m, {2.0, 0.0, 0.5}, {3.0, 2.0}),
      request(m, {1.0, -2.0, 0.2}, {6.5, 1.0}),  request(m, {6.5, -2.0, 3.0}, {1.5, -1.5}),
      request(m, {2.5, 1.0, -0.3}, {6.0, 0.0}),  request(m, {1.5, 0.5, 0.0}, {6.5, 2.5})};
  const FootstepPlanner planner;
  std::vector<PlanResult> serial;
  for (const auto& q : requests) serial.push_back(planner.plan(q));
  std::vector<PlanResult> parallel(requests.size());
  {
    std::vector<std::jthread> pool;
    for (std::size_t k = 0; k < requests.size(); ++k)
      pool.emplace_back([&, k] { parallel[k] = planner.plan(requests[k]); });
  }
  for (std::size_t k = 0; k < requests.size(); ++k) {
    EXPECT_EQ(parallel[k].status, serial[k].status) << k;
    EXPECT_EQ(parallel[k].body_path, serial[k].body_path) << k;
    ASSERT_EQ(parallel[k].footsteps.size(), serial[k].footsteps.size()) << k;
    for (std::size_t s = 0; s < serial[k].footsteps.size(); ++s)
      EXPECT_EQ(parallel[k].footsteps[s].position_W, serial[k].footsteps[s].position_W);
  }
  // Not a vacuous comparison: every plan took steps.
  for (const auto& r : serial) EXPECT_GT(r.steps, 10) << r.message;
}

TEST(PlanIo, JsonHasStatusMessageAndFootstepsInTheMapFrame) {
  const PlanRequest q = request(map(), {1.0, 0.0, 0.0}, {2.5, 0.0});
  const PlanResult r = FootstepPlanner().plan(q);
  const std::string j = plan_to_json(r, q);
  EXPECT_NE(j.find("\"format\": \"footfall.plan\""), std::string::npos);
  EXPECT_NE(j.find("\"status\": \"success\""), std::string::npos);
  EXPECT_NE(j.find("\"frame_id\": \"map\""), std::string::npos);
  EXPECT_NE(j.find("\"leg\": \"LH\""), std::string::npos);
  for (std::string_view s :
       {"success", "fell", "stuck", "no_body_path", "invalid_request", "budget_exhausted"})
    EXPECT_EQ(to_string(plan_status_from_string(s)), s);
}

}  // namespace
}  // namespace footfall::planners

namespace footfall::planners {
namespace {

/// The flat map with a hole of `radius` (no support) around `centre`.
std::shared_ptr<FootholdMap> holed_map(const Eigen::Vector2d& centre, double radius) {
  HeightGrid g = flat_8_by_6();
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i)
      if ((g.geometry.centre_W(i, j) - centre).norm() < radius) g.at(i, j) = std::nanf("");
  return std::make_shared<FootholdMap>(FootholdMap::from_heights(g));
}

TEST(FootstepPlanner, AGoalInAHoleIsBlockedAndAStartOverASmallHoleIsMoved) {
  const FootstepPlanner planner;
  // A 1 m hole around the goal: no body pose stands within the tolerance.
  const PlanResult blocked =
      planner.plan(request(holed_map({5.0, 0.0}, 0.5), {1.0, 0.0, 0.0}, {5.0, 0.0}));
  EXPECT_EQ(blocked.cause, FailureCause::kGoalBlocked) << blocked.message;
  EXPECT_EQ(blocked.status, PlanStatus::kInvalidRequest);
  // A 5 cm hole under the LF foot of the start stance: the start moves a few
  // centimetres, and the plan goes on from there.
  const RobotModel robot;
  const Eigen::Vector2d lf = Eigen::Vector2d(1.0, 0.0) + robot.hip_B(Leg::kLF);
  const PlanResult moved = planner.plan(request(holed_map(lf, 0.05), {1.0, 0.0, 0.0}, {3.0, 0.0}));
  EXPECT_EQ(moved.status, PlanStatus::kSuccess) << moved.message;
  EXPECT_TRUE(moved.start_replaced);
  EXPECT_GT((moved.start - Eigen::Vector3d(1.0, 0.0, 0.0)).norm(), 0.0);
  EXPECT_LE((moved.start - Eigen::Vector3d(1.0, 0.0, 0.0)).norm(), 0.25 * robot.body_length_m);
  // With re-placing off, the same start is refused.
  PlanRequest q = request(holed_map(lf, 0.05), {1.0, 0.0, 0.0}, {3.0, 0.0});
  q.start_replace_radius_m = 0.0;
  const PlanResult refused = planner.plan(q);
  EXPECT_EQ(refused.cause, FailureCause::kStartBlocked) << refused.message;
}

TEST(FootstepPlanner, AStartThatNoSmallShiftFreesIsTurned) {
  // A 3 cm hole under the RH foot, and a re-place radius of 2 cm: no shift
  // gets the foot off the hole and its edge, a turn of the body does (the
  // foot is 0.2 m from the COM, so 15 degrees move it 5 cm).
  const FootstepPlanner planner;
  const RobotModel robot;
  const Eigen::Vector2d rh = Eigen::Vector2d(1.0, 0.0) + robot.hip_B(Leg::kRH);
  PlanRequest q = request(holed_map(rh, 0.03), {1.0, 0.0, 0.0}, {3.0, 0.0});
  q.start_replace_radius_m = 0.02;
  const PlanResult turned = planner.plan(q);
  EXPECT_EQ(turned.status, PlanStatus::kSuccess) << turned.message;
  EXPECT_TRUE(turned.start_replaced);
  EXPECT_NE(turned.start.z(), 0.0);
  EXPECT_LE(std::abs(turned.start.z()), 20.0 * std::numbers::pi / 180.0 + 1e-12);
  EXPECT_LE((turned.start.head<2>() - Eigen::Vector2d(1.0, 0.0)).norm(), 0.02 + 1e-12);
}

TEST(FootstepPlanner, GreedyIsLookaheadZeroAndTheSearchReachesTheGoal) {
  const auto m = map();
  const FootstepPlanner planner;
  PlanRequest greedy = request(m, {1.0, 0.0, 0.0}, {5.0, 0.5});
  greedy.search = FootstepSearchKind::kGreedy;
  PlanRequest zero = greedy;
  zero.search = FootstepSearchKind::kLookahead;
  zero.lookahead_steps = 0;
  const PlanResult a = planner.plan(greedy), b = planner.plan(zero);
  ASSERT_EQ(a.footsteps.size(), b.footsteps.size());
  for (std::size_t k = 0; k < a.footsteps.size(); ++k)
    EXPECT_EQ(a.footsteps[k].position_W, b.footsteps[k].position_W);
  PlanRequest astar = greedy;
  astar.search = FootstepSearchKind::kAstar;
  const PlanResult s = planner.plan(astar);
  EXPECT_EQ(s.status, PlanStatus::kSuccess) << s.message;
  EXPECT_GT(s.expansions, 0);
  EXPECT_EQ(s.footsteps.size(), static_cast<std::size_t>(s.steps) + 4);
  for (double margin : s.margins) EXPECT_GE(margin, 0.0);
  EXPECT_EQ(planner.plan(astar).footsteps.size(), s.footsteps.size());  // deterministic
  EXPECT_THROW((void)footstep_search_from_string("dijkstra"), Error);
  for (std::string_view name : footstep_search_names())
    EXPECT_EQ(to_string(footstep_search_from_string(name)), name);
  // A search that cannot move names where the plan ends and what is there.
  PlanRequest starved = astar;
  starved.astar.window.max_expansions = 1;
  starved.astar.max_retries = 0;
  const PlanResult stopped = planner.plan(starved);
  EXPECT_EQ(stopped.status, PlanStatus::kBudgetExhausted) << stopped.message;
  EXPECT_NE(stopped.message.find("window 1 made no progress"), std::string::npos);
  EXPECT_NE(stopped.message.find("; it ends at (1."), std::string::npos) << stopped.message;
  EXPECT_NE(stopped.message.find("where LH has 144 actions:"), std::string::npos);
  astar.astar.window.initial_weight = 0.5;
  const PlanResult bad = planner.plan(astar);
  EXPECT_EQ(bad.status, PlanStatus::kInvalidRequest);
  EXPECT_NE(bad.message.find("weight"), std::string::npos) << bad.message;
}

}  // namespace
}  // namespace footfall::planners
