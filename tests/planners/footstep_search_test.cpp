#include "footfall/planners/footstep_search.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <limits>
#include <memory>
#include <string>

#include "footfall/error.hpp"
#include "footfall/learning/policy.hpp"
#include "footfall/learning/weights_io.hpp"

namespace footfall::planners {
namespace {

constexpr float kGap = std::numeric_limits<float>::quiet_NaN();

/// The step model as FootstepPlanner::plan makes it, along a straight path
/// from (0, 0) along +x.
struct World {
  std::shared_ptr<const FootholdMap> map;
  StepModel model;
  State start;
};

World world(std::shared_ptr<const FootholdMap> map, double path_m, RobotModel robot = {}) {
  StepModelConfig config;
  config.robot = robot;
  config.grid = action_grid_preset("nav144", robot.grid_cell_m);
  config.terrain = map;
  config.goal_tolerance_m = 0.0;
  config.keep_feet_on_their_side = true;
  config.reward.progress_per_m = kNavigationProgressReward;
  StepModel model(config, ReferencePath::straight({0.0, 0.0}, 0.0, path_m));
  const State start = model.start({0.0, 0.0}, 0.0).next;
  return {std::move(map), std::move(model), start};
}

World flat(double length_m) {
  return world(
      std::make_shared<FootholdMap>(flat_foothold_map({-0.6, -1.0}, {length_m + 1.0, 1.0}, 0.02)),
      length_m + 0.5);
}

/// A 2 cm height grid over [−0.6, length + 1] × [−1, 1]: `height(x, y)`, NaN for no support.
World terrain(double length_m, const std::function<float(double, double)>& height) {
  HeightGrid g = HeightGrid::flat(
      {-0.6, -1.0}, static_cast<int>(std::lround((length_m + 1.6) / 0.02)), 100, 0.02);
  for (int j = 0; j < g.geometry.ny; ++j)
    for (int i = 0; i < g.geometry.nx; ++i) {
      const Eigen::Vector2d p = g.geometry.centre_W(i, j);
      g.at(i, j) = height(p.x(), p.y());
    }
  return world(std::make_shared<FootholdMap>(FootholdMap::from_heights(g)), length_m + 0.5);
}

void expect_stable_chain(const SearchResult& r) {
  EXPECT_EQ(r.transitions.size(), r.actions.size());
  EXPECT_EQ(r.transitions.size(), r.step_costs.size());
  for (const Transition& t : r.transitions) {
    EXPECT_EQ(t.outcome, StepOutcome::kStable);
    EXPECT_GE(t.next.support.margin_m, 0.0);
  }
}

/// Stepping stones: 10 cm squares every 20 cm over no support, x in [1, 2].
float stones(double x, double y) {
  if (x < 1.0 || x > 2.0) return 0.0F;
  const double u = std::fmod(x - 1.0, 0.2), v = std::fmod(std::abs(y) + 10.0, 0.2);
  return u < 0.1 && v < 0.1 ? 0.0F : kGap;
}

/// A 20 cm band without support across the whole map at x = 1.
float gap_band(double x, double /*y*/) { return x > 1.0 && x < 1.2 ? kGap : 0.0F; }

/// One pass at the first weight: what the tests that do not test the schedule use.
SearchOptions one_pass(int max_expansions = 5000) {
  SearchOptions o;
  o.final_weight = o.initial_weight;
  o.max_expansions = max_expansions;
  o.max_time_s = 60.0;
  return o;
}

/// The greedy choose_action loop (no dead-end check): where it ends.
struct GreedyEnd {
  bool reached{false};
  int steps{0};
  double x_m{0.0};
};

GreedyEnd greedy(const World& w, const Scorer& scorer, const Eigen::Vector2d& goal, double tol_m,
                 int max_steps) {
  Rng rng(1);
  Transition chosen, scratch;
  State s = w.start;
  GreedyEnd e;
  for (; e.steps < max_steps; ++e.steps) {
    if ((s.stance.body.p_WB.head<2>() - goal).norm() <= tol_m) {
      e.reached = true;
      break;
    }
    const Choice c = choose_action(w.model, s, scorer, {}, rng, chosen, scratch);
    if (c.action < 0 || chosen.outcome != StepOutcome::kStable) break;
    s = chosen.next;
  }
  e.x_m = s.stance.body.p_WB.x();
  return e;
}

const HandTunedScorer& hand() {
  static const HandTunedScorer scorer{RobotModel{}};
  return scorer;
}

TEST(FootstepSearch, ReachesAGoalTwoMetresAheadOnFlatGroundWithEveryStepStable) {
  const World w = flat(2.0);
  SearchOptions o;
  o.max_expansions = 3000;  // the schedule's later passes spend what is left
  o.max_time_s = 60.0;      // the time budget would make it depend on the machine
  const SearchResult r = search_footsteps(w.model, w.start, {2.0, 0.0}, 0.1, hand(), 1, o);
  ASSERT_EQ(r.status, SearchStatus::kSuccess) << r.message;
  EXPECT_LE(r.distance_to_goal_m, 0.1);
  EXPECT_GT(r.start_distance_m, 1.5);
  ASSERT_FALSE(r.transitions.empty());
  expect_stable_chain(r);
  EXPECT_GE(r.generated, r.expansions);
  EXPECT_GE(r.passes, 1);
  EXPECT_GE(r.final_weight, 1.0);
  EXPECT_LE(r.final_weight, o.initial_weight);
  EXPECT_GT(r.expansions_per_second(), 0.0);
  // Each step costs at least step_cost and less than step_cost + rank_penalty.
  double sum = 0.0;
  for (double c : r.step_costs) {
    EXPECT_GE(c, o.step_cost - 1e-12);
    EXPECT_LT(c, o.step_cost + o.rank_penalty);
    sum += c;
  }
  EXPECT_NEAR(sum, r.cost, 1e-9);
}

TEST(FootstepSearch, TheSameSeedGivesTheSameSequenceBitForBit) {
  const World w = terrain(3.0, stones);
  SearchOptions o;
  o.max_expansions = 1500;
  o.max_time_s = 60.0;  // the time budget would make it depend on the machine
  const SearchResult a = search_footsteps(w.model, w.start, {2.5, 0.0}, 0.1, hand(), 7, o);
  const SearchResult b = search_footsteps(w.model, w.start, {2.5, 0.0}, 0.1, hand(), 7, o);
  ASSERT_EQ(a.status, SearchStatus::kSuccess) << a.message;
  EXPECT_EQ(a.actions, b.actions);
  EXPECT_EQ(a.step_costs, b.step_costs);
  EXPECT_EQ(a.cost, b.cost);
  EXPECT_EQ(a.expansions, b.expansions);
  EXPECT_EQ(a.generated, b.generated);
  ASSERT_EQ(a.transitions.size(), b.transitions.size());
  for (std::size_t k = 0; k < a.transitions.size(); ++k) {
    EXPECT_EQ(a.transitions[k].next.stance.p_WF, b.transitions[k].next.stance.p_WF);
    EXPECT_EQ(a.transitions[k].next.stance.body.p_WB, b.transitions[k].next.stance.body.p_WB);
  }
}

template <typename F>
void expect_error_naming(F f, const std::string& field) {
  try {
    f();
    ADD_FAILURE() << "no error for " << field;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
  }
}

TEST(FootstepSearch, BadOptionsAndUnknownNamesThrowNamingTheField) {
  const World w = flat(1.0);
  const auto run = [&](SearchOptions o) {
    return [&w, o] { search_footsteps(w.model, w.start, {1.0, 0.0}, 0.1, hand(), 1, o); };
  };
  expect_error_naming(run({.initial_weight = 0.5}), "initial_weight");
  expect_error_naming(run({.initial_weight = 2.0, .final_weight = 3.0}), "final_weight");
  expect_error_naming(run({.final_weight = 0.9}), "final_weight");
  expect_error_naming(run({.weight_decrement = 0.0}), "weight_decrement");
  expect_error_naming(run({.max_expansions = 0}), "max_expansions");
  expect_error_naming(run({.max_time_s = 0.0}), "max_time_s");
  expect_error_naming(run({.max_time_s = -1.0}), "max_time_s");
  expect_error_naming(run({.max_open = 0}), "max_open");
  expect_error_naming(run({.max_open = kMaxSearchOpen + 1}), "max_open");
  expect_error_naming(run({.lattice_cell_m = 0.0}), "lattice_cell_m");
  expect_error_naming(run({.step_cost = 0.0}), "step_cost");
  expect_error_naming(run({.rank_penalty = -1.0}), "rank_penalty");
  expect_error_naming(run({.body_advance_scale = 0.0}), "body_advance_scale");
  expect_error_naming(run({.step_pass = static_cast<StepPass>(7)}), "step_pass");
  expect_error_naming(
      [&] {
        search_footsteps(w.model, w.start, {1.0, 0.0}, 0.0, hand(), 1);
      },
      "goal_tolerance_m");
  expect_error_naming(
      [&] {
        search_receding(w.model, w.start, {1.0, 0.0}, 0.1, hand(), 1,
                        {.horizon_m = 1.0, .commit_m = 2.0});
      },
      "commit_m");
  expect_error_naming(
      [&] {
        RecedingOptions o;
        o.max_retries = -1;
        search_receding(w.model, w.start, {1.0, 0.0}, 0.1, hand(), 1, o);
      },
      "max_retries");
  expect_error_naming([] { search_status_from_string("done"); }, "unknown search status 'done'");
  expect_error_naming([] { search_budget_from_string("steps"); }, "unknown search budget");
  EXPECT_EQ(search_status_from_string("open_list_full"), SearchStatus::kOpenListFull);
  EXPECT_EQ(to_string(SearchBudget::kMaxTime), "max_time_s");
}

TEST(FootstepSearch, ATinyExpansionBudgetReturnsAPartialPlanCloserToTheGoal) {
  const World w = flat(2.0);
  const SearchResult r =
      search_footsteps(w.model, w.start, {2.0, 0.0}, 0.1, hand(), 1, one_pass(10));
  EXPECT_EQ(r.status, SearchStatus::kBudgetExhausted);
  EXPECT_EQ(r.budget, SearchBudget::kMaxExpansions);
  EXPECT_NE(r.message.find("max_expansions = 10"), std::string::npos) << r.message;
  EXPECT_EQ(r.expansions, 10);
  ASSERT_FALSE(r.transitions.empty());
  expect_stable_chain(r);
  EXPECT_LT(r.distance_to_goal_m, r.start_distance_m - 0.1);
}

TEST(FootstepSearch, AFullOpenListEndsWithAStatusNamingTheCap) {
  const World w = flat(2.0);
  SearchOptions o = one_pass();
  o.max_open = 50;  // fewer than one expansion's successors
  const SearchResult r = search_footsteps(w.model, w.start, {2.0, 0.0}, 0.1, hand(), 1, o);
  EXPECT_EQ(r.status, SearchStatus::kOpenListFull);
  EXPECT_EQ(r.budget, SearchBudget::kMaxOpen);
  EXPECT_NE(r.message.find("max_open = 50"), std::string::npos) << r.message;
  expect_stable_chain(r);
}

TEST(FootstepSearch, AGapWiderThanTheLegsReachEndsWithoutAPath) {
  // 80 cm without support across the map: no foot reaches over it.
  const World w = terrain(3.0, [](double x, double) { return x > 1.0 && x < 1.8 ? kGap : 0.0F; });
  for (const int budget : {400, 3000}) {
    const SearchResult r =
        search_footsteps(w.model, w.start, {2.5, 0.0}, 0.1, hand(), 1, one_pass(budget));
    EXPECT_TRUE(r.status == SearchStatus::kNoPath || r.status == SearchStatus::kBudgetExhausted)
        << r.message;
    expect_stable_chain(r);
    EXPECT_LT(r.distance_to_goal_m, r.start_distance_m);
    EXPECT_LT(r.end(w.start).stance.body.p_WB.x(), 1.0);
  }
}

TEST(FootstepSearch, SucceedsWhereTheGreedyLoopGetsStuck) {
  for (const auto& height : {stones, gap_band}) {
    const World w = terrain(3.0, height);
    const Eigen::Vector2d goal(2.5, 0.0);
    const GreedyEnd g = greedy(w, hand(), goal, 0.1, 400);
    EXPECT_FALSE(g.reached);  // it walks in place before the gap, or falls
    EXPECT_LT(g.x_m, 1.5);
    const SearchResult r = search_footsteps(w.model, w.start, goal, 0.1, hand(), 1, one_pass());
    ASSERT_EQ(r.status, SearchStatus::kSuccess) << r.message;
    expect_stable_chain(r);
  }
}

TEST(FootstepSearch, LowerWeightsNeverMakeTheSolutionCostlier) {
  const World w = terrain(3.0, stones);
  SearchOptions o;
  o.max_expansions = 4000;
  o.max_time_s = 60.0;
  const SearchResult r = search_footsteps(w.model, w.start, {2.5, 0.0}, 0.1, hand(), 1, o);
  ASSERT_EQ(r.status, SearchStatus::kSuccess) << r.message;
  EXPECT_GE(r.passes, 1);
  EXPECT_LE(r.cost, r.first_cost);  // ARA*: each pass keeps the best goal so far
  EXPECT_LE(r.final_weight, o.initial_weight - (r.passes - 1) * o.weight_decrement + 1e-12);
  // The first pass alone finds the first solution.
  const SearchResult first =
      search_footsteps(w.model, w.start, {2.5, 0.0}, 0.1, hand(), 1, one_pass());
  EXPECT_EQ(first.cost, r.first_cost);
}

TEST(FootstepSearch, OnAShortWalkTheScheduleImprovesDownToPlainAStar) {
  // 30 cm ahead (0.4 m goal, 0.1 m tolerance): small enough for weight 1.
  // ARA* at weight 1 matches plain A* where the heuristic is consistent: at
  // scale 1.3 its COM part stays below every measured COM advance.
  const World w = flat(1.0);
  SearchOptions o;
  o.body_advance_scale = 1.3;
  o.max_expansions = 20'000;
  o.max_time_s = 60.0;
  const SearchResult ara = search_footsteps(w.model, w.start, {0.4, 0.0}, 0.1, hand(), 1, o);
  ASSERT_EQ(ara.status, SearchStatus::kSuccess) << ara.message;
  EXPECT_EQ(ara.budget, SearchBudget::kNone);
  EXPECT_EQ(ara.passes, 5);  // weights 5, 4, 3, 2, 1
  EXPECT_EQ(ara.final_weight, 1.0);
  EXPECT_LT(ara.cost, ara.first_cost);  // a later pass found a cheaper plan here
  SearchOptions a_star = o;
  a_star.initial_weight = 1.0;
  const SearchResult plain = search_footsteps(w.model, w.start, {0.4, 0.0}, 0.1, hand(), 1, a_star);
  ASSERT_EQ(plain.status, SearchStatus::kSuccess) << plain.message;
  EXPECT_NEAR(ara.cost, plain.cost, 1e-9);
}

TEST(FootstepSearch, EveryScorerReachesTheFlatGoal) {
  const World w = flat(2.0);
  const WeightsFile weights =
      load_weights(std::string(FOOTFALL_DATA_DIR) + "/weights/navigation.json");
  const LearnedScorer learned = learned_scorer(weights);
  const ZeroScorer zero;
  const RandomScorer random;
  for (const Scorer* scorer :
       std::initializer_list<const Scorer*>{&hand(), &zero, &random, &learned}) {
    const SearchResult r =
        search_footsteps(w.model, w.start, {2.0, 0.0}, 0.1, *scorer, 3, one_pass(3000));
    ASSERT_EQ(r.status, SearchStatus::kSuccess) << scorer->name() << ": " << r.message;
    expect_stable_chain(r);
  }
}

TEST(FootstepSearch, NoStepMovesTheComMuchFartherThanAFootCanMove) {
  // What the header says of the heuristic's COM part: steps move the COM up
  // to 1.3 times the longest foot move (the incentre crosses the diagonal).
  const double longest_m =
      action_grid_preset("nav144", RobotModel{}.grid_cell_m).offset_B(143).norm();
  for (const auto& height : {stones, gap_band}) {
    const World w = terrain(3.0, height);
    const SearchResult r =
        search_footsteps(w.model, w.start, {2.5, 0.0}, 0.1, hand(), 1, one_pass());
    Eigen::Vector2d com = w.start.stance.body.p_WB.head<2>();
    for (const Transition& t : r.transitions) {
      EXPECT_LE((t.next.stance.body.p_WB.head<2>() - com).norm(), 1.3 * longest_m);
      com = t.next.stance.body.p_WB.head<2>();
    }
  }
}

TEST(FootstepSearch, RecedingWalksFortyMetresOfFlatGroundLikeTheGreedyLoop) {
  const World w = flat(40.0);
  const Eigen::Vector2d goal(40.0, 0.0);
  const SearchResult r = search_receding(w.model, w.start, goal, 0.1, hand(), 1);
  ASSERT_EQ(r.status, SearchStatus::kSuccess) << r.message;
  EXPECT_LE(r.distance_to_goal_m, 0.1);
  expect_stable_chain(r);
  EXPECT_GT(r.windows, 10);
  EXPECT_GT(r.seconds, 0.0);  // its speed is BM_SearchReceding40mFlat's to measure
  const GreedyEnd g = greedy(w, hand(), goal, 0.1, 5000);
  ASSERT_TRUE(g.reached);
  EXPECT_NEAR(static_cast<double>(r.transitions.size()), g.steps, 0.1 * g.steps);
}

TEST(FootstepSearch, RecedingCrossesTheSteppingStones) {
  const World w = terrain(3.0, stones);
  const SearchResult r = search_receding(w.model, w.start, {2.5, 0.0}, 0.1, hand(), 1);
  ASSERT_EQ(r.status, SearchStatus::kSuccess) << r.message;
  expect_stable_chain(r);
}

TEST(FootstepSearch, AWindowWithoutProgressIsSearchedAgainWithALargerBudget) {
  // One expansion per window finds no step (only the start is expanded); the
  // retry at twice the budget does, so the walk goes on window by window.
  const World w = flat(1.5);
  RecedingOptions o;
  o.window.max_expansions = 1;
  const SearchResult r = search_receding(w.model, w.start, {1.0, 0.0}, 0.1, hand(), 1, o);
  ASSERT_EQ(r.status, SearchStatus::kSuccess) << r.message;
  expect_stable_chain(r);
  EXPECT_GT(r.retries, 0);
  EXPECT_GE(r.windows, r.retries + 1);
  // Without retries the first window ends the walk, saying why.
  o.max_retries = 0;
  const SearchResult none = search_receding(w.model, w.start, {1.0, 0.0}, 0.1, hand(), 1, o);
  EXPECT_EQ(none.status, SearchStatus::kBudgetExhausted);
  EXPECT_TRUE(none.transitions.empty());
  EXPECT_NE(none.message.find("window 1 made no progress"), std::string::npos) << none.message;
}

TEST(FootstepSearch, AStartAtTheGoalNeedsNoStep) {
  const World w = flat(1.0);
  const Eigen::Vector2d com = w.start.stance.body.p_WB.head<2>();
  const SearchResult r = search_footsteps(w.model, w.start, com, 0.1, hand(), 1);
  EXPECT_EQ(r.status, SearchStatus::kSuccess);
  EXPECT_TRUE(r.transitions.empty());
  EXPECT_EQ(r.cost, 0.0);
}

}  // namespace
}  // namespace footfall::planners
