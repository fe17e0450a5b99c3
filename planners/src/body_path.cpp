// The one translation unit that includes OMPL.
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/config.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <mutex>
#include <sstream>

#include "footfall/error.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/name_table.hpp"
#include "footfall/planners/body_path.hpp"
#include "footfall/planners/ompl_info.hpp"

namespace footfall::planners {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

constexpr NameTable<BodyPathPlanner, 4> kPlanners{
    "body path planner", {"rrt_connect", "rrt_star", "bit_star", "prm_star"}};
constexpr std::array<std::string_view, 4> kPlannerLabels{"RRT-Connect", "RRT*", "BIT*", "PRM*"};

/// The planner, set up on `si` with footfall's choices: linear nearest
/// neighbours (no randomised structure) and, for RRT*, no goal bias (its
/// draw comes from OMPL's own RNG, not the seeded sampler).
ob::PlannerPtr make_planner(BodyPathPlanner which, const ob::SpaceInformationPtr& si,
                            double range) {
  switch (which) {
    case BodyPathPlanner::kRrtConnect: {
      auto p = std::make_shared<og::RRTConnect>(si);
      p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
      p->setRange(range);
      return p;
    }
    case BodyPathPlanner::kRrtStar: {
      auto p = std::make_shared<og::RRTstar>(si);
      p->setNearestNeighbors<ompl::NearestNeighborsLinear>();
      p->setRange(range);
      p->setGoalBias(0.0);
      return p;
    }
    case BodyPathPlanner::kBitStar:
      return std::make_shared<og::BITstar>(si);
    case BodyPathPlanner::kPrmStar:
      return std::make_shared<og::PRMstar>(si);
  }
  throw Error("unknown body path planner");
}

/// Uniform sampling from footfall's own seeded generator: OMPL's RNGs draw
/// their seeds from one process-wide sequence, so a plan would depend on how
/// many RNGs other threads made before it.
class SeededSampler final : public ob::StateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::StateSampler(space),
        bounds_(space->as<ob::RealVectorStateSpace>()->getBounds()),
        rng_(seed) {}
  void sampleUniform(ob::State* state) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int k = 0; k < 2; ++k)
      v[k] = bounds_.low[k] + rng_.uniform01() * (bounds_.high[k] - bounds_.low[k]);
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* v = state->as<ob::RealVectorStateSpace::StateType>()->values;
    const auto* n = near->as<ob::RealVectorStateSpace::StateType>()->values;
    for (int k = 0; k < 2; ++k)
      v[k] = std::clamp(n[k] + (2.0 * rng_.uniform01() - 1.0) * distance, bounds_.low[k],
                        bounds_.high[k]);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, 2.0 * std_dev);  // not used by RRT-Connect
  }

 private:
  ob::RealVectorBounds bounds_;
  Rng rng_;
};

/// OMPL's console output is off unless FOOTFALL_VERBOSE is set.
void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] {
    if (std::getenv("FOOTFALL_VERBOSE") == nullptr) ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  });
}

/// True when the straight segment a–b stays on traversable cells.
bool segment_free(const TraversabilityGrid& grid, const Eigen::Vector2d& a,
                  const Eigen::Vector2d& b) {
  const double step = 0.25 * grid.geometry().cell_m;
  const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / step)));
  for (int k = 0; k <= n; ++k)
    if (!grid.traversable(a + (b - a) * (static_cast<double>(k) / n))) return false;
  return true;
}

/// Deterministic shortcutting: from each kept vertex jump to the farthest
/// vertex it sees in a straight line.
std::vector<Eigen::Vector2d> shortcut(const TraversabilityGrid& grid,
                                      const std::vector<Eigen::Vector2d>& pts) {
  std::vector<Eigen::Vector2d> out{pts.front()};
  std::size_t i = 0;
  while (i + 1 < pts.size()) {
    std::size_t j = pts.size() - 1;
    while (j > i + 1 && !segment_free(grid, pts[i], pts[j])) --j;
    out.push_back(pts[j]);
    i = j;
  }
  return out;
}

}  // namespace

BodyPathPrior::BodyPathPrior(BodyPathOptions options) : options_(options) {
  FOOTFALL_CHECK(options_.max_iterations > 0 && options_.max_time_s > 0.0 &&
                     options_.optimize_time_s >= 0.0 &&
                     static_cast<std::size_t>(options_.planner) < kPlanners.names.size(),
                 options_.max_iterations, options_.max_time_s, options_.optimize_time_s);
}

BodyPath BodyPathPrior::plan(const TraversabilityGrid& grid, const Eigen::Vector2d& start,
                             const Eigen::Vector2d& goal, std::uint64_t seed) const {
  quiet_ompl();
  const auto t0 = std::chrono::steady_clock::now();
  BodyPath out;
  const auto done = [&](bool found, std::string message) {
    out.found = found;
    out.message = std::move(message);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  if (!grid.traversable(start)) return done(false, "the start is not traversable for the body");
  if (!grid.traversable(goal)) return done(false, "the goal is not traversable for the body");
  if (segment_free(grid, start, goal)) {
    out.points = {start, goal};
    return done(true, "straight line");
  }
  const GridGeometry& g = grid.geometry();
  auto space = std::make_shared<ob::RealVectorStateSpace>(2);
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_W.x());
  bounds.setLow(1, g.origin_W.y());
  bounds.setHigh(0, g.max_W().x());
  bounds.setHigh(1, g.max_W().y());
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&grid](const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return grid.traversable({v[0], v[1]});
  });
  const double extent = std::max(g.max_W().x() - g.origin_W.x(), g.max_W().y() - g.origin_W.y());
  si->setStateValidityCheckingResolution(0.25 * g.cell_m / extent);
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(space), e(space);
  s[0] = start.x();
  s[1] = start.y();
  e[0] = goal.x();
  e[1] = goal.y();
  const bool optimizing = options_.planner != BodyPathPlanner::kRrtConnect;
  // A tree grown toward samples alone (RRT* without goal bias, whose draw
  // would come from OMPL's RNG) reaches a goal region, not a point: one
  // traversability cell; the goal itself is appended below.
  if (optimizing) {
    pdef->setStartAndGoalStates(s, e, g.cell_m);
    pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
  } else {
    pdef->setStartAndGoalStates(s, e);
  }
  const ob::PlannerPtr planner =
      make_planner(options_.planner, si, std::max(4.0 * g.cell_m, 0.05 * extent));
  planner->setProblemDefinition(pdef);
  planner->setup();
  // PRM* checks the condition from its roadmap thread too: atomics.
  std::atomic<int> iterations{0};
  std::atomic<bool> timed_out{false};
  const double budget_s =
      optimizing ? std::min(options_.optimize_time_s, options_.max_time_s) : options_.max_time_s;
  const ob::PlannerTerminationCondition ptc([&] {
    const int n = ++iterations;
    if (n > options_.max_iterations) return true;
    // RRT-Connect's checks are cheap and many: the clock is read every 64th.
    if (!optimizing && (n & 63) != 0) return false;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > budget_s) {
      timed_out = true;
      return true;
    }
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  out.iterations = iterations.load();
  if (status != ob::PlannerStatus::EXACT_SOLUTION)
    return done(false, timed_out ? "OMPL found no body path within the time budget"
                                 : "OMPL found no body path within " +
                                       std::to_string(options_.max_iterations) + " iterations");
  auto* path = pdef->getSolutionPath()->as<og::PathGeometric>();
  std::vector<Eigen::Vector2d> pts;
  for (const ob::State* st : path->getStates()) {
    const auto* v = st->as<ob::RealVectorStateSpace::StateType>()->values;
    pts.emplace_back(v[0], v[1]);
  }
  if (pts.back() != goal) pts.push_back(goal);
  out.points = shortcut(grid, pts);
  return done(true, std::string(kPlannerLabels[static_cast<std::size_t>(options_.planner)]) + ", " +
                        std::to_string(out.iterations) + " iterations");
}

std::string_view to_string(BodyPathPlanner planner) { return kPlanners.name(planner); }
BodyPathPlanner body_path_planner_from_string(std::string_view name) {
  return kPlanners.parse(name);
}

std::string ompl_version() {
  std::ostringstream out;
  out << "OMPL " << OMPL_MAJOR_VERSION << '.' << OMPL_MINOR_VERSION << '.' << OMPL_PATCH_VERSION;
  return out.str();
}

}  // namespace footfall::planners
