#pragma once
// Printing and saving the report reproduction (the report's Table 1, side by side).

#include <ostream>
#include <string>
#include <vector>

#include "footfall/learning/report_experiment.hpp"

namespace footfall::cli {

inline constexpr const char* kReportTitle = "Report reproduction";

void print_report_table(std::ostream& out, const std::vector<StrategyResult>& rows,
                        const ReportOptions& options, const std::string& title = kReportTitle);
/// Writes the rows as JSON (atomically): one object per strategy with at
/// least name, max_steps and mean_steps.
void write_report_json(const std::string& path, const std::vector<StrategyResult>& rows,
                       const ReportOptions& options);

}  // namespace footfall::cli
