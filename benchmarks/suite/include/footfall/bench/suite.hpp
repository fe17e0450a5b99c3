#pragma once
/// @file
/// Benchmark suites: a manifest of terrains, start–goal pairs, scorers, COM
/// rules and seeds (`data/suites/*.json`, "footfall.suite" v1), expanded into
/// runs that plan with the FootstepPlanner. Every run depends only on its own
/// inputs, so the rows are the same for any thread count or shard split.

#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "footfall/learning/scorer.hpp"
#include "footfall/planners/footstep_planner.hpp"
#include "footfall/terrain/generators.hpp"
#include "footfall/terrain/terrain.hpp"

namespace footfall::bench {

/// A scorer as the suite names it. `label` is unique in the suite and names
/// the "planner" in OMPL's log; `type` is learned, hand, zero or random.
struct ScorerSpec {
  std::string label;                   ///< the scorer's name in the rows, plots and `compare`
  ScorerKind kind{ScorerKind::kHand};  ///< "type" in the suite (the label when not given)
  std::string weights_path;            ///< learned only; resolved against the suite's folder
  /// This scorer's footstep search, when not the suite's.
  std::optional<planners::FootstepSearchKind> search{};
};

/// One start–goal pair of a terrain: a PlanRequest's start and goal.
struct StartGoal {
  Eigen::Vector3d start{Eigen::Vector3d::Zero()};  ///< x, y [m], yaw [rad]
  Eigen::Vector2d goal{Eigen::Vector2d::Zero()};   ///< x, y [m]
};

/// One terrain of the suite with its start–goal pairs.
struct TerrainCase {
  std::string name;  ///< unique in the suite
  std::string kind;  ///< a generator kind, "scan", "ihmc", …
  double difficulty{std::numeric_limits<double>::quiet_NaN()};  ///< NaN for real terrain
  std::optional<terrain::GeneratorOptions> generator;           ///< generated, or …
  std::string file;                                             ///< … read from this file
  /// How the terrain becomes footholds; a cell_m of 0 takes the robot's grid cell.
  terrain::SampleOptions sample{};
  std::string robot{"small"};  ///< the robot preset planned for (robot_preset())
  /// False when no plan exists by construction (a wall, a wide gap): every
  /// run on it must be refused, and the summary counts refusals, not successes.
  bool feasible{true};
  std::vector<StartGoal> pairs;  ///< the start–goal pairs planned on it, at least one
};

/// A suite, read and checked; paths resolved.
struct Suite {
  std::string name;                   ///< the suite's name, in every row and output
  std::string description;            ///< what the suite is for, as the manifest says
  std::string path;                   ///< the manifest file ("" when parsed from text)
  std::string text;                   ///< the manifest as read
  std::vector<TerrainCase> terrains;  ///< in manifest order, which the run ids follow
  std::vector<ScorerSpec> scorers;    ///< each run once per scorer
  std::vector<ComRule> com_rules{ComRule::kIncentre};  ///< each run once per rule
  std::vector<std::uint64_t> seeds{1};  ///< each run once per seed (PlanRequest::seed)
  std::string grid{"nav144"};           ///< PlanRequest::grid, the action grid preset
  double goal_tolerance_m{0.15};        ///< PlanRequest::goal_tolerance_m [m]
  int max_steps{600};                   ///< PlanRequest::max_steps, per run
  double max_time_s{30.0};              ///< PlanRequest::max_time_s, per run [s]
  int max_steps_without_progress{300};  ///< PlanRequest::max_steps_without_progress
  /// The planner's dead-end check (PlanRequest::lookahead_steps); 0 compares
  /// the scorers alone.
  int lookahead_steps{planners::kDefaultLookaheadSteps};
  /// How every scorer's footsteps are chosen, unless its entry says.
  planners::FootstepSearchKind search{planners::FootstepSearchKind::kLookahead};
  /// OMPL's planner for the body paths (rrt_connect unless the suite says).
  planners::BodyPathPlanner body_path_planner{planners::BodyPathPlanner::kRrtConnect};
  /// The paired comparison in the summary: labels of two scorers, or empty.
  std::optional<std::pair<std::string, std::string>> compare;

  /// Runs in the full expansion: pairs × COM rules × seeds × scorers, summed
  /// over terrains (saturating at SIZE_MAX, never wrapping).
  [[nodiscard]] std::size_t run_count() const;
};

/// The most runs a suite may expand to (1 M: a run takes milliseconds to
/// seconds, and each lists a few dozen bytes before it runs).
inline constexpr std::size_t kMaxSuiteRuns = 1'000'000;

/// @throws Error naming the suite when s.run_count() is over kMaxSuiteRuns;
/// run before anything is expanded or counted run by run.
void check_run_count(const Suite& s);

/// Reads a suite manifest. Relative paths inside it (terrain files, terrain
/// manifests, weights) are taken from the manifest's folder.
/// @throws Error naming the file and the field that is wrong.
[[nodiscard]] Suite load_suite(const std::string& path);
/// The same from text; `base_dir` resolves relative paths, `what` names it in errors.
[[nodiscard]] Suite parse_suite(const std::string& text, const std::string& base_dir,
                                const std::string& what);

/// One run's identity and outcome: a row of runs.csv.
struct RunRow {
  std::size_t run_id{0};  ///< position in the suite's full expansion
  std::string suite;      ///< the suite's name
  std::string terrain;    ///< the terrain's name in the suite
  std::string kind;       ///< the terrain's kind (TerrainCase::kind)
  double difficulty{std::numeric_limits<double>::quiet_NaN()};  ///< NaN for real terrain
  std::string robot;                                            ///< the robot preset
  bool feasible{true};                   ///< the terrain's: false when every run must be refused
  int pair{0};                           ///< the pair's index in the terrain's pairs
  StartGoal start_goal{};                ///< that pair
  std::string scorer;                    ///< the scorer's label
  ComRule com_rule{ComRule::kIncentre};  ///< the run's COM rule
  std::uint64_t seed{1};                 ///< the run's seed
  planners::PlanStatus status{planners::PlanStatus::kInvalidRequest};     ///< PlanResult::status
  planners::FailureCause cause{planners::FailureCause::kInvalidRequest};  ///< PlanResult::cause
  int steps{0};                                                           ///< PlanResult::steps
  planners::FootstepSearchKind search{
      planners::FootstepSearchKind::kLookahead};  ///< the search used
  int expansions{0};  ///< nodes the search expanded (0 for the step loops)
  /// The body's distance from the goal at the end [m]; NaN when the plan
  /// walked nothing (a refusal).
  double distance_to_goal_m{std::numeric_limits<double>::quiet_NaN()};
  double body_path_m{0.0};  ///< length of OMPL's body path
  double walked_m{0.0};     ///< length of the COM track
  double min_margin_m{
      std::numeric_limits<double>::quiet_NaN()};  ///< smallest COM margin [m]; NaN: none
  double mean_margin_m{
      std::numeric_limits<double>::quiet_NaN()};  ///< mean COM margin [m]; NaN: none
  double time_total_s{0.0};                       ///< timing: differs between runs
  double time_per_step_ms{0.0};                   ///< timing
};

/// `--shard K/N`: this process runs the runs whose id ≡ K−1 (mod N).
struct Shard {
  int index{1};  ///< 1 … count
  int count{1};  ///< the number of shards; 1: one process runs everything
  /// Whether this shard runs `run_id`.
  [[nodiscard]] bool contains(std::size_t run_id) const {
    return static_cast<int>(run_id % static_cast<std::size_t>(count)) == index - 1;
  }
};
/// "K/N" with 1 ≤ K ≤ N. @throws Error naming the text.
[[nodiscard]] Shard parse_shard(const std::string& text);

/// A plan drawn over its terrain (one per terrain kind and compared scorer).
struct Picture {
  std::string file;  ///< e.g. plan_stairs_up_learned.png
  std::string png;   ///< the PNG's bytes
};

/// How run_suite() runs: threads, shard, pictures, progress, stop and resume.
struct BenchOptions {
  int threads{1};       ///< runs planned at once; the rows do not depend on it
  Shard shard{};        ///< which runs this process plans
  bool pictures{true};  ///< draw the pictured_runs() that fall in this shard
  /// Called after each run (serialised): runs done (those in `done`
  /// included), runs in this shard.
  std::function<void(int, int)> progress{};
  /// Polled before each terrain is read and before each run starts, from the
  /// worker threads. Once it returns true no new run starts; the runs in
  /// flight finish (each bounded by the suite's max_time_s, milliseconds in
  /// the shipped suites) and run_suite returns the runs done so far, with
  /// BenchResult::complete false.
  std::function<bool()> stop{};
  /// Runs already done, from an interrupted run being resumed: taken as they
  /// are, not planned again. Each must be a run of this shard with the
  /// identity (terrain, kind, robot, pair, start and goal, scorer, COM rule,
  /// seed, search) the suite gives that run id.
  std::vector<RunRow> done{};
  /// The pictures drawn before the interrupt; a pictured run in `done`
  /// whose picture is not here is planned again (its row comes out the same).
  std::vector<Picture> done_pictures{};
};

/// What run_suite() returns.
struct BenchResult {
  std::vector<RunRow> rows;       ///< in run-id order
  std::vector<Picture> pictures;  ///< in run order; empty without BenchOptions::pictures
  double seconds{0.0};            ///< this call's wall time
  /// False when `stop` ended the run early: `rows` then holds the runs done.
  bool complete{true};
};

/// Runs the suite's runs in `options.shard`. Terrains are read (or
/// generated) and sampled once. Planning failures are rows, not throws.
/// @throws Error for a terrain or weights file that cannot be read, or a
/// row of `options.done` that is not the suite's run of its id (naming the
/// run and the field).
[[nodiscard]] BenchResult run_suite(const Suite& suite, const BenchOptions& options = {});

/// Checks rows of an interrupted run before resuming it: each is a run of
/// `shard`, once, with the identity (terrain, kind, robot, pair, start and
/// goal, scorer, COM rule, seed, search) the suite gives its id.
/// @throws Error naming the run and the field that differs.
void check_done_rows(const Suite& suite, const Shard& shard, const std::vector<RunRow>& rows);

/// Which run each picture shows: for every kind, the first pair of the
/// hardest terrain of that kind, with each compared scorer (every scorer
/// when the suite compares none), first COM rule and seed.
[[nodiscard]] std::vector<std::size_t> pictured_runs(const Suite& suite);

}  // namespace footfall::bench
