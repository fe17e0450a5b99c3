#pragma once
// The output folder's file names, the chart list, bench.json and the writer
// that every complete folder (a run's or a merge's) goes through.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "footfall/bench/outputs.hpp"

namespace footfall::bench {

inline constexpr std::string_view kRunsFile = "runs.csv";
inline constexpr std::string_view kPartialRunsFile = "runs.partial.csv";
inline constexpr std::string_view kReportFile = "report.html";

/// One of the suite's charts: file name, alt text in the summary, drawing.
struct ChartFile {
  std::string_view file, alt;
  std::string (*draw)(const SuiteInfo&, const std::vector<RunRow>&);
};
/// The one list of charts the summary, report.html, the writer and
/// is_output_file read (plots.cpp).
[[nodiscard]] std::span<const ChartFile> chart_files();

/// SuiteInfo's fields as bench.json keeps them (suite_info.cpp).
[[nodiscard]] nlohmann::json suite_info_json(const SuiteInfo& suite);
/// SuiteInfo from a bench.json. @throws nlohmann::json::exception for a
/// missing or malformed field.
[[nodiscard]] SuiteInfo suite_info_from_json(const nlohmann::json& bench);

/// The whole bench.json of a folder (bench_json.cpp).
[[nodiscard]] nlohmann::json info_json(const SuiteInfo& suite, const Shard& shard, int threads,
                                       double seconds, std::size_t rows,
                                       const std::vector<std::string>& pictures, bool complete);
/// A folder's bench.json, parsed. @throws Error naming `what` and the folder.
[[nodiscard]] nlohmann::json read_bench_json(const std::filesystem::path& dir,
                                             const std::string& what);

/// The picture names a bench.json lists. @throws Error for a name that is not
/// a plain picture name (is_picture_name); nlohmann::json::exception for a
/// missing or malformed list.
[[nodiscard]] std::vector<std::string> listed_pictures(const nlohmann::json& bench);

/// Everything but the plan pictures, into an existing folder (write_outputs.cpp).
void write_all(const std::string& dir, const SuiteInfo& suite, const std::vector<RunRow>& in_rows,
               const std::vector<std::string>& pictures, const Shard& shard, int threads,
               double seconds);

}  // namespace footfall::bench
