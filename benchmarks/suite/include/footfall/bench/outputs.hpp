#pragma once
/// @file
/// What `footfall bench` writes into its output folder, and how shards merge:
///   runs.csv    one row per run (RunRow; the two timing columns last)
///   summary.md  success rates with Wilson intervals, medians, the paired
///               comparison and failure causes, linking the pictures
///   ompl.log    OMPL's benchmark log format, one "planner" per scorer
///   bench.json  what ran: suite, shard, scorers, counts (for merging)
///   *.png       plans over terrain, success and margin plots
/// Every file is written to a temporary name and renamed.

#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "footfall/bench/suite.hpp"

namespace footfall::bench {

/// The suite facts the outputs need; kept in bench.json so merging needs no terrain.
struct SuiteInfo {
  std::string name;
  std::string path;
  std::string text;
  std::vector<ScorerSpec> scorers;
  std::optional<std::pair<std::string, std::string>> compare;
  std::vector<ComRule> com_rules;
  std::vector<std::uint64_t> seeds;
  int max_steps{0};
  double max_time_s{0.0};
  int lookahead_steps{0};
  planners::BodyPathPlanner body_path_planner{planners::BodyPathPlanner::kRrtConnect};
  std::size_t total_runs{0};
  static SuiteInfo of(const Suite& suite);
};

/// The runs.csv header: the column names in order.
std::span<const std::string_view> csv_columns();
/// The columns that hold timings (they differ between otherwise equal runs).
std::span<const std::string_view> timing_columns();
std::string runs_csv(const std::vector<RunRow>& rows);
/// @throws Error naming `what`, the line and the column for a malformed file.
std::vector<RunRow> parse_runs_csv(const std::string& text, const std::string& what);

/// The Markdown summary (pictures linked by file name).
std::string summary_markdown(const SuiteInfo& suite, const std::vector<RunRow>& rows,
                             const std::vector<std::string>& picture_files, double seconds,
                             int threads);
/// The success table alone (what the CLI prints).
std::string success_table(const SuiteInfo& suite, const std::vector<RunRow>& rows);
/// The runs in OMPL's benchmark log format (readable by ompl_benchmark_statistics).
std::string ompl_log(const SuiteInfo& suite, const std::vector<RunRow>& rows, double seconds);
/// Success rate per kind × scorer with its 95 % interval, as a bar chart.
std::string success_plot_png(const SuiteInfo& suite, const std::vector<RunRow>& rows);
/// The min margin of every run with at least one step, per kind × scorer (median and IQR).
std::string margin_plot_png(const SuiteInfo& suite, const std::vector<RunRow>& rows);

/// Checks, before any run, that `dir` can be a bench output folder: not a
/// file, not `/` or a system folder (/bin, /boot, /dev, /etc, /lib*, /proc,
/// /sbin, /sys, /usr; anything under /proc or /sys), and writable (or
/// creatable in a writable folder). @throws Error naming `what` and `dir`.
void check_output_folder(const std::string& dir, std::string_view what);

/// Whether `name` (read from a shard's bench.json) is a plain file name of a
/// suite's own picture: `plan_*.png` of letters, digits, '_', '-' and '.',
/// never a path (no '/', no "..").
bool is_picture_name(std::string_view name);

/// Writes every output of a (possibly sharded) run into `dir`, creating it.
/// @throws Error naming the file that could not be written.
void write_outputs(const std::string& dir, const SuiteInfo& suite, const BenchResult& result,
                   const Shard& shard, int threads);

/// Combines shard folders into `out_dir`: checks they come from one suite,
/// that the shards are 1 … N once each, and that every run is there once,
/// that every picture name is a plain picture name (is_picture_name) and
/// that `out_dir` is not one of the shards. @throws Error naming the folder
/// that does not fit.
void merge_outputs(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace footfall::bench
