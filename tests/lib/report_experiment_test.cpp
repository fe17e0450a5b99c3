#include "footfall/learning/report_experiment.hpp"

#include <gtest/gtest.h>

#include <algorithm>

namespace footfall {
namespace {

const Strategy& find(const std::vector<Strategy>& all, const std::string& name) {
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const auto& s) { return s.name == name; });
  EXPECT_NE(it, all.end()) << name;
  return *it;
}

// The claim: learning is what makes the difference. Under the report's
// own fixed COM rule, after 100 trajectories, the correct update with scaled
// features walks ≥ 200 steps without a fall on at least 4 of 5 seeds, while
// W = 0 falls within 10 steps; under incentre it walks the whole 1000 steps.
TEST(ReportExperiment, LearningMakesTheDifferenceUnderTheFixedRule) {
  const auto all = report_strategies();
  const std::vector<Strategy> rows{find(all, "c"), find(all, "zero-fixed"), find(all, "d")};
  const ReportOptions o{
      .seeds = 5, .first_seed = 1, .trajectories = 100, .step_cap = 1000, .threads = 2};
  const auto results = run_report_experiment(rows, o);
  ASSERT_EQ(results.size(), 3u);

  const StrategyResult& learned_fixed = results[0];
  const int long_walks = static_cast<int>(
      std::count_if(learned_fixed.walks.begin(), learned_fixed.walks.end(),
                    [](const WalkResult& w) { return w.steps >= 200 && w.end != WalkEnd::kFall; }));
  EXPECT_GE(long_walks, 4);

  for (const WalkResult& w : results[1].walks) {  // W = 0 under the fixed rule
    EXPECT_EQ(w.end, WalkEnd::kFall);
    EXPECT_LT(w.steps, 10);
  }
  for (const WalkResult& w : results[2].walks) {  // learned under incentre
    EXPECT_EQ(w.end, WalkEnd::kStepCap);
    EXPECT_EQ(w.steps, 1000);
  }
}

TEST(ReportExperiment, ResultsDoNotDependOnTheThreadCount) {
  const auto all = report_strategies();
  const std::vector<Strategy> rows{find(all, "a"), find(all, "c"), find(all, "hand-fixed")};
  ReportOptions o{.seeds = 3, .first_seed = 4, .trajectories = 20, .step_cap = 150, .threads = 1};
  const auto one = run_report_experiment(rows, o);
  o.threads = 2;
  int calls = 0;
  const auto two = run_report_experiment(rows, o, [&](int done, int total) {
    ++calls;
    EXPECT_LE(done, total);
  });
  EXPECT_EQ(calls, 9);
  for (std::size_t r = 0; r < rows.size(); ++r) {
    EXPECT_EQ(one[r].max_steps, two[r].max_steps);
    for (std::size_t k = 0; k < one[r].walks.size(); ++k) {
      EXPECT_EQ(one[r].walks[k].steps, two[r].walks[k].steps);
      EXPECT_EQ(one[r].walks[k].min_margin_m, two[r].walks[k].min_margin_m);
    }
  }
}

TEST(ReportExperiment, ReportRowUsesTheReportsSettings) {
  const auto all = report_strategies();  // a reference into a temporary would dangle
  const Strategy& a = find(all, "a");
  EXPECT_EQ(a.train.update, UpdateRule::kSeedLiteral);
  EXPECT_EQ(a.train.scaling, Scaling::kRaw);
  EXPECT_EQ(a.train.gamma, 1.0);
  EXPECT_EQ(a.train.target, PolicyTarget::kValueOnly);
  EXPECT_EQ(a.com_rule, ComRule::kFixed);
}

}  // namespace
}  // namespace footfall
