#pragma once
/// @file
/// The `refine` COM rule (issue 4): between steps, move the COM to maximise
/// the margin of the support triangle the next leg swings over, with every
/// foot within reach, the next leg's nominal landing point within reach of its
/// hip (so the coming step stays possible), the straight COM path inside the
/// four-foot polygon, and a pull toward the nominal body position.
///
/// Why not "the smaller of the margins of the next two triangles", as first
/// specified: in the 1-4-2-3 crawl consecutive support triangles share one
/// edge (a diagonal) and lie on opposite sides of it, so that minimum is ≤ 0
/// everywhere and its optimum is a COM on the diagonal — a fall. The COM
/// crosses the diagonal in the four-foot phase between the swings; what the
/// next swing needs from this COM is only that its leg can reach its landing.

#include <Eigen/Core>
#include <array>

#include "footfall/model/leg.hpp"
#include "footfall/model/robot_model.hpp"
#include "footfall/stability/smooth_problem.hpp"

namespace footfall {

/// The parameters of the `refine` rule.
struct RefineOptions {
  double pull_weight_per_m{0.5};  ///< objective t − w·|p − p_nominal|² [1/m]
  double reach_slack{0.97};       ///< feet within slack × leg length of their hips
  int nominal_step_cells{3};      ///< the next leg lands this many grid cells ahead of its hip
  SolverOptions solver{};         ///< tolerances and budget of the SLSQP solve
};

/// The data of one COM-shift problem, with the body orientation and height
/// fixed (they follow the feet, not the COM).
struct ComShiftInput {
  std::array<Eigen::Vector2d, 3> t1{};                 ///< support while the next leg swings (CCW)
  Eigen::Vector3d landing_W{Eigen::Vector3d::Zero()};  ///< the next leg's nominal landing
  int next_leg{0};                                     ///< index of the next leg
  std::array<Eigen::Vector2d, 8> hull{};               ///< four-foot support polygon (CCW)
  int hull_size{0};                            ///< vertices of `hull` in use (3 or 4 when valid)
  std::array<Eigen::Vector3d, 4> p_WF{};       ///< feet
  std::array<Eigen::Vector3d, 4> hip_off_W{};  ///< R_WB · hip_B per leg
  double body_z{0.0};                          ///< body height in W, fixed during the shift [m]
  double reach_m{0.0};                         ///< slack × leg length
  Eigen::Vector2d from_xy{Eigen::Vector2d::Zero()};     ///< the COM before the shift [m]
  Eigen::Vector2d nominal_xy{Eigen::Vector2d::Zero()};  ///< where the pull draws the COM [m]
  bool valid{false};  ///< false when a triangle or the polygon is degenerate
};

/// Builds the problem for the stance after a foot landed. `heading` is the
/// unit vector (cos yaw, sin yaw); `nominal_xy` the body position the pull
/// draws toward; `cell_m` the action grid's cell.
ComShiftInput make_com_shift_input(const RobotModel& robot,
                                   const std::array<Eigen::Vector3d, 4>& p_WF, Leg next_leg,
                                   const Eigen::Matrix3d& R_WB, double body_z,
                                   const Eigen::Vector2d& heading, const Eigen::Vector2d& from_xy,
                                   const Eigen::Vector2d& nominal_xy, double cell_m,
                                   const RefineOptions& options);

/// Signed margin of the swing triangle t1 at `p` [m].
double swing_margin(const ComShiftInput& in, const Eigen::Vector2d& p);
/// margin − w·|p − nominal|²: the quantity `refine` maximises.
double refine_objective(const ComShiftInput& in, const Eigen::Vector2d& p, double pull_weight);
/// True when `p` is inside the four-foot polygon, every foot within reach and
/// the next leg's landing within reach of its hip.
bool refine_feasible(const ComShiftInput& in, const Eigen::Vector2d& p);

/// The problem as plain code: x = (p_x, p_y, t), maximise t − w·|p − p_nom|²
/// subject to t ≤ n̂ᵢ·(p − aᵢ) for the three edges of t1 (max–min through the
/// auxiliary t), p inside the polygon (its edges), |foot − hip(p)|² ≤ reach²
/// for each leg, and the same for the next leg's landing point.
class ComShiftProblem final : public SmoothProblem {
 public:
  /// Keeps a reference to `in`, which must outlive the problem; `pull_weight`
  /// is w above [1/m].
  ComShiftProblem(const ComShiftInput& in, double pull_weight);
  /// 3: the COM's x and y and the auxiliary margin t.
  int dimension() const override { return 3; }
  /// Three triangle edges, then the polygon's edges, then five reach limits
  /// (four feet and the next leg's landing).
  int constraint_count() const override;
  double objective(std::span<const double> x, std::span<double> grad) const override;
  double constraint(int i, std::span<const double> x, std::span<double> grad) const override;

 private:
  struct Edge {
    Eigen::Vector2d a, n;  ///< a point and the inward unit normal
  };
  const ComShiftInput& in_;
  double w_;
  std::array<Edge, 3> tri_edges_{};
  std::array<Edge, 8> hull_edges_{};
};

/// What `refine` chose.
struct ComRefinement {
  Eigen::Vector2d com_xy{Eigen::Vector2d::Zero()};  ///< the COM to shift to, in W [m]
  double margin_m{0.0};                             ///< swing-triangle margin at com_xy
  /// refine_objective at com_xy; at the old COM when no candidate was feasible.
  double objective{0.0};
  /// How the solve ended; kFailure when it did not run (a degenerate input).
  SolverStatus solver{SolverStatus::kFailure};
  int evaluations{0};  ///< objective evaluations the solver spent
  /// The solver failed or its point broke a constraint: `com_xy` is the best
  /// feasible warm-start candidate (incentre, centroid or the old COM) instead.
  bool fell_back{false};
};

/// Solves from the incentre of t1 and keeps the best feasible point among the
/// solver's, the incentre's and the centroid's. Never throws.
ComRefinement refine_com(const ComShiftInput& in, const RefineOptions& options);

}  // namespace footfall
