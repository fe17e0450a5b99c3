#pragma once
// footfall plan --preset scorers: the scorers suite (data/suites/scorers.json)
// with the command's overrides, run by bench::run_suite and printed as a table.

#include <cstdint>
#include <optional>
#include <string>

#include "footfall/planners/plan_request.hpp"

namespace footfall::cli {

/// What `footfall plan --preset scorers` may change in the scorers suite.
struct ScorerComparisonOptions {
  std::string suite_path;        ///< the scorers suite manifest
  std::string weights_path;      ///< the learned scorer's weights; "" keeps the suite's
  int pairs{10};                 ///< random start–goal pairs per terrain
  std::uint64_t seed{1};         ///< the pairs' seed and the plans' seed
  std::optional<int> max_steps;  ///< the suite's step budget when not given
  int lookahead_steps{planners::kDefaultLookaheadSteps};
  int threads{2};
};

/// Runs the comparison and prints success rates (median steps of the
/// successes) per terrain and scorer; writes every run to `json_path` when
/// it is not empty. @throws Error for a suite or weights file that cannot be read.
[[nodiscard]] int compare_scorers(const ScorerComparisonOptions& options, bool quiet,
                                  const std::string& json_path);

}  // namespace footfall::cli
