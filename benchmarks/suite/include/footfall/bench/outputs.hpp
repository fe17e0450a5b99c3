#pragma once
/// @file
/// What `footfall bench` writes into its output folder, and how shards merge:
///   runs.csv    one row per run (RunRow; the two timing columns last)
///   summary.md  success rates with Wilson intervals, medians, the paired
///               comparison and failure causes, linking the pictures
///   ompl.log    OMPL's benchmark log format, one "planner" per scorer
///   bench.json  what ran: suite, shard, scorers, counts (for merging)
///   report.html summary.md as one self-contained page, every picture embedded
///   *.png       plans over terrain; success, margin, time and steps-per-metre
///               charts
/// The folder is written as a whole: into a temporary sibling folder, which
/// then takes the folder's place (write_folder_atomic).

#include <functional>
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
  std::string name;                                            ///< Suite::name
  std::string path;                                            ///< Suite::path
  std::string text;                                            ///< Suite::text
  std::vector<ScorerSpec> scorers;                             ///< Suite::scorers
  std::optional<std::pair<std::string, std::string>> compare;  ///< Suite::compare
  std::vector<ComRule> com_rules;                              ///< Suite::com_rules
  std::vector<std::uint64_t> seeds;                            ///< Suite::seeds
  int max_steps{0};                                            ///< Suite::max_steps
  double max_time_s{0.0};                                      ///< Suite::max_time_s [s]
  int lookahead_steps{0};                                      ///< Suite::lookahead_steps
  /// Suite::body_path_planner
  planners::BodyPathPlanner body_path_planner{planners::BodyPathPlanner::kRrtConnect};
  std::size_t total_runs{0};  ///< Suite::run_count(): every shard's runs
  /// What decides the rows besides the suite's text: (input, FNV-1a 64 hash
  /// of its bytes) for the suite text, each learned scorer's weights file
  /// ("weights file of scorer '<label>'") and each terrain read from a file
  /// ("file of terrain '<name>'").
  /// A resumed run must find the same.
  std::vector<std::pair<std::string, std::string>> inputs;
  /// @throws Error naming a weights or terrain file that cannot be read.
  [[nodiscard]] static SuiteInfo of(const Suite& suite);
};

/// The runs.csv header: the column names in order.
[[nodiscard]] std::span<const std::string_view> csv_columns();
/// The columns that hold timings (they differ between otherwise equal runs).
[[nodiscard]] std::span<const std::string_view> timing_columns();
/// The rows as runs.csv text: the header (csv_columns()), then one line per
/// row, numbers at a fixed precision per column (2 to 6 decimals).
[[nodiscard]] std::string runs_csv(const std::vector<RunRow>& rows);
/// @throws Error naming `what`, the line and the column for a malformed file.
[[nodiscard]] std::vector<RunRow> parse_runs_csv(const std::string& text, const std::string& what);

/// The Markdown summary (pictures linked by file name).
[[nodiscard]] std::string summary_markdown(const SuiteInfo& suite, const std::vector<RunRow>& rows,
                                           const std::vector<std::string>& picture_files,
                                           double seconds, int threads);
/// The success table alone (what the CLI prints).
[[nodiscard]] std::string success_table(const SuiteInfo& suite, const std::vector<RunRow>& rows);
/// The runs in OMPL's benchmark log format (readable by ompl_benchmark_statistics).
[[nodiscard]] std::string ompl_log(const SuiteInfo& suite, const std::vector<RunRow>& rows,
                                   double seconds);
/// Success rate per kind × scorer with its 95 % interval, as a bar chart (PNG).
[[nodiscard]] std::string success_plot_png(const SuiteInfo& suite, const std::vector<RunRow>& rows);
/// The min margin of every run with at least one step, per kind × scorer: a
/// box plot (quartiles, median, smallest to largest) [mm].
[[nodiscard]] std::string margin_plot_png(const SuiteInfo& suite, const std::vector<RunRow>& rows);
/// The planning time of every run, per kind × scorer: a box plot on a log axis [ms].
[[nodiscard]] std::string time_plot_png(const SuiteInfo& suite, const std::vector<RunRow>& rows);
/// Steps per metre of body path of the successful runs, per kind × scorer: a box plot.
[[nodiscard]] std::string steps_per_metre_plot_png(const SuiteInfo& suite,
                                                   const std::vector<RunRow>& rows);

/// Checks, before any run, that `dir` can be a bench output folder: not a
/// file, not `/` or a system folder (/bin, /boot, /dev, /etc, /lib*, /proc,
/// /sbin, /sys, /usr; anything under /proc or /sys), missing, empty or a
/// footfall output folder (is_output_folder), and in a writable folder (the
/// folder is replaced as a whole, so its parent must take a new entry).
/// @throws Error naming `what` and `dir`.
void check_output_folder(const std::string& dir, std::string_view what);

/// Whether `dir` holds a bench.json of format "footfall.bench".
[[nodiscard]] bool is_output_folder(const std::string& dir);

/// Whether a file in an output folder is one footfall writes there (runs.csv,
/// runs.partial.csv, summary.md, report.html, ompl.log, bench.json,
/// success.png, margin.png, time_per_plan.png, steps_per_metre.png,
/// plan_*.png, and their temporary names): the rest is the
/// user's, and is kept when the folder is replaced.
[[nodiscard]] bool is_output_file(std::string_view name);

/// Writes a whole folder at once. `fill` writes every file into a fresh
/// temporary sibling folder (`<dir>.tmp-XXXXXX`, same parent); that folder
/// then takes `dir`'s place in one rename (an atomic exchange where the file
/// system has one; otherwise the old folder is renamed aside first), and the
/// old folder's footfall files are removed. A reader sees the old folder or
/// the new one, never a mix. Entries of an old `dir` that are not footfall's
/// (is_output_file) are moved into the new folder first. When `fill` throws,
/// the temporary folder is removed and `dir` is untouched. A process killed
/// midway leaves `dir` whole and, at most, a `<dir>.tmp-XXXXXX` beside it.
/// `dir` must be missing, empty or a footfall output folder; a symlink to a
/// folder stays a symlink (its target is replaced).
/// @throws Error naming the folder.
void write_folder_atomic(const std::string& dir,
                         const std::function<void(const std::string& tmp_dir)>& fill);

/// Whether `name` (read from a shard's bench.json) is a plain file name of a
/// suite's own picture: `plan_*.png` of letters, digits, '_', '-' and '.',
/// never a path (no '/', no "..").
[[nodiscard]] bool is_picture_name(std::string_view name);

/// Writes every output of a (possibly sharded) run into `dir`, creating it
/// or replacing it as a whole (write_folder_atomic).
/// @throws Error naming the file that could not be written.
void write_outputs(const std::string& dir, const SuiteInfo& suite, const BenchResult& result,
                   const Shard& shard, int threads);

/// Writes the runs an interrupted run finished (result.complete false) as a
/// partial folder, replacing `dir` as a whole: runs.partial.csv (the rows in
/// run-id order), the pictures drawn so far, and bench.json with
/// "complete": false. No runs.csv or summary: nothing reads it as a result.
void write_partial_outputs(const std::string& dir, const SuiteInfo& suite,
                           const BenchResult& result, const Shard& shard, int threads);

/// What `footfall bench --resume` finds in its output folder.
struct ResumeState {
  /// What the folder holds.
  enum class Kind {
    kNothing,   ///< missing or empty: run from the start
    kPartial,   ///< an interrupted run of this suite and shard
    kComplete,  ///< a finished run of this suite and shard: nothing to do
  };
  Kind kind{Kind::kNothing};      ///< what was found; nothing until the folder is read
  std::vector<RunRow> rows;       ///< kPartial: the runs done
  std::vector<Picture> pictures;  ///< kPartial: the pictures drawn so far
  double seconds{0.0};            ///< the wall time spent so far
};

/// Reads `dir` to resume a run of `suite`'s `shard`. @throws Error naming the
/// folder and what does not match: another suite (by name), the suite's text
/// or an input's content (SuiteInfo::inputs, by name), another shard or run
/// count, a runs.partial.csv that is malformed or disagrees with bench.json,
/// or a folder that is not footfall's.
[[nodiscard]] ResumeState read_resume_state(const std::string& dir, const SuiteInfo& suite,
                                            const Shard& shard);

/// Combines shard folders into `out_dir`: checks they come from one suite,
/// that the shards are 1 … N once each, and that every run is there once,
/// that every picture name is a plain picture name (is_picture_name), that
/// no shard is a partial run and that `out_dir` is not one of the shards.
/// `out_dir` is written as a whole (write_folder_atomic): a merge that fails
/// leaves nothing behind. @throws Error naming the folder that does not fit.
void merge_outputs(const std::vector<std::string>& dirs, const std::string& out_dir);

}  // namespace footfall::bench
