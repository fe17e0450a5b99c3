// The one translation unit that includes OMPL.
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/config.h>
#include <ompl/datastructures/NearestNeighborsLinear.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>

#include <array>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>

#include "footfall/error.hpp"
#include "footfall/model/rng.hpp"
#include "footfall/model/stance.hpp"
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

// ---- SE(2) over the body feasibility map ---------------------------------

using Se2 = ob::SE2StateSpace::StateType;
constexpr double kPi = 3.14159265358979323846;
constexpr double kArcStepRad = 0.15;  ///< turn between the path's points on arcs

/// SE(2) for a body that walks forward along its heading and turns on
/// circles of radius rho (no reversing): the shortest way between two poses
/// is one of the six Dubins words (three arcs or straight runs). Written here
/// rather than taken from OMPL's DubinsStateSpace, whose consistency
/// assertions (enabled in Debian's build) abort the process on
/// nearly-tangent circles far apart; each word is instead checked by
/// following it, and one that misses its end pose is dropped.
class ForwardSpace final : public ob::SE2StateSpace {
 public:
  enum Piece : std::uint8_t { kLeft, kStraight, kRight };
  /// Three pieces and their lengths, in radians of turn (arcs) or radii (runs).
  struct Word {
    std::array<Piece, 3> pieces{kStraight, kStraight, kStraight};
    std::array<double, 3> length{0.0, 0.0, 0.0};
    double total() const { return length[0] + length[1] + length[2]; }
    double turn() const {
      double t = 0.0;
      for (int k = 0; k < 3; ++k)
        if (pieces[k] != kStraight) t += length[k];
      return t;
    }
  };

  explicit ForwardSpace(double rho) : rho_(rho) { setName("footfall_forward_se2"); }
  bool isMetricSpace() const override { return false; }
  bool hasSymmetricDistance() const override { return false; }
  bool hasSymmetricInterpolate() const override { return false; }
  void sanityChecks() const override {
    const double zero = std::numeric_limits<double>::epsilon();
    const double eps = std::numeric_limits<float>::epsilon();
    const int flags = ~(
        ob::StateSpace::STATESPACE_INTERPOLATION | ob::StateSpace::STATESPACE_TRIANGLE_INEQUALITY |
        ob::StateSpace::STATESPACE_DISTANCE_BOUND | ob::StateSpace::STATESPACE_DISTANCE_SYMMETRIC);
    ob::StateSpace::sanityChecks(zero, eps, static_cast<unsigned int>(flags));
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return rho_ * word(a, b).total();
  }
  void interpolate(const ob::State* a, const ob::State* b, double t,
                   ob::State* out) const override {
    follow(a, word(a, b), t, out);
  }
  double rho() const { return rho_; }

  /// The shortest word from a to b.
  Word word(const ob::State* a, const ob::State* b) const {
    const auto* p = a->as<Se2>();
    const auto* q = b->as<Se2>();
    const double dx = q->getX() - p->getX(), dy = q->getY() - p->getY();
    // In the frame of the chord a → b, in radii.
    const double d = std::hypot(dx, dy) / rho_;
    const double th = d > 0.0 ? std::atan2(dy, dx) : 0.0;
    const double al = angle(p->getYaw() - th), be = angle(q->getYaw() - th);
    Word best;
    best.length = {0.0, std::numeric_limits<double>::infinity(), 0.0};
    if (d < 1e-12 && std::abs(wrap_angle(al - be)) < 1e-12) {
      best.length = {0.0, 0.0, 0.0};
      return best;
    }
    const double sa = std::sin(al), ca = std::cos(al), sb = std::sin(be), cb = std::cos(be);
    const auto consider = [&](Word w) {
      if (!(w.total() < best.total())) return;
      // Follow it in the chord frame: it must end at (d, 0) heading be.
      double x = 0.0, y = 0.0, h = al;
      for (int k = 0; k < 3; ++k) step(w.pieces[k], w.length[k], x, y, h);
      if (std::hypot(x - d, y) < 1e-7 * (1.0 + d) && std::abs(wrap_angle(h - be)) < 1e-7) best = w;
    };
    // Arc, straight run, arc: the run is the tangent between the two circles.
    const auto csc = [&](Piece first, Piece last) {
      const double s1 = first == kLeft ? 1.0 : -1.0, s2 = last == kLeft ? 1.0 : -1.0;
      // Circle centres (chord frame, radii) of the start and end turns.
      const double c1x = -s1 * sa, c1y = s1 * ca;
      const double c2x = d - s2 * sb, c2y = s2 * cb;
      const double ux = c2x - c1x, uy = c2y - c1y;
      const double dist = std::hypot(ux, uy);
      const double phi = std::atan2(uy, ux);
      double run = 0.0, heading = 0.0;
      if (s1 == s2) {  // outer tangent, parallel to the centre line
        run = dist;
        heading = phi;
      } else {  // inner tangent, crossing it
        if (dist < 2.0) return;
        run = std::sqrt(dist * dist - 4.0);
        heading = phi + s1 * std::atan2(2.0, run);
      }
      Word w;
      w.pieces = {first, kStraight, last};
      w.length = {angle(s1 * (heading - al)), run, angle(s2 * (be - heading))};
      consider(w);
    };
    csc(kLeft, kLeft);
    csc(kRight, kRight);
    csc(kLeft, kRight);
    csc(kRight, kLeft);
    // Three arcs, the middle one the other way, on a circle touching both.
    const auto ccc = [&](Piece outer) {
      const double s = outer == kLeft ? 1.0 : -1.0;
      const double c1x = -s * sa, c1y = s * ca;
      const double c2x = d - s * sb, c2y = s * cb;
      const double ux = c2x - c1x, uy = c2y - c1y;
      const double dist = std::hypot(ux, uy);
      if (dist > 4.0 || dist < 1e-12) return;
      const double phi = std::atan2(uy, ux);
      for (double side : {1.0, -1.0}) {
        // Middle circle centre at distance 2 from both centres.
        const double off = side * std::acos(std::clamp(dist / 4.0, -1.0, 1.0));
        const double mx = c1x + 2.0 * std::cos(phi + off), my = c1y + 2.0 * std::sin(phi + off);
        // Headings at the two touching points (perpendicular to the radius).
        const double h1 = std::atan2(my - c1y, mx - c1x) + s * 0.5 * kPi;
        const double h2 = std::atan2(c2y - my, c2x - mx) - s * 0.5 * kPi;
        Word w;
        w.pieces = {outer, outer == kLeft ? kRight : kLeft, outer};
        w.length = {angle(s * (h1 - al)), angle(-s * (h2 - h1)), angle(s * (be - h2))};
        consider(w);
      }
    };
    ccc(kLeft);
    ccc(kRight);
    return best;
  }

  /// The pose a fraction t of the way along `w` from a.
  void follow(const ob::State* a, const Word& w, double t, ob::State* out) const {
    const auto* p = a->as<Se2>();
    double left = std::clamp(t, 0.0, 1.0) * w.total();
    double x = 0.0, y = 0.0, h = p->getYaw();
    for (int k = 0; k < 3 && left > 0.0; ++k) {
      const double v = std::min(left, w.length[k]);
      step(w.pieces[k], v, x, y, h);
      left -= v;
    }
    auto* q = out->as<Se2>();
    q->setXY(p->getX() + rho_ * x, p->getY() + rho_ * y);
    q->setYaw(wrap_angle(h));
  }

 private:
  /// [0, 2π).
  static double angle(double a) {
    const double r = std::fmod(a, 2.0 * kPi);
    return r < 0.0 ? r + 2.0 * kPi : r;
  }
  /// Moves (x, y, h) along one piece of length v (unit radius).
  static void step(Piece piece, double v, double& x, double& y, double& h) {
    switch (piece) {
      case kLeft:
        x += std::sin(h + v) - std::sin(h);
        y += std::cos(h) - std::cos(h + v);
        h += v;
        break;
      case kRight:
        x += std::sin(h) - std::sin(h - v);
        y += std::cos(h - v) - std::cos(h);
        h -= v;
        break;
      case kStraight:
        x += v * std::cos(h);
        y += v * std::sin(h);
        break;
    }
  }

  double rho_;
};

/// Uniform SE(2) sampling from footfall's seeded generator (see SeededSampler).
class SeededSe2Sampler final : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::StateSampler(space), bounds_(space->as<ob::SE2StateSpace>()->getBounds()), rng_(seed) {}
  void sampleUniform(ob::State* state) override {
    auto* q = state->as<Se2>();
    q->setXY(bounds_.low[0] + rng_.uniform01() * (bounds_.high[0] - bounds_.low[0]),
             bounds_.low[1] + rng_.uniform01() * (bounds_.high[1] - bounds_.low[1]));
    q->setYaw(kPi * (2.0 * rng_.uniform01() - 1.0));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    auto* q = state->as<Se2>();
    const auto* n = near->as<Se2>();
    const double x = n->getX() + (2.0 * rng_.uniform01() - 1.0) * distance;
    const double y = n->getY() + (2.0 * rng_.uniform01() - 1.0) * distance;
    q->setXY(std::clamp(x, bounds_.low[0], bounds_.high[0]),
             std::clamp(y, bounds_.low[1], bounds_.high[1]));
    q->setYaw(wrap_angle(n->getYaw() + (2.0 * rng_.uniform01() - 1.0) * distance));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, 2.0 * std_dev);  // not used by RRT-Connect
  }

 private:
  ob::RealVectorBounds bounds_;
  Rng rng_;
};

/// The objective's integrand at a pose: 1 (path length) plus the weighted
/// excess of the feasibility cost over its floor of 1; +∞ where not standable.
double pose_cost(const BodyFeasibilityMap& map, double weight, double x, double y, double yaw) {
  const double c = map.cost(x, y, yaw);
  return std::isfinite(c) ? 1.0 + weight * (c - 1.0) : c;
}

/// Length plus weight × ∫(feasibility cost − 1) ds.
class FeasibilityObjective final : public ob::StateCostIntegralObjective {
 public:
  FeasibilityObjective(const ob::SpaceInformationPtr& si, const BodyFeasibilityMap& map,
                       double weight, double step)
      : ob::StateCostIntegralObjective(si, true), map_(map), weight_(weight), step_(step) {
    setCostToGoHeuristic(&ob::goalRegionCostToGo);
  }
  ob::Cost stateCost(const ob::State* s) const override {
    const auto* q = s->as<Se2>();
    return ob::Cost(pose_cost(map_, weight_, q->getX(), q->getY(), q->getYaw()));
  }
  /// Along the chord at its heading, as the motion is walked
  /// (HeadingMotionValidator), by trapezoids every `step`.
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    const auto* p = a->as<Se2>();
    const auto* q = b->as<Se2>();
    const double dx = q->getX() - p->getX(), dy = q->getY() - p->getY();
    const double length = std::hypot(dx, dy);
    if (!(length > 1e-9)) return ob::Cost(0.0);
    const double yaw = std::atan2(dy, dx);
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
    double sum = 0.0;
    double prev = pose_cost(map_, weight_, p->getX(), p->getY(), yaw);
    for (int k = 1; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      const double c = pose_cost(map_, weight_, p->getX() + t * dx, p->getY() + t * dy, yaw);
      sum += 0.5 * (prev + c) * length / n;
      prev = c;
    }
    return ob::Cost(sum);
  }
  /// Admissible: the integrand is at least 1 and a turn on the spot costs
  /// nothing, so the planar distance (not SE(2)'s, which counts the turn).
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override {
    const auto* p = a->as<Se2>();
    const auto* q = b->as<Se2>();
    return ob::Cost(std::hypot(q->getX() - p->getX(), q->getY() - p->getY()));
  }

 private:
  const BodyFeasibilityMap& map_;
  double weight_, step_;
};

/// The goal: its position at any of the listed yaws (the roots RRT-Connect's
/// goal tree grows from); distance to it is in the plane, so an optimizing
/// planner's goal region is a disc around the position, whatever the yaw.
class PlanarGoal final : public ob::GoalStates {
 public:
  PlanarGoal(const ob::SpaceInformationPtr& si, const Eigen::Vector2d& goal)
      : ob::GoalStates(si), goal_(goal) {}
  double distanceGoal(const ob::State* s) const override {
    const auto* q = s->as<Se2>();
    return std::hypot(q->getX() - goal_.x(), q->getY() - goal_.y());
  }

 private:
  Eigen::Vector2d goal_;
};

/// One Dubins motion judged on the map: standable at every sample (spacing
/// `step`) and its objective by trapezoids.
struct Motion {
  bool valid{true};
  double cost{0.0};
};

Motion judge_motion(const ForwardSpace& space, const BodyFeasibilityMap& map, double weight,
                    const ob::State* a, const ob::State* b, ob::State* tmp, double step) {
  Motion m;
  const ForwardSpace::Word word = space.word(a, b);
  const double length = space.rho() * word.total();
  const int n = std::max(1, static_cast<int>(std::ceil(length / step)));
  const auto* qa = a->as<Se2>();
  double prev = pose_cost(map, weight, qa->getX(), qa->getY(), qa->getYaw());
  for (int k = 1; k <= n; ++k) {
    space.follow(a, word, static_cast<double>(k) / n, tmp);
    const auto* q = tmp->as<Se2>();
    const double c = pose_cost(map, weight, q->getX(), q->getY(), q->getYaw());
    if (!std::isfinite(c) || !std::isfinite(prev)) m.valid = false;
    m.cost += 0.5 * (prev + c) * length / n;
    prev = c;
  }
  return m;
}

/// A motion is walked along its chord, heading along it (how the footstep
/// level follows the path): standable at that heading every `step`; a turn
/// on the spot, at its end yaw.
class HeadingMotionValidator final : public ob::MotionValidator {
 public:
  HeadingMotionValidator(const ob::SpaceInformationPtr& si, const BodyFeasibilityMap& map,
                         double step)
      : ob::MotionValidator(si), map_(map), step_(step) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(a, b, unused);
  }
  bool checkMotion(const ob::State* a, const ob::State* b,
                   std::pair<ob::State*, double>& last_valid) const override {
    const auto* p = a->as<Se2>();
    const auto* q = b->as<Se2>();
    const double dx = q->getX() - p->getX(), dy = q->getY() - p->getY();
    const double length = std::hypot(dx, dy);
    const double yaw = length > 1e-9 ? std::atan2(dy, dx) : q->getYaw();
    const int n = std::max(1, static_cast<int>(std::ceil(length / step_)));
    for (int k = 0; k <= n; ++k) {
      const double t = static_cast<double>(k) / n;
      if (!map_.standable(p->getX() + t * dx, p->getY() + t * dy, yaw)) {
        last_valid.second = k == 0 ? 0.0 : static_cast<double>(k - 1) / n;
        if (last_valid.first != nullptr)
          si_->getStateSpace()->interpolate(a, b, last_valid.second, last_valid.first);
        ++invalid_;
        return false;
      }
    }
    ++valid_;
    return map_.standable(q->getX(), q->getY(), q->getYaw());
  }

 private:
  const BodyFeasibilityMap& map_;
  double step_;
};

/// The goal yaws for an arc of radius `rho` from `start` then a straight run
/// to `goal` (one per turning side, where the goal is outside that circle).
std::vector<double> arc_then_straight_yaws(const Eigen::Vector3d& start,
                                           const Eigen::Vector2d& goal, double rho) {
  std::vector<double> yaws;
  const Eigen::Vector2d left(-std::sin(start.z()), std::cos(start.z()));
  for (double side : {1.0, -1.0}) {
    const Eigen::Vector2d d = goal - (start.head<2>() + side * rho * left);
    const double dist = d.norm();
    if (dist <= rho) continue;
    const double run = std::sqrt(dist * dist - rho * rho);
    // The tangent point sits at angle φ on the circle, the heading there is φ ± π/2.
    const double phi = std::atan2(d.y(), d.x()) - side * std::atan2(run, rho);
    yaws.push_back(wrap_angle(phi + side * 0.5 * kPi));
  }
  return yaws;
}

/// The positions and headings along Dubins motions through `vertices`: a
/// point every `arc_step_rad` of turn on arcs, the ends of straight runs.
void sample_path(const ForwardSpace& space, const std::vector<ob::State*>& vertices,
                 double arc_step_rad, ob::State* tmp, BodyPath& out) {
  const auto pose_of = [](const ob::State* s) {
    const auto* q = s->as<Se2>();
    return Eigen::Vector3d(q->getX(), q->getY(), q->getYaw());
  };
  std::vector<Eigen::Vector3d> poses{pose_of(vertices.front())};
  for (std::size_t v = 0; v + 1 < vertices.size(); ++v) {
    const ForwardSpace::Word word = space.word(vertices[v], vertices[v + 1]);
    const double total = word.total();
    if (!(total > 0.0)) continue;
    double done = 0.0;
    for (int k = 0; k < 3; ++k) {
      const double len = word.length[k];
      const int n = word.pieces[k] == ForwardSpace::kStraight
                        ? 1
                        : static_cast<int>(std::ceil(len / arc_step_rad));
      for (int m = 1; m <= n; ++m) {
        space.follow(vertices[v], word, (done + len * m / n) / total, tmp);
        poses.push_back(pose_of(tmp));
      }
      done += len;
    }
  }
  // Drop repeated positions and the inner points of straight runs.
  std::vector<Eigen::Vector3d> kept{poses.front()};
  for (std::size_t k = 1; k < poses.size(); ++k) {
    if ((poses[k].head<2>() - kept.back().head<2>()).norm() < 1e-9) continue;
    if (kept.size() >= 2) {
      const Eigen::Vector2d in = poses[k].head<2>() - kept.back().head<2>();
      const Eigen::Vector2d back = kept.back().head<2>() - kept[kept.size() - 2].head<2>();
      const double cross = back.x() * in.y() - back.y() * in.x();
      if (std::abs(cross) < 1e-9 * back.norm() * in.norm() && back.dot(in) > 0.0) kept.pop_back();
    }
    kept.push_back(poses[k]);
  }
  out.poses = std::move(kept);
  out.points.clear();
  for (const Eigen::Vector3d& p : out.poses) out.points.push_back(p.head<2>());
}

/// Runs the options' planner on `pdef` within their iteration and time
/// budgets (the time counted from `t0`; an optimizing planner gets
/// optimize_time_s of it). Empty on an exact solution, else why not, naming
/// `what` was sought; `iterations` is set either way.
std::optional<std::string> solve_within_budget(const BodyPathOptions& options,
                                               const ob::SpaceInformationPtr& si,
                                               const ob::ProblemDefinitionPtr& pdef, double range,
                                               std::chrono::steady_clock::time_point t0,
                                               int& iterations_out, std::string_view what) {
  const bool optimizing = options.planner != BodyPathPlanner::kRrtConnect;
  const ob::PlannerPtr planner = make_planner(options.planner, si, range);
  planner->setProblemDefinition(pdef);
  planner->setup();
  // PRM* checks the condition from its roadmap thread too: atomics.
  std::atomic<int> iterations{0};
  std::atomic<bool> timed_out{false};
  const double budget_s =
      optimizing ? std::min(options.optimize_time_s, options.max_time_s) : options.max_time_s;
  const ob::PlannerTerminationCondition ptc([&] {
    const int n = ++iterations;
    if (n > options.max_iterations) return true;
    // RRT-Connect's checks are cheap and many: the clock is read every 64th.
    if (!optimizing && (n & 63) != 0) return false;
    if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > budget_s) {
      timed_out = true;
      return true;
    }
    return false;
  });
  const ob::PlannerStatus status = planner->solve(ptc);
  iterations_out = iterations.load();
  if (status == ob::PlannerStatus::EXACT_SOLUTION) return std::nullopt;
  const std::string sought = "OMPL found no " + std::string(what);
  return timed_out ? sought + " within the time budget"
                   : sought + " within " + std::to_string(options.max_iterations) + " iterations";
}

}  // namespace

void BodyPathOptions::validate() const {
  FOOTFALL_CHECK(max_iterations > 0, max_iterations);
  FOOTFALL_CHECK(max_time_s > 0.0, max_time_s);
  FOOTFALL_CHECK(optimize_time_s >= 0.0, optimize_time_s);
  FOOTFALL_CHECK(static_cast<std::size_t>(planner) < kPlanners.names.size(),
                 static_cast<int>(planner));
  FOOTFALL_CHECK(cost_weight >= 0.0 && std::isfinite(cost_weight), cost_weight);
  FOOTFALL_CHECK(turning_radius_m >= 0.0 && turning_radius_m < 100.0, turning_radius_m);
}

BodyPathPrior::BodyPathPrior(BodyPathOptions options) : options_(options) { options_.validate(); }

BodyPath BodyPathPrior::plan(const BodyFeasibilityMap& map, const Eigen::Vector3d& start_W,
                             const Eigen::Vector2d& goal_W, std::uint64_t seed) const {
  FOOTFALL_CHECK(options_.turning_radius_m > 0.0, options_.turning_radius_m);
  quiet_ompl();
  const auto t0 = std::chrono::steady_clock::now();
  BodyPath out;
  const auto done = [&](bool found, std::string message) {
    out.found = found;
    out.message = std::move(message);
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  };
  if (!map.standable(start_W.x(), start_W.y(), start_W.z()))
    return done(false, "the start pose is not standable at its heading");
  std::vector<double> goal_yaws;
  for (int b = 0; b < map.yaw_bins(); ++b)
    if (map.standable(goal_W.x(), goal_W.y(), map.yaw_of_bin(b)))
      goal_yaws.push_back(map.yaw_of_bin(b));
  if (goal_yaws.empty()) return done(false, "the goal is not standable at any yaw");

  const GridGeometry& g = map.geometry();
  const double step = 0.5 * g.cell_m;  // validity and cost samples along a motion
  const double w = options_.cost_weight;
  const double radius = options_.turning_radius_m;
  const auto set = [](ob::State* s, double x, double y, double yaw) {
    s->as<Se2>()->setXY(x, y);
    s->as<Se2>()->setYaw(yaw);
  };

  // 1. One Dubins motion to the goal, at the largest radius of radius, ½ and
  // ¼ of it that has one: an arc then a straight run (the shortest way to
  // the position), else the goal at each standable yaw. More than ¾ of a
  // turn is a loop, refused: the path would pass near itself and the nearest
  // point on it would jump.
  for (const double rho : {radius, 0.5 * radius, 0.25 * radius}) {
    const ForwardSpace space(rho);
    ob::State* a = space.allocState();
    ob::State* b = space.allocState();
    ob::State* tmp = space.allocState();
    set(a, start_W.x(), start_W.y(), wrap_angle(start_W.z()));
    std::vector<double> direct;  // an arc then a straight run: the shortest to the position
    for (double yaw : arc_then_straight_yaws(start_W, goal_W, rho))
      if (map.standable(goal_W.x(), goal_W.y(), yaw)) direct.push_back(yaw);
    double best_cost = std::numeric_limits<double>::infinity();
    double best_yaw = 0.0;
    for (const std::vector<double>* yaws : {&direct, &goal_yaws}) {
      for (double yaw : *yaws) {
        set(b, goal_W.x(), goal_W.y(), yaw);
        if (space.distance(a, b) >= best_cost || space.word(a, b).turn() > 1.5 * kPi) continue;
        const Motion m = judge_motion(space, map, w, a, b, tmp, step);
        if (m.valid && m.cost < best_cost) {
          best_cost = m.cost;
          best_yaw = yaw;
        }
      }
      if (std::isfinite(best_cost)) break;  // the standable yaws only where that fails
    }
    if (std::isfinite(best_cost)) {
      set(b, goal_W.x(), goal_W.y(), best_yaw);
      sample_path(space, {a, b}, kArcStepRad, tmp, out);
      out.cost = best_cost;
    }
    space.freeState(a);
    space.freeState(b);
    space.freeState(tmp);
    if (std::isfinite(best_cost)) {
      out.points.front() = start_W.head<2>();
      out.points.back() = goal_W;
      std::ostringstream msg;
      msg << "one turn, radius " << rho << " m";
      return done(true, msg.str());
    }
  }

  // PRM* in this space trips an assertion of OMPL's SO2 distance (a state
  // outside its bounds, not yet traced), which aborts the process: refused
  // here, the caller's R² fallback runs it instead.
  if (options_.planner == BodyPathPlanner::kPrmStar)
    return done(false, "PRM* does not plan in SE(2); no single turn reaches the goal");

  // 2. OMPL in SE(2), the yaw interpolated between poses: the body may turn
  // while it walks (and on the spot) where no single arc gets through. (In
  // the forward space above RRT-Connect's two trees rarely meet: a forward
  // motion between two trees' poses is most often a loop.)
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, g.origin_W.x());
  bounds.setLow(1, g.origin_W.y());
  bounds.setHigh(0, g.max_W().x());
  bounds.setHigh(1, g.max_W().y());
  space->setBounds(bounds);
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSe2Sampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&map](const ob::State* s) {
    const auto* q = s->as<Se2>();
    return map.standable(q->getX(), q->getY(), q->getYaw());
  });
  si->setStateValidityCheckingResolution(step / space->getMaximumExtent());
  si->setMotionValidator(std::make_shared<HeadingMotionValidator>(si, map, step));
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<> s(space);
  set(s.get(), start_W.x(), start_W.y(), wrap_angle(start_W.z()));
  pdef->addStartState(s);
  auto goal = std::make_shared<PlanarGoal>(si, goal_W);
  for (double yaw : goal_yaws) {
    ob::ScopedState<> e(space);
    set(e.get(), goal_W.x(), goal_W.y(), yaw);
    goal->addState(e);
  }
  const bool optimizing = options_.planner != BodyPathPlanner::kRrtConnect;
  // A tree grown toward samples alone (RRT* without goal bias) reaches a goal
  // region, not a pose: a disc of one cell; the goal itself is appended below.
  if (optimizing) goal->setThreshold(g.cell_m);
  pdef->setGoal(goal);
  auto objective = std::make_shared<FeasibilityObjective>(si, map, w, step);
  pdef->setOptimizationObjective(objective);
  const double extent = std::max(g.max_W().x() - g.origin_W.x(), g.max_W().y() - g.origin_W.y());
  if (std::optional<std::string> why =
          solve_within_budget(options_, si, pdef, std::max(4.0 * g.cell_m, 0.05 * extent), t0,
                              out.iterations, "SE(2) body path"))
    return done(false, std::move(*why));
  // Deterministic shortcutting (OMPL's PathSimplifier draws from its own
  // RNG): from each kept vertex, the farthest later vertex one valid motion
  // reaches at no higher objective than the path between them.
  const std::vector<ob::State*>& states =
      pdef->getSolutionPath()->as<og::PathGeometric>()->getStates();
  std::vector<double> prefix{0.0};
  for (std::size_t k = 0; k + 1 < states.size(); ++k)
    prefix.push_back(prefix.back() + objective->motionCost(states[k], states[k + 1]).value());
  std::vector<const ob::State*> kept{states.front()};
  out.cost = 0.0;
  for (std::size_t i = 0; i + 1 < states.size();) {
    std::size_t j = states.size() - 1;
    double cost = prefix[j] - prefix[i];
    for (; j > i + 1; --j) {
      if (!si->checkMotion(states[i], states[j])) continue;
      const double c = objective->motionCost(states[i], states[j]).value();
      if (c <= prefix[j] - prefix[i]) {
        cost = c;
        break;
      }
    }
    if (j == i + 1) cost = prefix[j] - prefix[i];
    out.cost += cost;
    kept.push_back(states[j]);
    i = j;
  }
  out.poses.clear();
  out.points.clear();
  for (const ob::State* st : kept) {
    const auto* q = st->as<Se2>();
    const Eigen::Vector3d pose(q->getX(), q->getY(), q->getYaw());
    // A turn on the spot is one point of the path: the reference path is planar.
    if (!out.points.empty() && (out.points.back() - pose.head<2>()).norm() < 1e-9) {
      out.poses.back() = pose;
      continue;
    }
    out.poses.push_back(pose);
    out.points.push_back(pose.head<2>());
  }
  out.points.front() = start_W.head<2>();
  if ((out.points.back() - goal_W).norm() < 1e-9) {
    out.points.back() = goal_W;
  } else if (out.points.size() >= 2 && (out.points.back() - goal_W).norm() < g.cell_m) {
    out.points.back() = goal_W;
  } else {
    out.points.push_back(goal_W);
    out.poses.emplace_back(goal_W.x(), goal_W.y(), out.poses.back().z());
  }
  return done(true, std::string(kPlannerLabels[static_cast<std::size_t>(options_.planner)]) +
                        " in SE(2), " + std::to_string(out.iterations) + " iterations");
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
  if (std::optional<std::string> why =
          solve_within_budget(options_, si, pdef, std::max(4.0 * g.cell_m, 0.05 * extent), t0,
                              out.iterations, "body path"))
    return done(false, std::move(*why));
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
