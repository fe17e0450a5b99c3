#pragma once
// A suite's runs: its full expansion in id order and each run's row (private
// to the runner: suite_runs.cpp, run_suite.cpp).

#include <string>
#include <vector>

#include "footfall/bench/suite.hpp"

namespace footfall::bench {

/// One run: its id and the indices of its terrain, pair, COM rule, seed and scorer.
struct Run {
  std::size_t id;
  std::size_t terrain, pair, com, seed, scorer;
};

/// The full expansion in id order: terrain, pair, COM rule, seed, scorer.
/// @throws Error when the suite has too many runs (check_run_count).
[[nodiscard]] std::vector<Run> expand(const Suite& suite);

/// The run's row: its identity from the suite, its outcome from `plan`.
[[nodiscard]] RunRow row_of(const Suite& suite, const Run& run, const planners::PlanResult& plan);

/// The file name of the run's picture: plan_<kind>_<scorer>.png.
[[nodiscard]] std::string picture_file(const Suite& suite, const Run& run);

}  // namespace footfall::bench
