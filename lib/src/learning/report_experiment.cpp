#include "footfall/learning/report_experiment.hpp"

#include <algorithm>
#include <atomic>
#include <limits>
#include <mutex>
#include <thread>

#include "footfall/error.hpp"
#include "footfall/parallel.hpp"

namespace footfall {

namespace {

TrainOptions report_training() {
  TrainOptions t;
  t.update = UpdateRule::kSeedLiteral;
  t.scaling = Scaling::kRaw;
  t.gamma = 1.0;
  t.target = PolicyTarget::kValueOnly;
  return t;
}

TrainOptions footfall_training(Scaling scaling, FeatureSet set = FeatureSet::kSeed35) {
  TrainOptions t;
  t.scaling = scaling;
  t.features = set;
  return t;
}

struct Job {
  std::size_t strategy;
  std::size_t seed_index;
};

struct RunOutcome {
  WalkResult walk;
  bool diverged{false};
};

RunOutcome run_one(const Strategy& s, std::uint64_t seed, const ReportOptions& o) {
  const StepModel model(report_model_config(s.com_rule),
                        ReferencePath::straight(Eigen::Vector2d::Zero(), 0.0, 1000.0));
  const WalkOptions walk_options{.max_steps = o.step_cap, .seed = seed};
  switch (s.scorer) {
    case StrategyScorer::kZero:
      return {walk(model, ZeroScorer{}, walk_options)};
    case StrategyScorer::kHand:
      return {walk(model, HandTunedScorer(model.config().robot), walk_options)};
    case StrategyScorer::kLearned:
      break;
  }
  TrainOptions t = s.train;
  t.seed = seed;
  t.trajectories = o.trajectories;
  t.step_cap = o.step_cap;
  const TrainResult trained = train_td0(model, t);
  return {walk(model, LearnedScorer(trained.value, t.gamma, t.target), walk_options),
          trained.diverged};
}

}  // namespace

StepModelConfig report_model_config(ComRule rule, const StepModelConfig& base) {
  StepModelConfig c = base;
  c.com_rule = rule;
  return c;
}

std::vector<Strategy> report_strategies() {
  using enum StrategyScorer;
  const auto scaled = footfall_training(Scaling::kScaled);
  return {
      {"a", "report: literal update, fixed, raw, gamma=1, argmax V(s')", kLearned, ComRule::kFixed,
       report_training()},
      {"a2", "literal update, fixed, scaled (footfall's policy)", kLearned, ComRule::kFixed,
       [] {
         TrainOptions t = footfall_training(Scaling::kScaled);
         t.update = UpdateRule::kSeedLiteral;
         return t;
       }()},
      {"b", "correct update, fixed, raw", kLearned, ComRule::kFixed,
       footfall_training(Scaling::kRaw)},
      {"c", "correct update, fixed, scaled", kLearned, ComRule::kFixed, scaled},
      {"d", "correct update, incentre, scaled", kLearned, ComRule::kIncentre, scaled},
      {"e", "as (d) with seed23 (no joint angles)", kLearned, ComRule::kIncentre,
       footfall_training(Scaling::kScaled, FeatureSet::kSeed23)},
      {"f", "correct update, incentre, raw", kLearned, ComRule::kIncentre,
       footfall_training(Scaling::kRaw)},
      {"zero-fixed", "W = 0 (reward only), fixed", kZero, ComRule::kFixed, {}},
      {"zero-incentre", "W = 0 (reward only), incentre", kZero, ComRule::kIncentre, {}},
      {"hand-fixed", "hand-tuned, fixed", kHand, ComRule::kFixed, {}},
      {"hand-incentre", "hand-tuned, incentre", kHand, ComRule::kIncentre, {}},
  };
}

std::vector<Strategy> com_rule_strategies() {
  std::vector<Strategy> rows;
  for (std::string_view name : com_rule_names()) {
    const ComRule rule = com_rule_from_string(name);
    rows.push_back({std::string(name), "learned (correct, scaled seed35), " + std::string(name),
                    StrategyScorer::kLearned, rule, footfall_training(Scaling::kScaled)});
  }
  return rows;
}

std::vector<StrategyResult> run_report_experiment(const std::vector<Strategy>& strategies,
                                                  const ReportOptions& o,
                                                  const std::function<void(int, int)>& on_run) {
  FOOTFALL_CHECK(o.seeds > 0 && o.trajectories >= 0 && o.step_cap > 0 && o.threads > 0, o.seeds,
                 o.trajectories, o.step_cap, o.threads);
  std::vector<StrategyResult> results(strategies.size());
  std::vector<Job> jobs;
  for (std::size_t s = 0; s < strategies.size(); ++s) {
    results[s].strategy = strategies[s];
    results[s].walks.resize(static_cast<std::size_t>(o.seeds));
    for (int k = 0; k < o.seeds; ++k) {
      results[s].seeds.push_back(o.first_seed + static_cast<std::uint64_t>(k));
      jobs.push_back({s, static_cast<std::size_t>(k)});
    }
  }
  std::mutex mutex;
  parallel_for(
      jobs.size(), o.threads,
      [&](std::size_t i) {
        const Job& job = jobs[i];
        StrategyResult& r = results[job.strategy];
        RunOutcome out = run_one(r.strategy, r.seeds[job.seed_index], o);
        r.walks[job.seed_index] = std::move(out.walk);
        const std::scoped_lock lock(mutex);
        r.diverged += out.diverged ? 1 : 0;
      },
      on_run);
  for (StrategyResult& r : results) {
    double sum = 0.0;
    r.min_margin_m = std::numeric_limits<double>::infinity();
    for (const WalkResult& w : r.walks) {
      r.max_steps = std::max(r.max_steps, w.steps);
      r.min_margin_m = std::min(r.min_margin_m, w.min_margin_m);
      r.mean_margin_m += w.mean_margin_m / static_cast<double>(r.walks.size());
      sum += w.steps;
      r.capped += w.steps >= o.step_cap ? 1 : 0;
    }
    r.mean_steps = sum / static_cast<double>(r.walks.size());
  }
  return results;
}

}  // namespace footfall
