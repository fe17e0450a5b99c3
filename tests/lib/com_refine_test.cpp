#include "footfall/stability/com_refine.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "footfall/model/rng.hpp"
#include "footfall/model/stance.hpp"
#include "footfall/stability/com_rule.hpp"
#include "footfall/stability/support_triangle.hpp"

namespace footfall {
namespace {

// maximise −(x−1)² − (y−2)² subject to x + y ≤ 2: optimum (0.5, 1.5).
class Quadratic final : public SmoothProblem {
 public:
  int dimension() const override { return 2; }
  int constraint_count() const override { return 1; }
  double objective(std::span<const double> x, std::span<double> g) const override {
    if (!g.empty()) {
      g[0] = -2 * (x[0] - 1);
      g[1] = -2 * (x[1] - 2);
    }
    return -(x[0] - 1) * (x[0] - 1) - (x[1] - 2) * (x[1] - 2);
  }
  double constraint(int, std::span<const double> x, std::span<double> g) const override {
    if (!g.empty()) g[0] = g[1] = 1.0;
    return x[0] + x[1] - 2.0;
  }
};

TEST(SlsqpAdapter, FindsTheConstrainedOptimum) {
  const SolverResult r = maximise_slsqp(Quadratic{}, {0.0, 0.0}, {-5, -5}, {5, 5}, {});
  EXPECT_EQ(r.status, SolverStatus::kConverged);
  EXPECT_NEAR(r.x[0], 0.5, 1e-6);
  EXPECT_NEAR(r.x[1], 1.5, 1e-6);
  EXPECT_GT(r.evaluations, 0);
}

TEST(SlsqpAdapter, BadInputIsAStatusNotAThrow) {
  const Quadratic q;
  EXPECT_EQ(maximise_slsqp(q, {9.0, 0.0}, {-5, -5}, {5, 5}, {}).status,
            SolverStatus::kInvalidArguments);  // start outside the bounds
  EXPECT_EQ(maximise_slsqp(q, {0.0}, {-5, -5}, {5, 5}, {}).status,
            SolverStatus::kInvalidArguments);  // wrong size
  EXPECT_EQ(maximise_slsqp(q, {0.0, 0.0}, {1, 1}, {-1, -1}, {}).status,
            SolverStatus::kInvalidArguments);  // empty bounds
  SolverOptions tight;
  tight.max_evaluations = 1;
  EXPECT_EQ(maximise_slsqp(q, {0.0, 0.0}, {-5, -5}, {5, 5}, tight).status,
            SolverStatus::kMaxEvaluations);
}

/// A random stance of the small robot: feet up to 3 cm from under their
/// hips, the body over the feet's centroid, a random next leg.
ComShiftInput random_input(Rng& rng, const RefineOptions& options) {
  const RobotModel robot;
  std::array<Eigen::Vector3d, 4> feet;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (Leg leg : kLegs) {
    const Eigen::Vector2d h = robot.hip_B(leg);
    feet[index(leg)] = {h.x() + 0.06 * (rng.uniform01() - 0.5),
                        h.y() + 0.06 * (rng.uniform01() - 0.5), 0.0};
    centroid += 0.25 * feet[index(leg)].head<2>();
  }
  const Leg next = kLegs[rng.uniform_int(4)];
  const BodyPose pose = body_following_feet(robot, feet, centroid);
  const Eigen::Matrix3d R = pose.R_WB();
  const Eigen::Vector2d heading(std::cos(pose.yaw_rad), std::sin(pose.yaw_rad));
  return make_com_shift_input(robot, feet, next, R, pose.p_WB.z(), heading, centroid, centroid,
                              robot.grid_cell_m, options);
}

TEST(RefineCom, NeverWorseThanTheOtherRulesWhereTheyAreFeasible) {
  for (double pull : {0.0, 0.5}) {
    RefineOptions o;
    o.pull_weight_per_m = pull;
    Rng rng(2024);
    int compared = 0;
    for (int trial = 0; trial < 300; ++trial) {
      const ComShiftInput in = random_input(rng, o);
      ASSERT_TRUE(in.valid);
      const ComRefinement r = refine_com(in, o);
      ASSERT_TRUE(refine_feasible(in, r.com_xy)) << trial;
      const double best = refine_objective(in, r.com_xy, pull);
      EXPECT_NEAR(best, r.objective, 1e-12);
      const Leg next = kLegs[in.next_leg];
      for (ComRule rule : {ComRule::kIncentre, ComRule::kCentroid, ComRule::kFixed}) {
        const Eigen::Vector2d p =
            com_target(rule, in.p_WF, next, in.from_xy, {1.0, 0.0}, ComRuleOptions{});
        if (!refine_feasible(in, p)) continue;
        ++compared;
        EXPECT_GE(best, refine_objective(in, p, pull) - 1e-12)
            << "trial " << trial << " rule " << to_string(rule);
      }
    }
    EXPECT_GT(compared, 500);
  }
}

TEST(RefineCom, WithinAMillimetreOfBruteForce) {
  RefineOptions o;
  o.pull_weight_per_m = 0.0;  // the margin alone: a unique optimum to find by search
  Rng rng(7);
  for (int trial = 0; trial < 40; ++trial) {
    const ComShiftInput in = random_input(rng, o);
    const ComRefinement r = refine_com(in, o);
    double grid_best = -std::numeric_limits<double>::infinity();
    Eigen::Vector2d grid_arg = Eigen::Vector2d::Zero();
    Eigen::Vector2d lo = in.t1[0], hi = in.t1[0];
    for (const auto& v : in.t1) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    for (double x = lo.x(); x <= hi.x(); x += 0.001) {
      for (double y = lo.y(); y <= hi.y(); y += 0.001) {
        const Eigen::Vector2d p(x, y);
        if (!refine_feasible(in, p)) continue;
        const double f = refine_objective(in, p, 0.0);
        if (f > grid_best) {
          grid_best = f;
          grid_arg = p;
        }
      }
    }
    ASSERT_TRUE(std::isfinite(grid_best)) << trial;
    // The objective is a margin, a length: the solver's is at least the
    // grid's (a 1 mm grid can only undershoot the optimum, by < 0.71 mm since
    // the margin is 1-Lipschitz) and within 1 mm of it. The points themselves
    // may differ by more where the optimum is flat along a reach limit.
    EXPECT_GE(r.objective, grid_best - 1e-9) << trial;
    EXPECT_LE(r.objective - grid_best, 1e-3) << trial;
    EXPECT_LT((r.com_xy - grid_arg).norm(), 5e-3) << trial;
  }
}

TEST(RefineCom, ConstraintsHoldAtTheSolution) {
  RefineOptions o;
  Rng rng(99);
  for (int trial = 0; trial < 100; ++trial) {
    const ComShiftInput in = random_input(rng, o);
    const ComRefinement r = refine_com(in, o);
    const std::array<Eigen::Vector2d, 4> feet{in.p_WF[0].head<2>(), in.p_WF[1].head<2>(),
                                              in.p_WF[2].head<2>(), in.p_WF[3].head<2>()};
    EXPECT_GE(polygon_support(feet, r.com_xy).margin_m, -1e-9);  // path inside the polygon
    for (int leg = 0; leg < 4; ++leg) {
      const Eigen::Vector3d body(r.com_xy.x(), r.com_xy.y(), in.body_z);
      EXPECT_LE((in.p_WF[leg] - body - in.hip_off_W[leg]).norm(), in.reach_m + 1e-9);
    }
    const Eigen::Vector3d body(r.com_xy.x(), r.com_xy.y(), in.body_z);
    EXPECT_LE((in.landing_W - body - in.hip_off_W[in.next_leg]).norm(), in.reach_m + 1e-9);
    EXPECT_GT(r.margin_m, 0.0);
  }
}

TEST(RefineCom, InfeasibleStancesFallBackWithoutThrowing) {
  RefineOptions o;
  Rng rng(5);
  ComShiftInput degenerate = random_input(rng, o);
  for (auto& v : degenerate.t1) v = Eigen::Vector2d(v.x(), 0.0);  // collinear feet
  degenerate.valid = false;
  ComRefinement r;
  EXPECT_NO_THROW(r = refine_com(degenerate, o));
  EXPECT_TRUE(r.fell_back);
  EXPECT_EQ(r.com_xy, degenerate.from_xy);

  ComShiftInput unreachable = random_input(rng, o);
  unreachable.reach_m = 0.05;  // no COM position lets every foot reach
  EXPECT_NO_THROW(r = refine_com(unreachable, o));
  EXPECT_TRUE(r.fell_back);
  EXPECT_FALSE(refine_feasible(unreachable, r.com_xy));
  EXPECT_TRUE(std::isfinite(r.objective));
}

}  // namespace
}  // namespace footfall
