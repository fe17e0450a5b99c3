// The only file that includes NLopt. It maps SmoothProblem onto NLopt's C API
// (no exceptions cross the callbacks) and every nlopt_result onto SolverStatus.

#include <nlopt.h>

#include <array>
#include <memory>

#include "footfall/stability/smooth_problem.hpp"

namespace footfall {

std::string_view to_string(SolverStatus status) {
  static constexpr std::array<std::string_view, 6> kNames{"converged",         "max_evaluations",
                                                          "roundoff_limited",  "forced_stop",
                                                          "invalid_arguments", "failure"};
  return kNames[static_cast<std::size_t>(status)];
}

namespace {

struct Context {
  const SmoothProblem* problem;
  int evaluations{0};
};

struct ConstraintData {
  Context* context;
  int index;
};

double objective_cb(unsigned n, const double* x, double* grad, void* data) {
  auto* c = static_cast<Context*>(data);
  ++c->evaluations;
  return c->problem->objective({x, n}, grad ? std::span<double>(grad, n) : std::span<double>());
}

double constraint_cb(unsigned n, const double* x, double* grad, void* data) {
  const auto* d = static_cast<const ConstraintData*>(data);
  return d->context->problem->constraint(d->index, {x, n},
                                         grad ? std::span<double>(grad, n) : std::span<double>());
}

SolverStatus map_result(nlopt_result r) {
  switch (r) {
    case NLOPT_SUCCESS:
    case NLOPT_STOPVAL_REACHED:
    case NLOPT_FTOL_REACHED:
    case NLOPT_XTOL_REACHED:
      return SolverStatus::kConverged;
    case NLOPT_MAXEVAL_REACHED:
    case NLOPT_MAXTIME_REACHED:
      return SolverStatus::kMaxEvaluations;
    case NLOPT_ROUNDOFF_LIMITED:
      return SolverStatus::kRoundoffLimited;
    case NLOPT_FORCED_STOP:
      return SolverStatus::kForcedStop;
    case NLOPT_INVALID_ARGS:
      return SolverStatus::kInvalidArguments;
    case NLOPT_FAILURE:
    case NLOPT_OUT_OF_MEMORY:
    case NLOPT_NUM_FAILURES:  // sentinels of the enum, never returned
    case NLOPT_NUM_RESULTS:
      return SolverStatus::kFailure;
  }
  return SolverStatus::kFailure;
}

struct OptDeleter {
  void operator()(nlopt_opt opt) const { nlopt_destroy(opt); }
};

}  // namespace

SolverResult maximise_slsqp(const SmoothProblem& problem, std::vector<double> x0,
                            const std::vector<double>& lower, const std::vector<double>& upper,
                            const SolverOptions& options) {
  SolverResult result;
  const auto n = static_cast<unsigned>(problem.dimension());
  result.x = x0;
  if (x0.size() != n || lower.size() != n || upper.size() != n) {
    result.status = SolverStatus::kInvalidArguments;
    return result;
  }
  for (unsigned i = 0; i < n; ++i) {  // NLopt rejects a start outside the bounds
    if (!(lower[i] <= x0[i] && x0[i] <= upper[i])) {
      result.status = SolverStatus::kInvalidArguments;
      return result;
    }
  }
  const std::unique_ptr<nlopt_opt_s, OptDeleter> opt(nlopt_create(NLOPT_LD_SLSQP, n));
  if (!opt) return result;
  Context context{&problem};
  std::vector<ConstraintData> data(static_cast<std::size_t>(problem.constraint_count()));
  nlopt_result setup = nlopt_set_max_objective(opt.get(), objective_cb, &context);
  for (std::size_t i = 0; i < data.size() && setup > 0; ++i) {
    data[i] = {&context, static_cast<int>(i)};
    setup = nlopt_add_inequality_constraint(opt.get(), constraint_cb, &data[i],
                                            options.constraint_tolerance);
  }
  if (setup > 0) setup = nlopt_set_lower_bounds(opt.get(), lower.data());
  if (setup > 0) setup = nlopt_set_upper_bounds(opt.get(), upper.data());
  if (setup > 0) setup = nlopt_set_xtol_abs1(opt.get(), options.xtol_abs);
  if (setup > 0) setup = nlopt_set_ftol_abs(opt.get(), options.ftol_abs);
  if (setup > 0) setup = nlopt_set_maxeval(opt.get(), options.max_evaluations);
  if (setup <= 0) {
    result.status = map_result(setup);
    return result;
  }
  double value = 0.0;
  const nlopt_result r = nlopt_optimize(opt.get(), x0.data(), &value);
  result.x = x0;  // NLopt leaves the best point found in x0, even on failure
  result.value = value;
  result.status = map_result(r);
  result.evaluations = context.evaluations;
  return result;
}

}  // namespace footfall
