#include "footfall/planners/connectivity.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>
#include <vector>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<ConnectivityStatus, 4> kStatuses{
    "connectivity status", {"connected", "start_blocked", "goal_blocked", "not_connected"}};
constexpr double kHeightTolerance_m = 1e-6;  // support heights are floats
constexpr std::array<std::array<int, 2>, 8> kMoves{
    {{1, 0}, {-1, 0}, {0, 1}, {0, -1}, {1, 1}, {1, -1}, {-1, 1}, {-1, -1}}};

std::string format(const char* fmt, double a, double b, double c) {
  char buf[160];
  std::snprintf(buf, sizeof(buf), fmt, a, b, c);
  return buf;
}

/// For people: why a pose (`move` false) or a move onto one (`move` true) fails.
std::string describe(BodyPoseReason reason, double max_step_m, bool move) {
  switch (reason) {
    case BodyPoseReason::kNoFootholds:
      return "no footholds (a gap)";
    case BodyPoseReason::kStepTooHigh:
      return move ? format("a step higher than the robot's %.2f m", max_step_m, 0.0, 0.0)
                  : "footholds too far apart in height for the legs";
    case BodyPoseReason::kOffMap:
      return "the edge of the map";
    case BodyPoseReason::kStandable:
      break;
  }
  return "nothing standable";
}

/// The most common reason in `counts` (ties: the lower enumerator).
BodyPoseReason dominant(const std::array<int, 4>& counts) {
  int best = 1;
  for (int r = 2; r < 4; ++r)
    if (counts[r] > counts[best]) best = r;
  return counts[best] > 0 ? static_cast<BodyPoseReason>(best) : BodyPoseReason::kNoFootholds;
}

/// One flood fill over a map: pose indices, their cells and the moves between them.
class Flood {
 public:
  Flood(const BodyFeasibilityMap& map, const Eigen::Vector2d& goal_W, double tolerance_m)
      : map_(map),
        g_(map.geometry()),
        goal_(goal_W),
        tol_(tolerance_m),
        goal_cell_(map.cell_of(goal_W.x(), goal_W.y())) {}

  double distance(int i, int j) const { return (g_.centre_W(i, j) - goal_).norm(); }
  bool in_goal(int i, int j) const {
    return distance(i, j) <= tol_ || (goal_cell_ && goal_cell_->x() == i && goal_cell_->y() == j);
  }
  bool on_grid(int i, int j) const { return i >= 0 && j >= 0 && i < g_.nx && j < g_.ny; }
  Eigen::Vector3i decode(std::size_t k) const {
    const int b = static_cast<int>(k % map_.yaw_bins());
    const std::size_t c = k / map_.yaw_bins();
    return {static_cast<int>(c % g_.nx), static_cast<int>(c / g_.nx), b};
  }

  /// kStandable when the move from a pose with supports `a` to pose `to` is
  /// allowed, else why not.
  BodyPoseReason move(const std::array<float, 4>& a, std::size_t to) const {
    if (!map_.standable_at(to)) return map_.reason_at(to);
    const std::array<float, 4> b = map_.support_m_at(to);
    for (int l = 0; l < 4; ++l)
      if (std::abs(b[l] - a[l]) > map_.max_step_height_m() + kHeightTolerance_m)
        return BodyPoseReason::kStepTooHigh;
    return BodyPoseReason::kStandable;
  }

  /// Breadth-first from `start`; true when a goal pose is reached. Fills
  /// reached_ (in visiting order) and the closest pose.
  bool run(std::size_t start) {
    std::vector<std::uint8_t> seen(g_.cell_count() * map_.yaw_bins(), 0);
    seen[start] = 1;
    reached_.push_back(start);
    const int nb = map_.yaw_bins();
    for (std::size_t head = 0; head < reached_.size(); ++head) {
      const std::size_t k = reached_[head];
      const Eigen::Vector3i p = decode(k);
      const double d = distance(p.x(), p.y());
      if (d < closest_d_) {
        closest_d_ = d;
        closest_ = k;
      }
      if (in_goal(p.x(), p.y())) return true;
      const std::array<float, 4> support = map_.support_m_at(k);
      const auto visit = [&](int i, int j, int b) {
        if (!on_grid(i, j)) return;
        const std::size_t t = map_.index(i, j, b);
        if (seen[t] || move(support, t) != BodyPoseReason::kStandable) return;
        seen[t] = 1;
        reached_.push_back(t);
      };
      for (const auto& m : kMoves) visit(p.x() + m[0], p.y() + m[1], p.z());
      if (nb > 1) visit(p.x(), p.y(), (p.z() + 1) % nb);
      if (nb > 2) visit(p.x(), p.y(), (p.z() + nb - 1) % nb);
    }
    return false;
  }

  /// Why the moves toward the goal out of the reached poses nearest to it
  /// (within one cell of the closest distance) are refused.
  BodyPoseReason frontier_reason() const {
    std::vector<std::uint8_t> seen(g_.cell_count() * map_.yaw_bins(), 0);
    for (std::size_t k : reached_) seen[k] = 1;
    std::array<int, 4> counts{};
    for (std::size_t k : reached_) {
      const Eigen::Vector3i p = decode(k);
      const double d = distance(p.x(), p.y());
      if (d > closest_d_ + g_.cell_m) continue;
      const std::array<float, 4> support = map_.support_m_at(k);
      for (const auto& m : kMoves) {
        const int i = p.x() + m[0], j = p.y() + m[1];
        if (distance(i, j) >= d) continue;  // not toward the goal
        if (!on_grid(i, j)) {
          ++counts[static_cast<int>(BodyPoseReason::kOffMap)];
          continue;
        }
        const std::size_t t = map_.index(i, j, p.z());
        if (!seen[t]) ++counts[static_cast<int>(move(support, t))];
      }
    }
    return dominant(counts);
  }

  /// The most common reason among the poses of the goal region.
  BodyPoseReason goal_reason() const {
    std::array<int, 4> counts{};
    for (int j = 0; j < g_.ny; ++j)
      for (int i = 0; i < g_.nx; ++i) {
        if (!in_goal(i, j)) continue;
        for (int b = 0; b < map_.yaw_bins(); ++b)
          ++counts[static_cast<int>(map_.reason_at(map_.index(i, j, b)))];
      }
    return dominant(counts);
  }

  Eigen::Vector2d closest_W() const {
    const Eigen::Vector3i p = decode(closest_);
    return g_.centre_W(p.x(), p.y());
  }
  double closest_distance() const { return closest_d_; }
  std::size_t reached() const { return reached_.size(); }

 private:
  const BodyFeasibilityMap& map_;
  const GridGeometry& g_;
  Eigen::Vector2d goal_;
  double tol_;
  std::optional<Eigen::Vector2i> goal_cell_;
  std::vector<std::size_t> reached_;
  std::size_t closest_{0};
  double closest_d_{std::numeric_limits<double>::infinity()};
};

}  // namespace

std::string_view to_string(ConnectivityStatus status) { return kStatuses.name(status); }
ConnectivityStatus connectivity_status_from_string(std::string_view name) {
  return kStatuses.parse(name);
}
std::span<const std::string_view> connectivity_status_names() { return kStatuses.all(); }

namespace {

/// Puts a standable start into r.start_W (re-placed within the search radius
/// when needed); false, with r filled as start_blocked, when there is none.
bool place_start(const BodyFeasibilityMap& map, const Eigen::Vector3d& start_W,
                 double search_radius_m, ConnectivityResult& r) {
  r.start_W = start_W;
  if (map.standable(start_W.x(), start_W.y(), start_W.z())) return true;
  if (search_radius_m > 0.0) {
    if (const auto moved = map.nearest_standable(start_W, search_radius_m)) {
      r.start_W = *moved;
      r.start_replaced = true;
      return true;
    }
  }
  r.status = ConnectivityStatus::kStartBlocked;
  r.reason = map.reason(start_W.x(), start_W.y(), start_W.z());
  r.message = format("the start pose (%.2f, %.2f, %.2f rad) is not standable", start_W.x(),
                     start_W.y(), start_W.z()) +
              ": " + describe(r.reason, map.max_step_height_m(), false);
  return false;
}

}  // namespace

ConnectivityResult check_connectivity(const BodyFeasibilityMap& map, const Eigen::Vector3d& start_W,
                                      const Eigen::Vector2d& goal_W, double goal_tolerance_m,
                                      const ConnectivityOptions& options) {
  FOOTFALL_CHECK(start_W.allFinite(), start_W.transpose());
  FOOTFALL_CHECK(goal_W.allFinite(), goal_W.transpose());
  FOOTFALL_CHECK(goal_tolerance_m >= 0.0 && std::isfinite(goal_tolerance_m), goal_tolerance_m);
  FOOTFALL_CHECK(
      options.start_search_radius_m >= 0.0 && std::isfinite(options.start_search_radius_m),
      options.start_search_radius_m);
  FOOTFALL_CHECK(map.geometry().cell_count() > 0, "empty body feasibility map");
  ConnectivityResult r;
  if (!place_start(map, start_W, options.start_search_radius_m, r)) return r;
  Flood flood(map, goal_W, goal_tolerance_m);
  if (!map.standable_within(goal_W, goal_tolerance_m)) {
    r.status = ConnectivityStatus::kGoalBlocked;
    r.reason = map.cell_of(goal_W.x(), goal_W.y()) ? flood.goal_reason() : BodyPoseReason::kOffMap;
    r.message = format("the goal is blocked: no standable pose within %.2f m of (%.2f, %.2f)",
                       goal_tolerance_m, goal_W.x(), goal_W.y()) +
                "; there: " + describe(r.reason, map.max_step_height_m(), false);
    return r;
  }
  const auto c = map.cell_of(r.start_W.x(), r.start_W.y());
  const bool reached = flood.run(map.index(c->x(), c->y(), map.bin_of_yaw(r.start_W.z())));
  r.closest_W = flood.closest_W();
  r.closest_distance_m = flood.closest_distance();
  r.reached_poses = flood.reached();
  if (reached) {
    r.status = ConnectivityStatus::kConnected;
    return r;
  }
  r.status = ConnectivityStatus::kNotConnected;
  r.reason = flood.frontier_reason();
  r.message = format(
                  "goal not connected to the start: the body gets no closer than %.2f m at "
                  "(%.2f, %.2f)",
                  r.closest_distance_m, r.closest_W.x(), r.closest_W.y()) +
              "; beyond it: " + describe(r.reason, map.max_step_height_m(), true);
  return r;
}

}  // namespace footfall::planners
