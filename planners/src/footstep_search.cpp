#include "footfall/planners/footstep_search.hpp"

#include <cmath>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"
#include "search_engine.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<SearchStatus, 4> kStatuses{
    "search status", {"success", "no_path", "budget_exhausted", "open_list_full"}};
constexpr NameTable<SearchBudget, 4> kBudgets{"search budget",
                                              {"none", "max_expansions", "max_time_s", "max_open"}};

bool finite_at_least(double v, double lo) { return std::isfinite(v) && v >= lo; }

}  // namespace

std::string_view to_string(SearchStatus status) { return kStatuses.name(status); }
SearchStatus search_status_from_string(std::string_view name) { return kStatuses.parse(name); }
std::string_view to_string(SearchBudget budget) { return kBudgets.name(budget); }
SearchBudget search_budget_from_string(std::string_view name) { return kBudgets.parse(name); }

void SearchOptions::validate() const {
  FOOTFALL_CHECK(finite_at_least(initial_weight, 1.0), initial_weight);
  FOOTFALL_CHECK(finite_at_least(final_weight, 1.0) && final_weight <= initial_weight, final_weight,
                 initial_weight);
  FOOTFALL_CHECK(std::isfinite(weight_decrement) && weight_decrement > 0.0, weight_decrement);
  FOOTFALL_CHECK(max_expansions > 0 && max_expansions <= kMaxSearchExpansions, max_expansions);
  FOOTFALL_CHECK(max_time_s > 0.0, max_time_s);  // NaN fails; +inf is no limit
  FOOTFALL_CHECK(max_open > 0 && max_open <= kMaxSearchOpen, max_open);
  FOOTFALL_CHECK(std::isfinite(lattice_cell_m) && lattice_cell_m > 0.0, lattice_cell_m);
  FOOTFALL_CHECK(std::isfinite(yaw_bin_rad) && yaw_bin_rad > 0.0, yaw_bin_rad);
  FOOTFALL_CHECK(std::isfinite(step_cost) && step_cost > 0.0, step_cost);
  FOOTFALL_CHECK(finite_at_least(rank_penalty, 0.0), rank_penalty);
  FOOTFALL_CHECK(body_advance_scale > 0.0 && body_advance_scale <= 4.0, body_advance_scale);
  const int step_pass_value = static_cast<int>(step_pass);
  FOOTFALL_CHECK(step_pass == StepPass::kFull || step_pass == StepPass::kScreen, step_pass_value);
}

SearchResult search_footsteps(const StepModel& model, const State& start,
                              const Eigen::Vector2d& goal, double goal_tolerance_m,
                              const Scorer& scorer, std::uint64_t seed,
                              const SearchOptions& options) {
  detail::SearchEngine engine(options);
  return engine.run(model, start, goal, goal_tolerance_m, scorer, seed);
}

}  // namespace footfall::planners
