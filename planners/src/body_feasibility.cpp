#include "footfall/planners/body_feasibility.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "body_feasibility_detail.hpp"
#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall::planners {

namespace {

constexpr NameTable<BodyPoseReason, 4> kReasons{
    "body pose reason", {"standable", "no_footholds", "step_too_high", "off_map"}};
constexpr double kHeightTolerance_m = 1e-6;  // heights are floats

void check_weight(double value, const char* field) {
  if (!(value >= 0.0) || !std::isfinite(value))
    throw Error(std::string("body feasibility options: ") + field +
                " must be non-negative and finite, got " + std::to_string(value));
}

/// The grid's extent: the map, or its part inside the region of interest.
Eigen::AlignedBox2d extent_of(const FootholdMap& map,
                              const std::optional<Eigen::AlignedBox2d>& roi_W) {
  Eigen::AlignedBox2d box(map.geometry().origin_W, map.geometry().max_W());
  if (!roi_W) return box;
  if (!roi_W->min().allFinite() || !roi_W->max().allFinite())
    throw Error("body feasibility: the region of interest is not finite");
  box = box.intersection(*roi_W);
  if (box.isEmpty() || (box.sizes().array() <= 0.0).any())
    throw Error("body feasibility: the region of interest misses the foothold map");
  return box;
}

}  // namespace

std::string_view to_string(BodyPoseReason reason) { return kReasons.name(reason); }
BodyPoseReason body_pose_reason_from_string(std::string_view name) { return kReasons.parse(name); }
std::span<const std::string_view> body_pose_reason_names() { return kReasons.all(); }

void BodyFeasibilityOptions::validate() const {
  if (!(cell_m >= 0.0) || !std::isfinite(cell_m))
    throw Error(
        "body feasibility options: cell_m must be positive and finite (or 0: from the "
        "robot), got " +
        std::to_string(cell_m));
  if (yaw_bins < 1 || yaw_bins > 360)
    throw Error("body feasibility options: yaw_bins must be in 1..360, got " +
                std::to_string(yaw_bins));
  if (!(reach_fraction > 0.0 && reach_fraction <= 1.0))
    throw Error("body feasibility options: reach_fraction must be in (0, 1], got " +
                std::to_string(reach_fraction));
  if (!(max_tilt_rad >= 0.0 && max_tilt_rad < 1.5))
    throw Error("body feasibility options: max_tilt_rad must be in [0, 1.5), got " +
                std::to_string(max_tilt_rad));
  check_weight(density_weight, "density_weight");
  check_weight(slope_weight, "slope_weight");
  check_weight(height_weight, "height_weight");
  if (max_bytes == 0) throw Error("body feasibility options: max_bytes must be positive");
}

/// Builds the poses of a map (a friend, so the map's members stay private).
class BodyFeasibilityBuilder {
 public:
  static BodyFeasibilityMap build(const FootholdMap& map, const RobotModel& robot,
                                  const BodyFeasibilityOptions& o,
                                  const std::optional<Eigen::AlignedBox2d>& roi_W) {
    o.validate();
    robot.validate();
    FOOTFALL_CHECK(!map.empty(), "empty foothold map");
    const detail::LegRegion region = detail::leg_region(robot, o.reach_fraction, o.outer_regions);
    const double fcell = map.geometry().cell_m;
    const int k = static_cast<int>(std::lround(region.half_m / fcell));
    BodyFeasibilityMap m;
    m.geometry_ =
        grid_over(extent_of(map, roi_W), o.cell_m > 0.0 ? o.cell_m : robot.body_length_m / 5.0);
    m.yaw_bins_ = o.yaw_bins;
    check_budget(m, map.geometry(), k, o.max_bytes);
    m.foot_half_m_ = (k + 0.5) * fcell;
    m.max_step_m_ = robot.max_step_height_m;
    m.yaw_radius_m_ = 0.5 * std::hypot(robot.body_length_m, robot.body_width_m);
    m.leg_height_m_ = {region.height_min_m, region.height_max_m};
    detail::FootWindows windows(map, k);
    m.poses_.reserve(m.geometry_.cell_count() * static_cast<std::size_t>(m.yaw_bins_));
    Scoring c{{},
              std::tan(o.max_tilt_rad),
              region.height_max_m - region.height_min_m,
              robot.max_step_height_m,
              o};
    for (Leg leg : kLegs) c.hips_B[index(leg)] = robot.hip_B(leg);
    m.hips_W_.resize(m.yaw_bins_);
    for (int b = 0; b < m.yaw_bins_; ++b)
      for (int l = 0; l < 4; ++l)
        m.hips_W_[b][l] = Eigen::Rotation2Dd(m.yaw_of_bin(b)) * c.hips_B[l];
    // In index order (x fastest, yaw innermost), so the poses are appended.
    for (int j = 0; j < m.geometry_.ny; ++j)
      for (int i = 0; i < m.geometry_.nx; ++i)
        for (int b = 0; b < m.yaw_bins_; ++b)
          m.poses_.push_back(evaluate(windows, m.geometry_.centre_W(i, j), m.hips_W_[b], c));
    m.support_ = {windows.origin_W(), windows.inv_cell(), windows.nx(), windows.ny(),
                  windows.take_max()};
    return m;
  }

 private:
  static GridGeometry grid_over(const Eigen::AlignedBox2d& box, double cell_m) {
    GridGeometry g;
    g.origin_W = box.min();
    g.cell_m = cell_m;
    const auto cells = [&](double length) {
      return std::max(1.0, std::ceil(length / cell_m - 1e-9));  // a partial last cell counts
    };
    // Clamped before the cast: an absurdly small cell is refused by the budget.
    g.nx = static_cast<int>(std::min(cells(box.sizes().x()), 1e9));
    g.ny = static_cast<int>(std::min(cells(box.sizes().y()), 1e9));
    return g;
  }

  static void check_budget(const BodyFeasibilityMap& m, const GridGeometry& foothold_geo, int k,
                           std::size_t max_bytes) {
    const double poses = static_cast<double>(m.geometry_.nx) * m.geometry_.ny * m.yaw_bins_;
    const double need = poses * sizeof(BodyFeasibilityMap::Pose) +
                        detail::FootWindows::bytes_needed(foothold_geo, k);
    if (need > static_cast<double>(max_bytes))
      throw Error("body feasibility: a " + std::to_string(m.geometry_.nx) + " x " +
                  std::to_string(m.geometry_.ny) + " x " + std::to_string(m.yaw_bins_) +
                  " body-pose grid needs about " + std::to_string(static_cast<long long>(need)) +
                  " bytes, over the limit of " + std::to_string(max_bytes) + " bytes (max_bytes)");
  }

  /// What scoring a pose needs, computed once per build.
  struct Scoring {
    std::array<Eigen::Vector2d, 4> hips_B;
    double max_tan, span_m, max_step_m;
    const BodyFeasibilityOptions& o;
  };

  static BodyFeasibilityMap::Pose evaluate(const detail::FootWindows& windows,
                                           const Eigen::Vector2d& centre_W,
                                           const std::array<Eigen::Vector2d, 4>& hips,
                                           const Scoring& c) {
    BodyFeasibilityMap::Pose pose{std::numeric_limits<float>::infinity(),
                                  BodyPoseReason::kStandable};
    std::array<detail::FootWindows::Stats, 4> legs;
    for (int l = 0; l < 4; ++l)
      if (!windows.at(centre_W + hips[l], legs[l])) {
        pose.reason = BodyPoseReason::kOffMap;
        return pose;
      }
    std::array<float, 4> support_m;
    double density = 0.0, slope_rad = 0.0, range_m = 0.0;
    for (int l = 0; l < 4; ++l) {
      if (std::isnan(legs[l].max_m)) {
        pose.reason = BodyPoseReason::kNoFootholds;
        return pose;
      }
      support_m[l] = legs[l].max_m;
      density += 0.25 * legs[l].density;
      slope_rad += 0.25 * legs[l].slope_rad;
      range_m += 0.25 * (legs[l].max_m - legs[l].min_m);
    }
    // One body plane (tilted within the limit) must put every support within
    // the legs' height range below its hip.
    const double spread_m = detail::residual_spread_m(support_m, c.hips_B, c.max_tan);
    if (spread_m > c.span_m + kHeightTolerance_m) {
      pose.reason = BodyPoseReason::kStepTooHigh;
      return pose;
    }
    pose.cost = static_cast<float>(1.0 + c.o.density_weight * (1.0 - density) +
                                   c.o.slope_weight * slope_rad +
                                   c.o.height_weight * (spread_m + range_m) / c.max_step_m);
    return pose;
  }
};

BodyFeasibilityMap BodyFeasibilityMap::build(const FootholdMap& map, const RobotModel& robot,
                                             const BodyFeasibilityOptions& options,
                                             const std::optional<Eigen::AlignedBox2d>& roi_W) {
  return BodyFeasibilityBuilder::build(map, robot, options, roi_W);
}

}  // namespace footfall::planners
