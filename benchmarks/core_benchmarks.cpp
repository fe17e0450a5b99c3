// Micro-benchmarks of the step loop's pieces: the support margin, the feature
// vector, one transition and one greedy step over the grid's 70 actions.
// Run: footfall_microbench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "footfall/learning/features.hpp"
#include "footfall/learning/policy.hpp"
#include "footfall/learning/trainer.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/model/stance.hpp"
#include "footfall/stability/com_refine.hpp"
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

/// Times choose_action from `s` and reports how many actions were feasible.
void time_greedy_steps(benchmark::State& state, const StepModel& model, const Scorer& scorer,
                       const State& s) {
  Rng rng(1);
  Transition chosen, scratch;
  int feasible = 0;
  for (auto _ : state) {
    const Choice c = choose_action(model, s, scorer, {}, rng, chosen, scratch);
    benchmark::DoNotOptimize(c);
    feasible = c.feasible;
  }
  state.counters["feasible"] = feasible;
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
  time_greedy_steps(state, model, scorer, s);
  state.SetLabel(std::string(to_string(rule)));
}
/// The worst case: the start stance, where almost every action is feasible.
void BM_GreedyStepAtStart(benchmark::State& state) {
  const auto rule = static_cast<ComRule>(state.range(0));
  const StepModel model = bench_model(rule);
  const ValueFunction value = trained_value(model);
  const LearnedScorer scorer(value, 0.95, PolicyTarget::kAfterstate);
  const State s = model.start().next;
  time_greedy_steps(state, model, scorer, s);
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

/// Training as the report experiment trains (issue 16's fast-training
/// target: ≤ 1 s): 100 TD(0) trajectories on flat ground from W = 0, the
/// default options (seed35, α 0.05, ε 0.1, step cap 1000), seed 1, under
/// the incentre rule. Reports the transitions one run takes.
void BM_Train100Flat(benchmark::State& state) {
  const StepModel model = bench_model(ComRule::kIncentre);
  TrainOptions t;
  t.trajectories = 100;
  t.seed = 1;
  std::int64_t transitions = 0;
  for (auto _ : state) {
    const TrainResult r = train_td0(model, t);
    benchmark::DoNotOptimize(r.value.weights().data());
    transitions = r.transitions;
  }
  state.counters["transitions"] = static_cast<double>(transitions);
}
BENCHMARK(BM_Train100Flat)->Unit(benchmark::kMillisecond);

/// One `refine` solve (SLSQP from the incentre) for the stance after a foot
/// landed, 40 steps into a learned walk under `refine`.
void BM_RefineCom(benchmark::State& state) {
  const StepModel model = bench_model(ComRule::kRefine);
  const State s = walked_state(model, trained_value(model), 40);
  const RobotModel& robot = model.config().robot;
  Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
  for (const auto& f : s.stance.p_WF) centroid += 0.25 * f.head<2>();
  const Eigen::Vector2d heading(s.R_WB(0, 0), s.R_WB(1, 0));
  const ComShiftInput in = make_com_shift_input(
      robot, s.stance.p_WF, s.stance.next_leg, s.R_WB, s.stance.body.p_WB.z(), heading,
      s.stance.body.p_WB.head<2>(), centroid, model.config().grid.cell_m, model.config().refine);
  int evaluations = 0;
  for (auto _ : state) {
    const ComRefinement r = refine_com(in, model.config().refine);
    benchmark::DoNotOptimize(r);
    evaluations = r.evaluations;
  }
  state.counters["evaluations"] = evaluations;
  state.SetLabel("SLSQP");
}
BENCHMARK(BM_RefineCom)->Unit(benchmark::kMicrosecond);

/// `refine` over 64 random stances (feet up to 6 cm from under their hips,
/// shifted 5 cm forward), cycled: the solver works harder where reach binds.
void BM_RefineComRandom(benchmark::State& state) {
  const RobotModel robot;
  const RefineOptions options;
  Rng rng(3);
  std::vector<ComShiftInput> inputs;
  while (inputs.size() < 64) {
    std::array<Eigen::Vector3d, 4> feet;
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (Leg leg : kLegs) {
      const Eigen::Vector2d h = robot.hip_B(leg);
      feet[index(leg)] = {h.x() + 0.12 * (rng.uniform01() - 0.5) + 0.05,
                          h.y() + 0.06 * (rng.uniform01() - 0.5), 0.0};
      centroid += 0.25 * feet[index(leg)].head<2>();
    }
    const BodyPose pose = body_following_feet(robot, feet, centroid);
    inputs.push_back(make_com_shift_input(
        robot, feet, kLegs[rng.uniform_int(4)], pose.R_WB(), pose.p_WB.z(),
        {std::cos(pose.yaw_rad), std::sin(pose.yaw_rad)}, centroid, centroid, 0.02, options));
  }
  std::size_t i = 0;
  long evaluations = 0, solves = 0;
  for (auto _ : state) {
    const ComRefinement r = refine_com(inputs[i++ & 63], options);
    benchmark::DoNotOptimize(r);
    evaluations += r.evaluations;
    ++solves;
  }
  state.counters["mean_evaluations"] =
      static_cast<double>(evaluations) / static_cast<double>(solves);
}
BENCHMARK(BM_RefineComRandom)->Unit(benchmark::kMicrosecond);

/// A greedy step under `refine`: 70 actions screened with the incentre
/// target, the best four refined with NLopt.
void BM_GreedyStepRefine(benchmark::State& state) {
  const StepModel model = bench_model(ComRule::kRefine);
  const ValueFunction value = trained_value(model);
  const LearnedScorer scorer(value, 0.95, PolicyTarget::kAfterstate);
  const State s = walked_state(model, value, 40);
  time_greedy_steps(state, model, scorer, s);
  state.SetLabel("top 4 refined");
}
BENCHMARK(BM_GreedyStepRefine)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace footfall
