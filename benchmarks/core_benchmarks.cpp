// Micro-benchmarks of the step loop's pieces: the support margin, the feature
// vector, one transition and one greedy step over the grid's 70 actions.
// Run: footfall_microbench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <vector>

#include "footfall/learning/features.hpp"
#include "footfall/learning/policy.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/stability/support_polygon.hpp"

namespace footfall {
namespace {

std::vector<Eigen::Vector2d> random_points(int n, std::uint64_t seed) {
  Rng rng(seed);
  std::vector<Eigen::Vector2d> pts(static_cast<std::size_t>(n));
  for (auto& p : pts) p = {rng.uniform01() * 0.5 - 0.25, rng.uniform01() * 0.3 - 0.15};
  return pts;
}

void BM_TriangleMargin(benchmark::State& state) {
  const auto queries = random_points(1024, 1);
  const Eigen::Vector2d a{0.18, -0.1}, b{-0.18, 0.1}, c{-0.18, -0.1};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(triangle_support(a, b, c, queries[i++ & 1023]));
  }
}
BENCHMARK(BM_TriangleMargin);

void BM_FourFootPolygonMargin(benchmark::State& state) {
  const auto queries = random_points(1024, 2);
  const std::array<Eigen::Vector2d, 4> feet{
      Eigen::Vector2d{0.18, 0.1}, {0.18, -0.1}, {-0.18, 0.1}, {-0.18, -0.1}};
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(polygon_support(feet, queries[i++ & 1023]));
  }
}
BENCHMARK(BM_FourFootPolygonMargin);

StepModel bench_model(ComRule rule) {
  StepModelConfig c;
  c.com_rule = rule;
  return StepModel(c, ReferencePath::straight(Eigen::Vector2d::Zero(), 0.0, 1000.0));
}

/// A state some steps into a learned walk, so the benchmark sees a typical stance.
State walked_state(const StepModel& model, const ValueFunction& value, int steps) {
  const LearnedScorer scorer(value, 0.95, PolicyTarget::kAfterstate);
  Rng rng(1);
  Transition chosen, scratch;
  State s = model.start().next;
  for (int k = 0; k < steps; ++k) {
    if (choose_action(model, s, scorer, {}, rng, chosen, scratch).action < 0) break;
    if (chosen.outcome != StepOutcome::kStable) break;
    s = chosen.next;
  }
  return s;
}

/// The value the report experiment's row (c)/(d) learns: 100 trajectories, seed 1.
ValueFunction trained_value(const StepModel& model) {
  TrainOptions t;
  t.trajectories = 100;
  t.seed = 1;
  return train_td0(model, t).value;
}

void BM_Seed35FeaturesRaw(benchmark::State& state) {
  const StepModel model = bench_model(ComRule::kIncentre);
  const State s = model.start().next;
  FeatureVector phi;
  for (auto _ : state) {
    compute_features(FeatureSet::kSeed35, s, phi);
    benchmark::DoNotOptimize(phi.data());
  }
}
BENCHMARK(BM_Seed35FeaturesRaw);

void BM_Seed35FeaturesScaled(benchmark::State& state) {
  const StepModel model = bench_model(ComRule::kIncentre);
  const ValueFunction value =
      ValueFunction::zero(FeatureSet::kSeed35, Scaling::kScaled, model.config().robot);
  const State s = model.start().next;
  FeatureVector phi;
  for (auto _ : state) {
    value.features(s, phi);
    benchmark::DoNotOptimize(phi.data());
  }
}
BENCHMARK(BM_Seed35FeaturesScaled);

void BM_OneTransition(benchmark::State& state) {
  const StepModel model = bench_model(ComRule::kIncentre);
  const State s = walked_state(model, trained_value(model), 40);
  Transition t;
  int a = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(model.step(s, a, t));
    a = (a + 1) % model.action_count();
  }
}
BENCHMARK(BM_OneTransition);

/// One greedy step 40 steps into a learned walk: every one of the 70 actions
/// stepped, the feasible ones scored by the learned value (features, scaling,
/// dot product), the best kept. The cost grows with the feasible count.
void BM_GreedyStep(benchmark::State& state) {
  const auto rule = static_cast<ComRule>(state.range(0));
  const StepModel model = bench_model(rule);
  const ValueFunction value = trained_value(model);
  const LearnedScorer scorer(value, 0.95, PolicyTarget::kAfterstate);
  const State s = walked_state(model, value, 40);
  Rng rng(1);
  Transition chosen, scratch;
  int feasible = 0;
  for (auto _ : state) {
    const Choice c = choose_action(model, s, scorer, {}, rng, chosen, scratch);
    benchmark::DoNotOptimize(c);
    feasible = c.feasible;
  }
  state.counters["feasible"] = feasible;
  state.SetLabel(std::string(to_string(rule)));
}
/// The worst case: the start stance, where almost every action is feasible.
void BM_GreedyStepAtStart(benchmark::State& state) {
  const auto rule = static_cast<ComRule>(state.range(0));
  const StepModel model = bench_model(rule);
  const ValueFunction value = trained_value(model);
  const LearnedScorer scorer(value, 0.95, PolicyTarget::kAfterstate);
  const State s = model.start().next;
  Rng rng(1);
  Transition chosen, scratch;
  int feasible = 0;
  for (auto _ : state) {
    const Choice c = choose_action(model, s, scorer, {}, rng, chosen, scratch);
    benchmark::DoNotOptimize(c);
    feasible = c.feasible;
  }
  state.counters["feasible"] = feasible;
  state.SetLabel(std::string(to_string(rule)));
}
BENCHMARK(BM_GreedyStepAtStart)
    ->Arg(static_cast<int>(ComRule::kFixed))
    ->Arg(static_cast<int>(ComRule::kIncentre))
    ->Unit(benchmark::kMicrosecond);

BENCHMARK(BM_GreedyStep)
    ->Arg(static_cast<int>(ComRule::kFixed))
    ->Arg(static_cast<int>(ComRule::kIncentre))
    ->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace footfall
