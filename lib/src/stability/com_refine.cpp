#include "footfall/stability/com_refine.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "footfall/stability/support_polygon.hpp"
#include "footfall/stability/support_triangle.hpp"

namespace footfall {

namespace {

constexpr double kFeasibilityTolerance = 1e-9;
constexpr double kTieTolerance = 1e-12;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}

/// Orients a triangle counter-clockwise; false when it is degenerate.
bool make_ccw(std::array<Eigen::Vector2d, 3>& t) {
  const double c = cross(t[1] - t[0], t[2] - t[0]);
  if (std::abs(c) <= 1e-14) return false;
  if (c < 0) std::swap(t[1], t[2]);
  return true;
}

Eigen::Vector2d inward_normal(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d d = b - a;
  return Eigen::Vector2d(-d.y(), d.x()) / d.norm();  // left of a→b: inside a CCW polygon
}

/// |foot − hip(p)|² − reach² for reach constraint k: legs 0..3, then (k = 4)
/// the next leg's landing point.
double reach_excess(const ComShiftInput& in, int k, const Eigen::Vector2d& p,
                    Eigen::Vector3d* p_HF_out = nullptr) {
  const Eigen::Vector3d body(p.x(), p.y(), in.body_z);
  const int leg = k < 4 ? k : in.next_leg;
  const Eigen::Vector3d& foot = k < 4 ? in.p_WF[leg] : in.landing_W;
  const Eigen::Vector3d p_HF = foot - body - in.hip_off_W[leg];
  if (p_HF_out) *p_HF_out = p_HF;
  return p_HF.squaredNorm() - in.reach_m * in.reach_m;
}

}  // namespace

ComShiftInput make_com_shift_input(const RobotModel& robot,
                                   const std::array<Eigen::Vector3d, 4>& p_WF, Leg next_leg,
                                   const Eigen::Matrix3d& R_WB, double body_z,
                                   const Eigen::Vector2d& heading, const Eigen::Vector2d& from_xy,
                                   const Eigen::Vector2d& nominal_xy, double cell_m,
                                   const RefineOptions& options) {
  ComShiftInput in;
  in.p_WF = p_WF;
  in.body_z = body_z;
  in.reach_m = options.reach_slack * robot.leg_length_m();
  in.from_xy = from_xy;
  in.nominal_xy = nominal_xy;
  for (Leg leg : kLegs) {
    const Eigen::Vector2d h = robot.hip_B(leg);
    in.hip_off_W[index(leg)] = R_WB * Eigen::Vector3d(h.x(), h.y(), 0.0);
  }
  // The next leg's nominal landing: under its hip at the nominal body
  // position, a few cells ahead, at its current height.
  in.next_leg = index(next_leg);
  in.landing_W = p_WF[in.next_leg];
  in.landing_W.head<2>() = nominal_xy + in.hip_off_W[in.next_leg].head<2>() +
                           options.nominal_step_cells * cell_m * heading;
  in.t1 = support_triangle(p_WF, next_leg);
  std::array<Eigen::Vector2d, 4> feet_xy;
  for (int i = 0; i < 4; ++i) feet_xy[i] = p_WF[i].head<2>();
  in.hull_size = convex_hull(feet_xy, in.hull);
  in.valid = make_ccw(in.t1) && in.hull_size >= 3;
  return in;
}

double swing_margin(const ComShiftInput& in, const Eigen::Vector2d& p) {
  return triangle_support(in.t1[0], in.t1[1], in.t1[2], p).margin_m;
}

double refine_objective(const ComShiftInput& in, const Eigen::Vector2d& p, double pull_weight) {
  return swing_margin(in, p) - pull_weight * (p - in.nominal_xy).squaredNorm();
}

bool refine_feasible(const ComShiftInput& in, const Eigen::Vector2d& p) {
  if (!in.valid || !p.allFinite()) return false;
  for (int i = 0; i < in.hull_size; ++i) {
    const Eigen::Vector2d& a = in.hull[i];
    const Eigen::Vector2d& b = in.hull[(i + 1) % in.hull_size];
    if (inward_normal(a, b).dot(p - a) < -kFeasibilityTolerance) return false;
  }
  for (int k = 0; k < 5; ++k)
    if (reach_excess(in, k, p) > kFeasibilityTolerance) return false;
  return true;
}

ComShiftProblem::ComShiftProblem(const ComShiftInput& in, double pull_weight)
    : in_(in), w_(pull_weight) {
  for (int k = 0; k < 3; ++k)
    tri_edges_[k] = {in.t1[k], inward_normal(in.t1[k], in.t1[(k + 1) % 3])};
  for (int k = 0; k < in.hull_size; ++k)
    hull_edges_[k] = {in.hull[k], inward_normal(in.hull[k], in.hull[(k + 1) % in.hull_size])};
}

int ComShiftProblem::constraint_count() const { return 3 + in_.hull_size + 5; }

double ComShiftProblem::objective(std::span<const double> x, std::span<double> grad) const {
  const double dx = x[0] - in_.nominal_xy.x(), dy = x[1] - in_.nominal_xy.y();
  if (!grad.empty()) {
    grad[0] = -2.0 * w_ * dx;
    grad[1] = -2.0 * w_ * dy;
    grad[2] = 1.0;
  }
  return x[2] - w_ * (dx * dx + dy * dy);
}

double ComShiftProblem::constraint(int i, std::span<const double> x, std::span<double> grad) const {
  const Eigen::Vector2d p(x[0], x[1]);
  if (i < 3 + in_.hull_size) {
    const bool triangle = i < 3;
    const Edge& e = triangle ? tri_edges_[i] : hull_edges_[i - 3];
    if (!grad.empty()) {
      grad[0] = -e.n.x();
      grad[1] = -e.n.y();
      grad[2] = triangle ? 1.0 : 0.0;
    }
    // Triangle edge: t ≤ n̂·(p − a).  Polygon edge: 0 ≤ n̂·(p − a).
    return (triangle ? x[2] : 0.0) - e.n.dot(p - e.a);
  }
  Eigen::Vector3d p_HF;
  const double g = reach_excess(in_, i - 3 - in_.hull_size, p, &p_HF);
  if (!grad.empty()) {  // d|f − (p, z) − h|² / dp = −2 (f − (p, z) − h)_xy
    grad[0] = -2.0 * p_HF.x();
    grad[1] = -2.0 * p_HF.y();
    grad[2] = 0.0;
  }
  return g;
}

ComRefinement refine_com(const ComShiftInput& in, const RefineOptions& options) {
  ComRefinement best;
  best.com_xy = in.from_xy;
  best.fell_back = true;
  best.objective = -std::numeric_limits<double>::infinity();
  const double w = options.pull_weight_per_m;
  const auto consider = [&](const Eigen::Vector2d& p, bool from_solver) {
    if (!refine_feasible(in, p)) return;
    const double f = refine_objective(in, p, w);
    // A warm-start candidate must beat the solver's point by more than
    // rounding: at a kink optimum (the incentre itself) the two tie.
    if (f > best.objective + (from_solver ? 0.0 : kTieTolerance)) {
      best.objective = f;
      best.com_xy = p;
      best.fell_back = !from_solver;
    }
  };
  if (!in.valid) return best;
  const Eigen::Vector2d incentre = triangle_incentre(in.t1[0], in.t1[1], in.t1[2]);
  const double L = in.reach_m;
  const std::vector<double> lower{in.from_xy.x() - L, in.from_xy.y() - L, -L};
  const std::vector<double> upper{in.from_xy.x() + L, in.from_xy.y() + L, L};
  std::vector<double> x0{incentre.x(), incentre.y(), std::clamp(swing_margin(in, incentre), -L, L)};
  x0[0] = std::clamp(x0[0], lower[0], upper[0]);
  x0[1] = std::clamp(x0[1], lower[1], upper[1]);
  const ComShiftProblem problem(in, w);
  const SolverResult r = maximise_slsqp(problem, x0, lower, upper, options.solver);
  best.solver = r.status;
  best.evaluations = r.evaluations;
  if (r.status == SolverStatus::kConverged || r.status == SolverStatus::kMaxEvaluations ||
      r.status == SolverStatus::kRoundoffLimited)
    consider({r.x[0], r.x[1]}, true);
  // Never worse than the rules it refines: keep the best feasible candidate.
  consider(incentre, false);
  consider(triangle_centroid(in.t1[0], in.t1[1], in.t1[2]), false);
  consider(in.from_xy, false);
  if (std::isfinite(best.objective)) {
    best.margin_m = swing_margin(in, best.com_xy);
  } else {
    best.margin_m = swing_margin(in, in.from_xy);
    best.objective = refine_objective(in, in.from_xy, w);
  }
  return best;
}

}  // namespace footfall
