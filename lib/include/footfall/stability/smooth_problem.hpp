#pragma once
/// @file
/// A smooth constrained maximisation, written as plain code, and the one
/// solver adapter that hands it to NLopt (whose headers stay in its .cpp).

#include <span>
#include <string_view>
#include <vector>

namespace footfall {

/// maximise f(x) subject to g_i(x) ≤ 0, with analytic gradients.
class SmoothProblem {
 public:
  virtual ~SmoothProblem() = default;
  /// The number of variables, the size of x.
  virtual int dimension() const = 0;
  /// The number of constraints g_i, i = 0..constraint_count()−1.
  virtual int constraint_count() const = 0;
  /// f(x); fills `grad` (size dimension()) when it is not empty.
  virtual double objective(std::span<const double> x, std::span<double> grad) const = 0;
  /// g_i(x); fills `grad` when it is not empty.
  virtual double constraint(int i, std::span<const double> x, std::span<double> grad) const = 0;
};

/// Every way a solve can end; NLopt's result codes map onto these.
enum class SolverStatus : std::uint8_t {
  kConverged,         ///< a tolerance (x or f) was reached
  kMaxEvaluations,    ///< stopped by the evaluation budget
  kRoundoffLimited,   ///< no further progress possible in floating point
  kForcedStop,        ///< a callback asked to stop
  kInvalidArguments,  ///< bad bounds, start point or sizes
  kFailure,           ///< any other solver failure (including out of memory)
};
/// The status's name ("max_evaluations").
std::string_view to_string(SolverStatus status);

/// Stopping rules and tolerances of one solve.
struct SolverOptions {
  double xtol_abs{1e-6};     ///< stop when every variable moves less than this (the units of x)
  double ftol_abs{1e-10};    ///< stop when the objective changes less than this
  int max_evaluations{200};  ///< objective evaluations before giving up
  double constraint_tolerance{1e-10};  ///< g_i(x) up to this counts as satisfied
};

/// The outcome of one solve.
struct SolverResult {
  std::vector<double> x;  ///< best point the solver returned (the start on invalid input)
  double value{0.0};      ///< f at x, the best value the solver found
  SolverStatus status{SolverStatus::kFailure};  ///< how the solve ended
  int evaluations{0};                           ///< objective evaluations spent
};

/// Maximises with NLopt's SLSQP from `x0` inside the bounds. Never throws for
/// solver failures: they come back as a status. Infeasibility is *not*
/// reported by SLSQP (it may return "converged" at an infeasible point), so
/// callers must check the constraints at the result.
SolverResult maximise_slsqp(const SmoothProblem& problem, std::vector<double> x0,
                            const std::vector<double>& lower, const std::vector<double>& upper,
                            const SolverOptions& options);

}  // namespace footfall
