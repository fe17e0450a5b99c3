#include "footfall/bench/suite.hpp"
#include "tiny_suite.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "footfall/bench/outputs.hpp"
#include "footfall/bench/run_columns.hpp"
#include "footfall/bench/stats.hpp"
#include "footfall/model/robot_model.hpp"
#include "test_support.hpp"

namespace footfall::bench {
namespace {

using footfall::bench::testing::tiny_suite;
using footfall::bench::testing::without_timings;
using footfall::testing::expect_error;
using footfall::testing::read_text;
using footfall::testing::TempDir;
using footfall::testing::write_text;

const std::string kSuites = std::string(FOOTFALL_DATA_DIR) + "/suites";

TEST(Suite, ExpandsGeneratorsPairsAndScorers) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  ASSERT_EQ(s.terrains.size(), 2U);
  EXPECT_EQ(s.terrains[0].name, "flat_d03");
  EXPECT_EQ(s.terrains[1].kind, "stairs_up");
  EXPECT_DOUBLE_EQ(s.terrains[1].difficulty, 0.3);
  ASSERT_EQ(s.terrains[0].pairs.size(), 2U);
  for (const TerrainCase& t : s.terrains)
    for (const StartGoal& p : t.pairs) {
      EXPECT_GE(p.start.x(), 0.4);
      EXPECT_LE(p.start.x(), 0.5);
      EXPECT_GE(p.goal.x(), 3.0);
      EXPECT_LE(p.goal.y(), 0.3);
      EXPECT_EQ(p.start.z(), 0.0);  // no yaw range: facing +x
    }
  // The two terrains draw different pairs from the same rule.
  EXPECT_NE(s.terrains[0].pairs[0].start.y(), s.terrains[1].pairs[0].start.y());
  EXPECT_EQ(s.run_count(), 2U * 2U * 3U);
  EXPECT_EQ(s.scorers[2].label, "rand");
  EXPECT_EQ(s.scorers[2].kind, ScorerKind::kRandom);
}

TEST(Suite, TheShippedSuitesLoad) {
  const Suite d = load_suite(kSuites + "/default.json");
  std::set<std::string> kinds;
  for (const TerrainCase& t : d.terrains) kinds.insert(t.kind);
  for (auto k : terrain::curriculum_kind_names()) EXPECT_TRUE(kinds.count(std::string(k))) << k;
  EXPECT_TRUE(kinds.count("scan"));
  EXPECT_TRUE(kinds.count("ihmc"));
  ASSERT_TRUE(d.compare.has_value());
  EXPECT_EQ(d.compare->first, "learned");
  const Suite smoke = load_suite(kSuites + "/smoke.json");
  EXPECT_LT(smoke.run_count(), d.run_count());
  EXPECT_TRUE(std::filesystem::exists(smoke.scorers[0].weights_path))
      << smoke.scorers[0].weights_path;
}

TEST(Suite, BadManifestsNameTheFieldAndTheProblem) {
  const std::string head = R"({"format": "footfall.suite", "version": 1, "name": "x", )";
  const std::string terrains =
      R"("terrains": [{"generate": {"kind": "flat", "difficulty": 0.3}, "pairs": [{"start": [0.5, 0, 0], "goal": [3, 0]}]}])";
  expect_error([&] { (void)parse_suite("{", "", "s.json"); }, {"s.json", "not valid JSON"});
  expect_error([&] { (void)parse_suite(R"({"format": "x"})", "", "s.json"); }, {"format"});
  expect_error([&] { (void)parse_suite(head + R"("scorers": [], )" + terrains + "}", "", "s"); },
               {"scorers", "non-empty"});
  expect_error(
      [&] { (void)parse_suite(head + R"("scorers": ["magic"], )" + terrains + "}", "", "s"); },
      {"scorers[0].type", "magic"});
  expect_error(
      [&] { (void)parse_suite(head + R"("scorers": ["learned"], )" + terrains + "}", "", "s"); },
      {"scorers[0]", "needs 'weights'"});
  expect_error(
      [&] {
        (void)parse_suite(head + R"("scorers": ["hand", "hand"], )" + terrains + "}", "", "s");
      },
      {"scorers[1]", "used twice"});
  expect_error(
      [&] {
        (void)parse_suite(
            head + R"("scorers": ["hand"], "compare": ["hand", "zero"], )" + terrains + "}", "",
            "s");
      },
      {"compare"});
  expect_error(
      [&] {
        (void)parse_suite(
            head +
                R"("scorers": ["hand"], "terrains": [{"generate": {"kind": "lava", "difficulty": 0.3}, "pairs": "given"}]})",
            "", "s");
      },
      {"terrains[0].generate", "lava"});
  expect_error(
      [&] {
        (void)parse_suite(
            head +
                R"("scorers": ["hand"], "terrains": [{"generate": {"kind": "flat", "difficulty": 1.5}, "pairs": "given"}]})",
            "", "s");
      },
      {"difficulty", "[0"});
  expect_error(
      [&] {
        (void)parse_suite(
            head +
                R"("scorers": ["hand"], "terrains": [{"generate": {"kind": "flat", "difficulty": 0.3}, "pairs": "given"}]})",
            "", "s");
      },
      {"terrains[0].pairs", "given"});
  expect_error(
      [&] {
        (void)parse_suite(
            head +
                R"("scorers": ["hand"], "terrains": [{"generate": {"kind": "flat", "difficulty": 0.3}, "pairs": [{"start": [0.5, 0], "goal": [3, 0]}]}]})",
            "", "s");
      },
      {"pairs[0].start", "3 numbers"});
  expect_error(
      [&] {
        (void)parse_suite(
            head +
                R"("scorers": ["hand"], "terrains": [{"generate": {"kind": "flat", "difficulty": 0.3}, "pairs": {"random": 0, "start_box": [0,0,1,1], "goal_box": [0,0,1,1]}}]})",
            "", "s");
      },
      {"pairs.random", "integer in [1"});
  expect_error(
      [&] {
        (void)parse_suite(
            head +
                R"("scorers": ["hand"], "terrains": [{"manifest": "nowhere.json", "names": ["a"], "pairs": "given"}]})",
            "/tmp", "s");
      },
      {"terrain manifest", "nowhere.json", "no such file"});
  expect_error(
      [&] {
        (void)parse_suite(
            head +
                R"("scorers": ["hand"], "terrains": [{"manifest": "../terrains/manifest.json", "names": ["atlantis"], "pairs": "given"}]})",
            kSuites, "s");
      },
      {"terrains[0].names", "atlantis"});
  expect_error(
      [&] { (void)parse_suite(head + R"("scorers": ["ha,nd"], )" + terrains + "}", "", "s"); },
      {"scorers[0].name", "letters, digits"});
  expect_error(
      [&] {
        (void)parse_suite(
            head + R"("scorers": ["hand"], "com_rules": ["wobble"], )" + terrains + "}", "", "s");
      },
      {"com_rules[0]", "wobble"});
  expect_error(
      [&] {
        (void)parse_suite(
            head + R"("scorers": ["hand"], "budget": {"max_steps": -1}, )" + terrains + "}", "",
            "s");
      },
      {"budget.max_steps"});
  expect_error(
      [&] {
        (void)parse_suite(head + R"("scorers": ["hand"], "lookahead_steps": 9, )" + terrains + "}",
                          "", "s");
      },
      {"lookahead_steps"});
  expect_error(
      [&] {
        (void)parse_suite(
            head + R"("scorers": ["hand"], "body_path_planner": "astar", )" + terrains + "}", "",
            "s");
      },
      {"body_path_planner", "astar"});
  const std::string small_map =
      R"("terrains": [{"generate": {"kind": "flat", "difficulty": 0.3, "length": 0.1}, "pairs": [{"start": [0.5, 0, 0], "goal": [3, 0]}]}])";
  expect_error(
      [&] { (void)parse_suite(head + R"("scorers": ["hand"], )" + small_map + "}", "", "s"); },
      {"terrains[0].generate.length"});
}

/// A suite of one `generate` entry with the given fields, for the hand scorer.
std::string one_generated(const std::string& generate, const std::string& entry = "") {
  return R"({"format": "footfall.suite", "version": 1, "name": "g", "scorers": ["hand"],
    "terrains": [{"generate": {)" +
         generate + "}, " + entry + R"("pairs": [{"start": [0.4, 0, 0], "goal": [5.6, 0]}]}]})";
}

TEST(Suite, GeneratorSizesComeInMetresOrFromTheRobot) {
  // Relative sizes are multiples of the entry's robot: medium steps up 0.20 m,
  // reaches 12 cells × 0.04 m with nav144 and is 0.40 m wide between hips.
  const Suite s = parse_suite(
      one_generated(R"("kind": "risers", "difficulty": 1, "step_height_x_max_step": 0.95,
                       "scale": 2, "length": 8, "end_pad": 1.2, "start_pad": 0.9)",
                    R"("robot": "medium", "prefix": "medium", )"),
      "", "s");
  ASSERT_EQ(s.terrains.size(), 1U);
  EXPECT_EQ(s.terrains[0].name, "medium_risers_d10");
  EXPECT_EQ(s.terrains[0].robot, "medium");
  EXPECT_TRUE(s.terrains[0].feasible);
  const terrain::GeneratorOptions& o = *s.terrains[0].generator;
  EXPECT_DOUBLE_EQ(o.step_height_m, 0.95 * 0.20);
  EXPECT_DOUBLE_EQ(o.scale, 2.0);
  EXPECT_DOUBLE_EQ(o.end_pad_m, 1.2);
  EXPECT_DOUBLE_EQ(o.start_pad_m, 0.9);
  const Suite g =
      parse_suite(one_generated(R"("kind": "platforms", "difficulty": 1, "gap_x_step_reach": 0.8)",
                                R"("robot": "medium", )"),
                  "", "s");
  EXPECT_NEAR(g.terrains[0].generator->gap_m, 0.8 * 12 * 0.04, 1e-12);
  const Suite c = parse_suite(
      one_generated(R"("kind": "corridor", "difficulty": 1, "corridor_width_x_body_width": 1.3)"),
      "", "s");
  EXPECT_NEAR(c.terrains[0].generator->corridor_width_m, 1.3 * 0.20, 1e-12);
  const Suite m =
      parse_suite(one_generated(R"("kind": "wall", "difficulty": 1, "step_height": 0.16)",
                                R"("feasible": false, )"),
                  "", "s");
  EXPECT_DOUBLE_EQ(m.terrains[0].generator->step_height_m, 0.16);
  EXPECT_FALSE(m.terrains[0].feasible);
}

TEST(Suite, BadGeneratorSizesAndFeasibilityNameTheField) {
  expect_error(
      [] {
        (void)parse_suite(one_generated(R"("kind": "risers", "difficulty": 1, "step_height": 2)"),
                          "", "s");
      },
      {"terrains[0].generate.step_height", "[0"});
  expect_error(
      [] {
        (void)parse_suite(one_generated(R"("kind": "risers", "difficulty": 1, "step_height": 0.1,
                                     "step_height_x_max_step": 1)"),
                          "", "s");
      },
      {"terrains[0].generate.step_height_x_max_step", "not both"});
  expect_error(
      [] {
        (void)parse_suite(one_generated(R"("kind": "slope", "difficulty": 1, "gap": 0.1)"), "",
                          "s");
      },
      {"terrains[0].generate", "gap_m", "does not apply", "slope"});
  expect_error(
      [] {
        (void)parse_suite(one_generated(R"("kind": "flat", "difficulty": 1, "lenght": 40)"), "",
                          "s");
      },
      {"s: unknown key \"lenght\" in terrains[0].generate", "did you mean \"length\""});
  expect_error(
      [] {
        (void)parse_suite(one_generated(R"("kind": "flat", "difficulty": 1, "scale": 0)"), "", "s");
      },
      {"terrains[0].generate.scale"});
  expect_error(
      [] {
        (void)parse_suite(
            one_generated(R"("kind": "flat", "difficulty": 1)", R"("feasible": "no", )"), "", "s");
      },
      {"terrains[0].feasible", "true or false"});
  expect_error(
      [] {
        (void)parse_suite(
            one_generated(R"("kind": "wall", "difficulty": 1, "step_height_x_max_step": 2)",
                          R"("robot": "huge", )"),
            "", "s");
      },
      {"terrains[0].robot", "huge"});
}

TEST(Suite, TheHardSuiteMarksItsInfeasibleTerrains) {
  const Suite h = load_suite(kSuites + "/hard.json");
  std::size_t refused = 0, all = 0;
  std::set<std::string> kinds;
  for (const TerrainCase& t : h.terrains) {
    kinds.insert(t.kind);
    all += t.pairs.size();
    if (!t.feasible) {
      refused += t.pairs.size();
      EXPECT_TRUE(t.kind == "wall" || t.kind == "wide_gap") << t.name;
    }
  }
  for (const char* k : {"risers", "stepping_stones", "platforms", "cinder_blocks", "flat",
                        "corridor", "ihmc", "wall", "wide_gap"})
    EXPECT_TRUE(kinds.count(k)) << k;
  EXPECT_GE(10 * refused, all / 2) << "about a tenth of the pairs must be refused";
  EXPECT_LE(10 * refused, 2 * all);
}

/// The largest height change between neighbouring cells with support along
/// the rows near y = 0, gaps skipped, of the terrain as the planner samples it.
double largest_sampled_change_m(const TerrainCase& t, double cell_m) {
  terrain::SampleOptions o;
  o.cell_m = cell_m;
  const HeightGrid g =
      terrain::Terrain::from_heights(terrain::generate_heights(*t.generator)).heights(o);
  double largest = 0.0;
  for (int j = g.geometry.ny / 2 - 3; j <= g.geometry.ny / 2 + 3; ++j) {
    double before = std::nan("");
    for (int i = 0; i < g.geometry.nx; ++i) {
      const double h = g.at(i, j);
      if (std::isnan(h)) continue;
      if (!std::isnan(before)) largest = std::max(largest, std::abs(h - before));
      before = h;
    }
  }
  return largest;
}

TEST(Suite, TheHardSuitesRisesAreWithinTheStepLimitAsSampled) {
  // The octree rounds heights to its resolution and heights are floats: what
  // the planner sees must stay within the limit on a feasible terrain (and
  // pass it on a wall), or the suite's labels would be wrong.
  const Suite h = load_suite(kSuites + "/hard.json");
  int checked = 0;
  for (const TerrainCase& t : h.terrains) {
    if (!t.generator || (t.kind != "risers" && t.kind != "platforms" && t.kind != "wall")) continue;
    const RobotModel robot = robot_preset(t.robot);
    const double largest = largest_sampled_change_m(t, robot.grid_cell_m);
    if (t.feasible) {
      EXPECT_LE(largest, robot.max_step_height_m) << t.name;
      EXPECT_GE(largest, 0.85 * robot.max_step_height_m) << t.name;
    } else {
      EXPECT_GE(largest, 1.9 * robot.max_step_height_m) << t.name;
    }
    ++checked;
  }
  EXPECT_GE(checked, 8);
}

/// The longest stretch along x in which no cell within 0.3 m of y = 0 is a
/// valid foothold, from the last column with one to the next [m].
double longest_stride_needed_m(const TerrainCase& t, double cell_m) {
  terrain::SampleOptions o;
  o.cell_m = cell_m;
  const FootholdMap map =
      terrain::Terrain::from_heights(terrain::generate_heights(*t.generator)).sample(o);
  const GridGeometry& g = map.geometry();
  double longest = 0.0;
  int last = -1;
  for (int i = 0; i < g.nx; ++i) {
    bool any = false;
    for (int j = 0; j < g.ny && !any; ++j)
      any = std::abs(g.centre_W(i, j).y()) <= 0.3 && map.cell(i, j).valid();
    if (!any) continue;
    if (last >= 0) longest = std::max(longest, (i - last) * g.cell_m);
    last = i;
  }
  return longest;
}

TEST(Suite, TheHardSuitesGapsAreWithinTheStepReachAsSampled) {
  // A foot moves at most 12 cells ahead with nav144; a feasible terrain must
  // leave no longer stretch without footholds, an infeasible gap a longer one.
  // (Necessary, not sufficient, on the 2-D stone and block fields.)
  const Suite h = load_suite(kSuites + "/hard.json");
  int checked = 0;
  for (const TerrainCase& t : h.terrains) {
    if (!t.generator || (t.kind != "platforms" && t.kind != "stepping_stones" &&
                         t.kind != "cinder_blocks" && t.kind != "wide_gap"))
      continue;
    const RobotModel robot = robot_preset(t.robot);
    const double reach = 12 * robot.grid_cell_m,
                 stride = longest_stride_needed_m(t, robot.grid_cell_m);
    if (t.feasible)
      EXPECT_LE(stride, reach + 1e-9) << t.name;
    else
      EXPECT_GE(stride, 2.0 * reach) << t.name;
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(Suite, LookaheadAndMapSizeAreRead) {
  const Suite s = parse_suite(
      R"({"format": "footfall.suite", "version": 1, "name": "t", "lookahead_steps": 0,
          "body_path_planner": "bit_star",
          "scorers": ["hand"],
          "terrains": [{"generate": {"kind": "flat", "difficulty": 0.3, "length": 8, "width": 6},
                        "pairs": [{"start": [4, 0, 0], "goal": [4, 2.5]}]}]})",
      "", "t");
  EXPECT_EQ(s.lookahead_steps, 0);
  EXPECT_EQ(s.body_path_planner, planners::BodyPathPlanner::kBitStar);
  ASSERT_TRUE(s.terrains[0].generator.has_value());
  EXPECT_DOUBLE_EQ(s.terrains[0].generator->length_m, 8.0);
  EXPECT_DOUBLE_EQ(s.terrains[0].generator->width_m, 6.0);
  EXPECT_EQ(parse_suite(tiny_suite(), "", "tiny").lookahead_steps,
            planners::kDefaultLookaheadSteps);
  const Suite turning = load_suite(kSuites + "/turning.json");
  EXPECT_EQ(turning.terrains.size(), 4U);
  EXPECT_GT(turning.run_count(), 200U);
  // The scorers suite is the default suite's generated part with the check off.
  const Suite scorers = load_suite(kSuites + "/scorers.json");
  const Suite d = load_suite(kSuites + "/default.json");
  EXPECT_EQ(scorers.lookahead_steps, 0);
  ASSERT_LT(scorers.terrains.size(), d.terrains.size());
  for (std::size_t k = 0; k < scorers.terrains.size(); ++k) {
    EXPECT_EQ(scorers.terrains[k].name, d.terrains[k].name);
    ASSERT_EQ(scorers.terrains[k].pairs.size(), d.terrains[k].pairs.size());
    EXPECT_EQ(scorers.terrains[k].pairs[0].start, d.terrains[k].pairs[0].start);
  }
}

// The validation suite, where weights are chosen, shares no terrain and no
// start-goal pair with any other shipped suite.
TEST(Suite, TheValidationSuiteSharesNoTerrainOrPairWithAnyOtherSuite) {
  const Suite v = load_suite(kSuites + "/validation.json");
  const Suite scorers = load_suite(kSuites + "/scorers.json");
  EXPECT_EQ(v.lookahead_steps, scorers.lookahead_steps);
  EXPECT_EQ(v.run_count() / v.scorers.size(), scorers.run_count() / scorers.scorers.size());
  int others = 0;
  for (const auto& e : std::filesystem::directory_iterator(kSuites)) {
    if (e.path().extension() != ".json" || e.path().filename() == "validation.json") continue;
    ++others;
    const Suite o = load_suite(e.path().string());
    for (const TerrainCase& a : v.terrains) {
      ASSERT_TRUE(a.generator.has_value()) << a.name;
      for (const TerrainCase& b : o.terrains) {
        if (b.generator) {
          EXPECT_NE(a.generator->seed, b.generator->seed) << a.name << " " << b.name;
        }
        for (const StartGoal& p : a.pairs)
          for (const StartGoal& q : b.pairs) EXPECT_NE(p.start, q.start) << a.name << " " << b.name;
      }
    }
  }
  EXPECT_GE(others, 5);
}

TEST(Suite, ShardsParseAndPartitionTheRuns) {
  const Shard s = parse_shard("2/3");
  EXPECT_EQ(s.index, 2);
  EXPECT_EQ(s.count, 3);
  EXPECT_TRUE(s.contains(1));
  EXPECT_TRUE(s.contains(4));
  EXPECT_FALSE(s.contains(0));
  for (const char* bad : {"", "3", "0/2", "3/2", "1/0", "a/b", "1/2x", "-1/2"})
    expect_error([&] { (void)parse_shard(bad); }, {"shard", bad});
}

TEST(Stats, WilsonIntervalsAndExactBinomialTests) {
  // Reference values: Wilson 95 % for 0/10 and 5/10; binomial tails by hand.
  const Interval a = wilson_interval(0, 10);
  EXPECT_DOUBLE_EQ(a.low, 0.0);
  EXPECT_NEAR(a.high, 0.2775, 1e-4);
  const Interval b = wilson_interval(5, 10);
  EXPECT_NEAR(b.low, 0.2366, 1e-4);
  EXPECT_NEAR(b.high, 0.7634, 1e-4);
  EXPECT_EQ(wilson_interval(0, 0).high, 1.0);
  EXPECT_NEAR(binomial_two_sided_p(0, 5), 2.0 / 32.0, 1e-12);
  EXPECT_NEAR(binomial_two_sided_p(2, 10), 2.0 * 56.0 / 1024.0, 1e-12);
  EXPECT_DOUBLE_EQ(binomial_two_sided_p(8, 10), binomial_two_sided_p(2, 10));
  EXPECT_DOUBLE_EQ(binomial_two_sided_p(5, 10), 1.0);
  EXPECT_DOUBLE_EQ(binomial_two_sided_p(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_DOUBLE_EQ(quantile({1.0, 2.0, 3.0, 4.0}, 0.25), 1.75);
  EXPECT_TRUE(std::isnan(median({})));
}

TEST(Bench, RunsEveryCaseAndNamesEveryFailure) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const BenchResult r = run_suite(s, {.threads = 2});
  ASSERT_EQ(r.rows.size(), s.run_count());
  for (std::size_t i = 0; i < r.rows.size(); ++i) {
    const RunRow& row = r.rows[i];
    EXPECT_EQ(row.run_id, i);
    EXPECT_EQ(row.status == planners::PlanStatus::kSuccess,
              row.cause == planners::FailureCause::kNone);
    if (row.status == planners::PlanStatus::kSuccess) {
      EXPECT_LE(row.distance_to_goal_m, 0.15 + 1e-9);
      EXPECT_GE(row.min_margin_m, 0.0);
    }
    EXPECT_LE(row.steps, 150);
  }
  // The hand-tuned scorer reaches a 2.6 m goal on flat ground.
  EXPECT_EQ(r.rows[0].scorer, "hand");
  EXPECT_EQ(r.rows[0].status, planners::PlanStatus::kSuccess);
  // One picture per kind and compared scorer.
  std::set<std::string> files;
  for (const Picture& p : r.pictures) files.insert(p.file);
  EXPECT_EQ(files, (std::set<std::string>{"plan_flat_hand.png", "plan_flat_zero.png",
                                          "plan_stairs_up_hand.png", "plan_stairs_up_zero.png"}));
}

TEST(Bench, SameRowsForAnyThreadCountAndShardSplit) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const SuiteInfo info = SuiteInfo::of(s);
  const std::string one = without_timings(runs_csv(run_suite(s, {.threads = 1}).rows));
  const std::string two = without_timings(runs_csv(run_suite(s, {.threads = 2}).rows));
  EXPECT_EQ(one, two);

  const TempDir dir;
  const std::string a = dir.file("a"), b = dir.file("b"), m = dir.file("m");
  for (const auto& [path, k] : {std::pair{a, 1}, std::pair{b, 2}}) {
    const Shard shard{k, 2};
    write_outputs(path, info, run_suite(s, {.threads = 1, .shard = shard}), shard, 1);
  }
  EXPECT_LT(parse_runs_csv(read_text(a + "/runs.csv"), "a").size(), s.run_count());
  merge_outputs({b, a}, m);
  EXPECT_EQ(without_timings(read_text(m + "/runs.csv")), one);
  // The planner settings come through bench.json into the merged summary.
  EXPECT_NE(read_text(m + "/summary.md").find("lookahead 2; body paths rrt_connect;"),
            std::string::npos);
  for (const char* f :
       {"summary.md", "report.html", "ompl.log", "success.png", "margin.png", "time_per_plan.png",
        "steps_per_metre.png", "plan_stairs_up_hand.png", "bench.json"})
    EXPECT_TRUE(std::filesystem::exists(m + "/" + f)) << f;

  // Merging refuses what does not fit.
  expect_error([&] { merge_outputs({a}, m); }, {"1 of 2 shards"});
  expect_error([&] { merge_outputs({a, a}, m); }, {"given twice"});
  expect_error([&] { merge_outputs({dir.file("nothing")}, m); }, {"no bench.json"});
  const std::string other = dir.file("other");
  const Suite s2 = parse_suite(tiny_suite("tiny", R"( "seeds": [2],)"), "", "tiny2");
  write_outputs(other, SuiteInfo::of(s2), run_suite(s2, {.shard = {2, 2}}), {2, 2}, 1);
  expect_error([&] { merge_outputs({a, other}, m); }, {"another suite"});
}

TEST(Bench, RunsCsvRoundTripsAndMalformedFilesAreRefused) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const std::string csv = runs_csv(run_suite(s, {.threads = 2}).rows);
  EXPECT_EQ(runs_csv(parse_runs_csv(csv, "runs.csv")), csv);
  EXPECT_NE(csv.find(",small,1,"), std::string::npos) << "the feasible column";
  std::string header = csv.substr(0, csv.find('\n'));
  std::string expected;
  for (auto c : csv_columns()) {
    if (!expected.empty()) expected += ',';
    expected += c;
  }
  EXPECT_EQ(header, expected);
  expect_error([&] { (void)parse_runs_csv("", "r.csv"); }, {"r.csv", "empty"});
  expect_error([&] { (void)parse_runs_csv("a,b\n", "r.csv"); }, {"r.csv", "line 1", "header"});
  expect_error([&] { (void)parse_runs_csv(header + "\n1,2,3\n", "r.csv"); },
               {"line 2", "3 fields"});
  std::string row = csv.substr(csv.find('\n') + 1);
  row = row.substr(0, row.find('\n'));
  const std::string bad_status =
      header + "\n" + row.replace(row.find(",success,"), 9, ",flying,") + "\n";
  expect_error([&] { (void)parse_runs_csv(bad_status, "r.csv"); }, {"plan status", "flying"});
  std::string bad_feasible = csv.substr(csv.find('\n') + 1);
  bad_feasible =
      header + "\n" + bad_feasible.replace(bad_feasible.find(",small,1,"), 9, ",small,x,");
  expect_error([&] { (void)parse_runs_csv(bad_feasible, "r.csv"); }, {"line 2", "feasible"});
}

TEST(Bench, RunsOnInfeasibleTerrainAreCountedAsRefused) {
  const Suite s =
      parse_suite(one_generated(R"("kind": "wall", "difficulty": 1, "step_height_x_max_step": 2)",
                                R"("feasible": false, )"),
                  "", "s");
  const BenchResult r = run_suite(s, {.threads = 2, .pictures = false});
  ASSERT_EQ(r.rows.size(), 1U);
  EXPECT_FALSE(r.rows[0].feasible);
  EXPECT_NE(r.rows[0].status, planners::PlanStatus::kSuccess);
  const std::string md = summary_markdown(SuiteInfo::of(s), r.rows, {}, r.seconds, 2);
  EXPECT_NE(md.find("## Infeasible by construction: refused"), std::string::npos);
  EXPECT_NE(md.find("| wall | hand | 1/1 | 0 |"), std::string::npos) << md;
  EXPECT_NE(runs_csv(r.rows).find(",small,0,"), std::string::npos);
}

TEST(Bench, SummaryHasTheTablesAndTheOmplLogItsPlanners) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const BenchResult r = run_suite(s, {.threads = 2, .pictures = false});
  const SuiteInfo info = SuiteInfo::of(s);
  const std::string md = summary_markdown(info, r.rows, {}, r.seconds, 2);
  for (const char* needle : {"## Success rate", "| stairs_up |", "## hand − zero, paired",
                             "McNemar", "## Why runs did not succeed", "success.png"})
    EXPECT_NE(md.find(needle), std::string::npos) << needle;
  const std::string log = ompl_log(info, r.rows, r.seconds);
  EXPECT_EQ(log.rfind("footfall version ", 0), 0U);
  EXPECT_NE(log.find("\n3 planners\nhand\n"), std::string::npos);
  EXPECT_NE(log.find("\n4 runs\n"), std::string::npos);  // 2 terrains × 2 pairs per scorer
  EXPECT_NE(log.find("status|success|fell|stuck|"), std::string::npos);
}

TEST(Bench, TheOmplLogsPropertiesAreTheColumnTables) {
  const Suite s = parse_suite(tiny_suite(), "", "tiny");
  const BenchResult r = run_suite(s, {.threads = 2, .pictures = false});
  const std::string log = ompl_log(SuiteInfo::of(s), r.rows, r.seconds);
  // What the table says the log holds: each column with an OMPL property, then "solved".
  std::vector<std::string> expected;
  for (const Column& c : run_columns())
    if (!c.ompl.name.empty())
      expected.push_back(std::string(c.ompl.name) + " " + std::string(c.ompl.type));
  expected.emplace_back("solved BOOLEAN");
  // What the log holds, for the first planner.
  std::istringstream in(log);
  std::string line;
  while (std::getline(in, line) && line.find(" properties for each run") == std::string::npos) {
  }
  ASSERT_EQ(line, std::to_string(expected.size()) + " properties for each run");
  std::vector<std::string> listed;
  for (std::size_t k = 0; k < expected.size() && std::getline(in, line); ++k)
    listed.push_back(line);
  EXPECT_EQ(listed, expected);
  // Each run's line has one entry per property.
  ASSERT_TRUE(std::getline(in, line));
  EXPECT_EQ(line, "4 runs");
  ASSERT_TRUE(std::getline(in, line));
  std::size_t entries = 0;
  for (std::size_t at = 0; (at = line.find("; ", at)) != std::string::npos; at += 2) ++entries;
  EXPECT_EQ(entries, expected.size()) << line;
  // The ENUM columns are the log's enum types, each with its values.
  std::size_t enums = 0;
  for (const Column& c : run_columns()) enums += c.ompl.type == "ENUM";
  const std::string enum_types = std::to_string(enums) + " enum types\nkind|";
  EXPECT_NE(log.find(enum_types), std::string::npos);
  std::string cause_values = "\ncause|";
  cause_values += planners::failure_cause_names()[0];
  EXPECT_NE(log.find(cause_values + "|"), std::string::npos);
}

}  // namespace
}  // namespace footfall::bench
