#include "footfall/planners/footstep_planner.hpp"

#include <algorithm>
#include <bitset>
#include <chrono>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>

#include "footfall/error.hpp"
#include "footfall/io/atomic_file.hpp"
#include "footfall/learning/policy.hpp"
#include "footfall/model/stance.hpp"
#include "footfall/name_table.hpp"
#include "footfall/stability/support_triangle.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<PlanStatus, 6> kStatuses{
    "plan status",
    {"success", "fell", "stuck", "no_body_path", "invalid_request", "budget_exhausted"}};
constexpr NameTable<FailureCause, 11> kCauses{
    "failure cause",
    {"none", "invalid_request", "goal_blocked", "start_blocked", "no_body_path", "unstable_start",
     "no_reachable_foothold", "margin_below_zero", "no_progress", "step_budget", "time_budget"}};

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

}  // namespace

std::string_view to_string(PlanStatus status) { return kStatuses.name(status); }
PlanStatus plan_status_from_string(std::string_view name) { return kStatuses.parse(name); }
std::string_view to_string(FailureCause cause) { return kCauses.name(cause); }
FailureCause failure_cause_from_string(std::string_view name) { return kCauses.parse(name); }

// ---- traversability ----------------------------------------------------------

TraversabilityGrid TraversabilityGrid::from_footholds(const FootholdMap& map,
                                                      const RobotModel& robot,
                                                      const TraversabilityOptions& o) {
  FOOTFALL_CHECK(o.cell_m > 0.0 && std::isfinite(o.cell_m) && o.min_valid_fraction >= 0.0 &&
                     o.min_valid_fraction <= 1.0 && o.footprint_radius_m >= 0.0,
                 o.cell_m, o.min_valid_fraction, o.footprint_radius_m);
  FOOTFALL_CHECK(!map.empty(), "empty foothold map");
  TraversabilityGrid t;
  const GridGeometry& fg = map.geometry();
  t.geometry_.origin_W = fg.origin_W;
  t.geometry_.cell_m = o.cell_m;
  t.geometry_.nx =
      std::max(1, static_cast<int>(std::floor((fg.max_W().x() - fg.origin_W.x()) / o.cell_m)));
  t.geometry_.ny =
      std::max(1, static_cast<int>(std::floor((fg.max_W().y() - fg.origin_W.y()) / o.cell_m)));
  // The disc the feet span around the body: half the hip rectangle's diagonal.
  const double radius = o.footprint_radius_m > 0.0
                            ? o.footprint_radius_m
                            : 0.5 * std::hypot(robot.body_length_m, robot.body_width_m);
  // A footprint wider than the map (an absurd robot) samples off the map:
  // clamp before the cast (found by fuzz_plan_request).
  const int r = static_cast<int>(
      std::min(std::ceil(radius / fg.cell_m), static_cast<double>(fg.nx) + fg.ny + 1.0));
  t.fraction_.assign(t.geometry_.cell_count(), 0.0F);
  t.cost_.assign(t.geometry_.cell_count(), std::numeric_limits<float>::infinity());
  for (int j = 0; j < t.geometry_.ny; ++j) {
    for (int i = 0; i < t.geometry_.nx; ++i) {
      const Eigen::Vector2d c = t.geometry_.centre_W(i, j);
      const int ci = static_cast<int>((c.x() - fg.origin_W.x()) / fg.cell_m);
      const int cj = static_cast<int>((c.y() - fg.origin_W.y()) / fg.cell_m);
      int n = 0, valid = 0;
      double slope = 0.0, rough = 0.0;
      float lo = std::numeric_limits<float>::infinity(), hi = -lo;
      // Sampled every other foothold cell: the fraction, not every cell, matters.
      const int stride = std::max(1, r / 6);
      for (int dj = -r; dj <= r; dj += stride) {
        for (int di = -r; di <= r; di += stride) {
          if ((di * di + dj * dj) * fg.cell_m * fg.cell_m > radius * radius) continue;
          ++n;
          const int a = ci + di, b = cj + dj;
          if (a < 0 || b < 0 || a >= fg.nx || b >= fg.ny) continue;
          const FootholdCell& cell = map.cell(a, b);
          if (!cell.valid()) continue;
          ++valid;
          lo = std::min(lo, cell.height_m);
          hi = std::max(hi, cell.height_m);
          slope += cell.slope_rad;
          rough += cell.roughness_m;
        }
      }
      const std::size_t k = static_cast<std::size_t>(j) * t.geometry_.nx + i;
      const double f = n > 0 ? static_cast<double>(valid) / n : 0.0;
      t.fraction_[k] = static_cast<float>(f);
      // The body may stand over a gap its feet straddle: the fraction and the
      // height spread decide, not the cell under the centre.
      const double spread_limit = o.max_height_spread_steps * robot.max_step_height_m;
      if (f >= o.min_valid_fraction && valid > 0 && hi - lo <= spread_limit)
        t.cost_[k] = static_cast<float>(1.0 + (1.0 - f) + o.slope_weight * slope / valid +
                                        o.roughness_weight * rough / valid);
    }
  }
  return t;
}

std::optional<std::size_t> TraversabilityGrid::index_of(const Eigen::Vector2d& p) const {
  const double u = (p.x() - geometry_.origin_W.x()) / geometry_.cell_m;
  const double v = (p.y() - geometry_.origin_W.y()) / geometry_.cell_m;
  if (!(u >= 0.0 && v >= 0.0 && u < geometry_.nx && v < geometry_.ny)) return std::nullopt;
  return static_cast<std::size_t>(static_cast<int>(v)) * geometry_.nx + static_cast<int>(u);
}

double TraversabilityGrid::cost(const Eigen::Vector2d& p) const {
  const auto k = index_of(p);
  return k ? cost_[*k] : std::numeric_limits<double>::infinity();
}

bool TraversabilityGrid::traversable(const Eigen::Vector2d& p) const {
  return std::isfinite(cost(p));
}

double TraversabilityGrid::valid_fraction(const Eigen::Vector2d& p) const {
  const auto k = index_of(p);
  return k ? fraction_[*k] : 0.0;
}

// ---- the planner -------------------------------------------------------------

namespace {

/// A turning arc from the start pose when the goal lies well off the start
/// heading: a crawl cannot turn on the spot easily, so the reference path
/// first curves (radius 2.5 body lengths) until it faces the goal, toward
/// the goal's side. A near goal inside that circle gets a tighter arc (half,
/// then a quarter of the radius). Not the other way round: a loop passes
/// close to itself and the nearest point of the path jumps between its
/// turns. Empty when no turn is needed, the goal is inside every circle, or
/// the arc leaves traversable ground.
std::vector<Eigen::Vector2d> turning_arc(const TraversabilityGrid& grid,
                                         const Eigen::Vector3d& start, const Eigen::Vector2d& goal,
                                         double radius) {
  const Eigen::Vector2d p0 = start.head<2>();
  const Eigen::Vector2d to_goal = goal - p0;
  const double off = wrap_angle(std::atan2(to_goal.y(), to_goal.x()) - start.z());
  constexpr double kTurnAbove = 0.7;  // rad (40°): smaller offsets are left to the walk
  if (std::abs(off) < kTurnAbove) return {};
  const Eigen::Vector2d left(-std::sin(start.z()), std::cos(start.z()));
  const double side = off > 0.0 ? 1.0 : -1.0;  // left or right
  const auto arc_of = [&](double r) -> std::vector<Eigen::Vector2d> {
    const Eigen::Vector2d centre = p0 + side * r * left;
    if ((goal - centre).norm() < 1.1 * r) return {};  // never faces it from this circle
    std::vector<Eigen::Vector2d> arc{p0};
    constexpr double kStep = 0.15;  // rad between arc points
    for (double turned = kStep; turned < 2.0 * std::acos(-1.0); turned += kStep) {
      const double heading = start.z() + side * turned;
      const Eigen::Vector2d p =
          centre + side * r * Eigen::Vector2d(std::sin(heading), -std::cos(heading));
      if (!grid.traversable(p)) return {};
      arc.push_back(p);
      const Eigen::Vector2d rest = goal - p;
      if (std::abs(wrap_angle(std::atan2(rest.y(), rest.x()) - heading)) < kStep) return arc;
    }
    return {};
  };
  for (double fraction : {1.0, 0.5, 0.25})
    if (std::vector<Eigen::Vector2d> arc = arc_of(fraction * radius); !arc.empty()) return arc;
  return {};
}

PlanResult invalid(std::string message) {
  PlanResult r;
  r.status = PlanStatus::kInvalidRequest;
  r.message = std::move(message);
  return r;
}

/// What is wrong with a request, or empty.
std::string check_request(const PlanRequest& q) {
  if (!q.map || q.map->empty()) return "no foothold map";
  if (!q.start.allFinite()) return "the start pose is not finite";
  if (!q.goal.allFinite()) return "the goal is not finite";
  if (!(q.goal_tolerance_m > 0.0) || !std::isfinite(q.goal_tolerance_m))
    return "the goal tolerance must be positive and finite";
  if (q.max_steps <= 0) return "the step budget must be positive";
  if (!(q.max_time_s > 0.0) || std::isnan(q.max_time_s)) return "the time budget must be positive";
  if (q.max_steps_without_progress < 0) return "max_steps_without_progress must be ≥ 0";
  if (q.lookahead_steps < 0 || q.lookahead_steps > kMaxLookaheadSteps)
    return "lookahead_steps must be in 0.." + std::to_string(kMaxLookaheadSteps) + ", got " +
           std::to_string(q.lookahead_steps);
  const GridGeometry& g = q.map->geometry();
  const auto on_map = [&](double x, double y) {
    return x >= g.origin_W.x() && y >= g.origin_W.y() && x < g.max_W().x() && y < g.max_W().y();
  };
  if (!on_map(q.start.x(), q.start.y())) return "the start is off the map";
  if (!on_map(q.goal.x(), q.goal.y())) return "the goal is off the map";
  try {
    q.robot.validate();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

Eigen::Vector3d normal_at(const FootholdMap& map, const Eigen::Vector3d& p) {
  const FootholdCell* c = map.at(p.x(), p.y());
  return c != nullptr ? c->normal() : Eigen::Vector3d::UnitZ();
}

/// Why every action from `s` is masked, most common first: "144 actions:
/// 90 stance_out_of_reach, 54 feet_cross_sides".
std::string mask_summary(const StepModel& model, const State& s, Transition& scratch) {
  std::array<int, kMaskReasonCount> count{};
  for (int a = 0; a < model.action_count(); ++a) {
    model.step(s, a, scratch);
    ++count[static_cast<std::size_t>(scratch.masked_by)];
  }
  std::array<int, kMaskReasonCount> order{};
  for (int k = 0; k < kMaskReasonCount; ++k) order[k] = k;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return count[a] > count[b]; });
  std::string out = std::to_string(model.action_count()) + " actions:";
  bool first = true;
  for (int k : order) {
    if (count[k] == 0) continue;
    out += (first ? " " : ", ") + std::to_string(count[k]) + " " +
           std::string(to_string(static_cast<MaskReason>(k)));
    first = false;
  }
  return out;
}

/// True when some action from `s` leads to a stable state from which the
/// same holds `depth − 1` more times (depth-first, stops at the first way on).
/// `work` holds one transition per level.
bool leaves_a_way_on(const StepModel& model, const State& s, int depth,
                     std::vector<Transition>& work) {
  if (depth <= 0) return true;
  Transition& t = work[static_cast<std::size_t>(depth - 1)];
  for (int a = 0; a < model.action_count(); ++a) {
    if (model.step(s, a, t, StepPass::kScreen) != StepOutcome::kStable) continue;
    if (leaves_a_way_on(model, t.next, depth - 1, work)) return true;
  }
  return false;
}

/// Working space of choose_leaving_a_way_on, kept across steps (no
/// allocation in the step loop).
struct DeadEndSearch {
  std::bitset<kMaxActions> excluded;
  std::vector<Transition> work;  ///< one transition per lookahead level
  Transition first;
  bool avoided{false};  ///< the last call took another action than the scorer's first
};

/// The scorer's greedy choice from `s`, unless it falls or leaves no chain of
/// `lookahead` more stable steps: then the scorer's next best that does. If
/// none does (or the time budget, `max_time_s` since `t0`, is spent), the
/// first choice stands: its failure is what gets reported. Each try may step
/// every action twice over.
Choice choose_leaving_a_way_on(const StepModel& model, const State& s, const Scorer& scorer,
                               Rng& rng, int lookahead, Clock::time_point t0, double max_time_s,
                               Transition& chosen, Transition& scratch, DeadEndSearch& d) {
  d.avoided = false;
  PolicyOptions options{};
  Choice c = choose_action(model, s, scorer, options, rng, chosen, scratch);
  const auto safe = [&](const Transition& t) {
    return t.outcome == StepOutcome::kStable && leaves_a_way_on(model, t.next, lookahead, d.work);
  };
  if (lookahead <= 0 || c.action < 0 || safe(chosen)) return c;
  const Choice first = c;
  d.first = chosen;
  d.excluded.reset();
  options.excluded = &d.excluded;
  do {
    d.excluded.set(static_cast<std::size_t>(c.action));
    c = since(t0) > max_time_s ? Choice{}
                               : choose_action(model, s, scorer, options, rng, chosen, scratch);
  } while (c.action >= 0 && !safe(chosen));
  if (c.action >= 0) {
    d.avoided = true;
    return c;
  }
  chosen = d.first;
  return first;
}

void record_state(const State& s, PlanResult& r) {
  r.com_track.push_back(s.stance.body.p_WB);
  r.margins.push_back(s.support.margin_m);
  r.support_triangles.push_back(support_triangle(s.stance.p_WF, s.stance.next_leg));
}

}  // namespace

PlanResult FootstepPlanner::plan(const PlanRequest& q) const {
  const auto t0 = Clock::now();
  if (std::string why = check_request(q); !why.empty()) return invalid(why);
  PlanResult r;
  try {
    const auto t_trav = Clock::now();
    const TraversabilityGrid grid =
        TraversabilityGrid::from_footholds(*q.map, q.robot, q.body_path.traversability);
    r.timings.traversability_s = since(t_trav);
    const BodyPathPrior prior(q.body_path);
    const Eigen::Vector2d start_xy = q.start.head<2>();
    if (!grid.traversable(q.goal)) {
      r.status = PlanStatus::kInvalidRequest;
      r.cause = FailureCause::kGoalBlocked;
      r.message = "the goal lies in an obstacle or on ground the body cannot stand on";
      r.timings.total_s = since(t0);
      return r;
    }
    const std::vector<Eigen::Vector2d> arc =
        turning_arc(grid, q.start, q.goal, 2.5 * q.robot.body_length_m);
    BodyPath path = prior.plan(grid, arc.empty() ? start_xy : arc.back(), q.goal, q.seed);
    if (path.found && !arc.empty())
      path.points.insert(path.points.begin(), arc.begin(), arc.end() - 1);
    r.timings.body_path_s = path.seconds;
    if (!path.found) {
      r.status = PlanStatus::kNoBodyPath;
      r.cause = FailureCause::kNoBodyPath;
      r.message = path.message;
      r.timings.total_s = since(t0);
      return r;
    }
    r.body_path = path.points;

    const auto t_steps = Clock::now();
    StepModelConfig config;
    config.robot = q.robot;
    config.grid = action_grid_preset(q.grid, q.robot.grid_cell_m);
    config.com_rule = q.com_rule;
    config.terrain = q.map;
    config.goal_tolerance_m = 0.0;
    config.keep_feet_on_their_side = true;  // the planner turns
    config.reward = q.reward;
    const StepModel model(config, ReferencePath(path.points));
    r.path_length_m = model.path().length_m();
    const HandTunedScorer hand(q.robot);
    const Scorer& scorer = q.scorer ? *q.scorer : hand;
    Transition chosen, scratch;
    Transition start;
    try {
      start = model.start(start_xy, q.start.z());
    } catch (const Error& e) {
      r.status = PlanStatus::kInvalidRequest;
      r.cause = FailureCause::kStartBlocked;
      r.message = e.what();
      r.timings.total_s = since(t0);
      return r;
    }
    State s = start.next;
    for (Leg leg : kLegs)
      r.footsteps.push_back({leg, s.stance.foot(leg), normal_at(*q.map, s.stance.foot(leg)), 0});
    record_state(s, r);
    if (start.outcome == StepOutcome::kFall) {
      r.status = PlanStatus::kFell;
      r.cause = FailureCause::kUnstableStart;
      r.message = "the start stance is not stable";
      r.timings.total_s = since(t0);
      return r;
    }
    Rng rng(q.seed);
    DeadEndSearch dead_end;
    dead_end.work.resize(static_cast<std::size_t>(q.lookahead_steps));
    r.status = PlanStatus::kBudgetExhausted;
    r.cause = FailureCause::kStepBudget;
    r.message = "the step budget ran out";
    // Progress is the arclength along the body path: a U-turn moves away
    // from the goal while it follows its arc.
    double best_progress = s.path.arclength_m;
    int best_step = 0;
    while (true) {
      if ((s.stance.body.p_WB.head<2>() - q.goal).norm() <= q.goal_tolerance_m) {
        r.status = PlanStatus::kSuccess;
        r.cause = FailureCause::kNone;
        r.message = "reached the goal";
        break;
      }
      if (r.steps >= q.max_steps) break;
      if (since(t0) > q.max_time_s) {
        r.cause = FailureCause::kTimeBudget;
        r.message = "the time budget ran out";
        break;
      }
      if (q.max_steps_without_progress > 0 && r.steps - best_step >= q.max_steps_without_progress) {
        r.status = PlanStatus::kStuck;
        r.cause = FailureCause::kNoProgress;
        r.message = "no progress along the body path in " +
                    std::to_string(q.max_steps_without_progress) + " steps (step " +
                    std::to_string(r.steps) + ")";
        break;
      }
      const Leg leg = s.stance.next_leg;
      const Choice c = choose_leaving_a_way_on(model, s, scorer, rng, q.lookahead_steps, t0,
                                               q.max_time_s, chosen, scratch, dead_end);
      r.dead_ends_avoided += dead_end.avoided ? 1 : 0;
      if (c.action < 0) {
        r.status = PlanStatus::kStuck;
        r.cause = FailureCause::kNoReachableFoothold;
        r.message = "no reachable foothold for " + std::string(to_string(leg)) + " at step " +
                    std::to_string(r.steps + 1) + " (" + mask_summary(model, s, scratch) + ")";
        break;
      }
      if (chosen.outcome == StepOutcome::kFall) {
        r.status = PlanStatus::kFell;
        r.cause = FailureCause::kMarginBelowZero;
        r.message = "margin below zero at step " + std::to_string(r.steps + 1);
        break;
      }
      s = chosen.next;
      ++r.steps;
      r.scores.push_back(c.score);
      r.footsteps.push_back(
          {leg, s.stance.foot(leg), normal_at(*q.map, s.stance.foot(leg)), r.steps});
      record_state(s, r);
      if (s.path.arclength_m > best_progress + 0.01) {
        best_progress = s.path.arclength_m;
        best_step = r.steps;
      }
    }
    r.distance_to_goal_m = (s.stance.body.p_WB.head<2>() - q.goal).norm();
    r.timings.footsteps_s = since(t_steps);
  } catch (const Error& e) {
    return invalid(e.what());
  }
  r.timings.total_s = since(t0);
  return r;
}

// ---- plan I/O ----------------------------------------------------------------

std::string plan_to_json(const PlanResult& p, const PlanRequest& q) {
  using nlohmann::json;
  json steps = json::array();
  for (const Footstep& f : p.footsteps)
    steps.push_back({{"leg", std::string(to_string(f.leg))},
                     {"position", {f.position_W.x(), f.position_W.y(), f.position_W.z()}},
                     {"normal", {f.normal_W.x(), f.normal_W.y(), f.normal_W.z()}},
                     {"step_index", f.step_index}});
  json com = json::array(), path = json::array();
  for (const auto& c : p.com_track) com.push_back({c.x(), c.y(), c.z()});
  for (const auto& b : p.body_path) path.push_back({b.x(), b.y()});
  const json j = {{"format", "footfall.plan"},
                  {"version", 1},
                  {"status", std::string(to_string(p.status))},
                  {"cause", std::string(to_string(p.cause))},
                  {"message", p.message},
                  {"frame_id", "map"},
                  {"request",
                   {{"start", {q.start.x(), q.start.y(), q.start.z()}},
                    {"goal", {q.goal.x(), q.goal.y()}},
                    {"goal_tolerance", q.goal_tolerance_m},
                    {"robot", q.robot.name},
                    {"com_rule", std::string(to_string(q.com_rule))},
                    {"scorer", q.scorer ? std::string(q.scorer->name()) : std::string("hand")},
                    {"seed", q.seed},
                    {"lookahead_steps", q.lookahead_steps},
                    {"body_path_planner", std::string(to_string(q.body_path.planner))},
                    {"max_steps", q.max_steps}}},
                  {"steps", p.steps},
                  {"dead_ends_avoided", p.dead_ends_avoided},
                  {"distance_to_goal", p.distance_to_goal_m},
                  {"path_length", p.path_length_m},
                  {"footsteps", steps},
                  {"com_track", com},
                  {"margins", p.margins},
                  {"scores", p.scores},
                  {"body_path", path},
                  {"timings",
                   {{"traversability", p.timings.traversability_s},
                    {"body_path", p.timings.body_path_s},
                    {"footsteps", p.timings.footsteps_s},
                    {"total", p.timings.total_s}}}};
  return j.dump(1) + "\n";
}

io::Image draw_plan(const FootholdMap& map, const PlanResult& plan, int target_pixels) {
  io::MapView view;
  io::Image img = io::draw_foothold_map(map, target_pixels, &view);
  const auto px = [&](const Eigen::Vector2d& p) { return view.to_pixel(p); };
  const io::Rgb white{255, 255, 255}, black{0, 0, 0}, grey{200, 200, 200};
  for (std::size_t k = 0; k < plan.support_triangles.size(); k += 10) {
    const auto& t = plan.support_triangles[k];
    for (int e = 0; e < 3; ++e) {
      const Eigen::Vector2d a = px(t[e]), b = px(t[(e + 1) % 3]);
      img.line(a.x(), a.y(), b.x(), b.y(), grey);
    }
  }
  for (std::size_t k = 1; k < plan.body_path.size(); ++k) {
    const Eigen::Vector2d a = px(plan.body_path[k - 1]), b = px(plan.body_path[k]);
    img.line(a.x(), a.y(), b.x(), b.y(), white, 3);
  }
  for (std::size_t k = 1; k < plan.com_track.size(); ++k) {
    const Eigen::Vector2d a = px(plan.com_track[k - 1].head<2>()),
                          b = px(plan.com_track[k].head<2>());
    img.line(a.x(), a.y(), b.x(), b.y(), black, 2);
  }
  static constexpr std::array<io::Rgb, 4> kLegColours{
      {{230, 40, 40}, {40, 90, 230}, {255, 150, 0}, {0, 200, 220}}};
  const double r = std::max(2.0, 0.012 * view.pixels_per_m);
  for (const Footstep& f : plan.footsteps) {
    const Eigen::Vector2d c = px(f.position_W.head<2>());
    img.disc(c.x(), c.y(), r + 1.0, black);
    img.disc(c.x(), c.y(), r, kLegColours[index(f.leg)]);
  }
  return img;
}

void save_plan(const std::string& path, const PlanResult& plan, const PlanRequest& request) {
  io::write_file_atomic(path, plan_to_json(plan, request));
}

}  // namespace footfall::planners
