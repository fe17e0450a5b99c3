#include "footfall/learning/step_model.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "footfall/error.hpp"
#include "footfall/name_table.hpp"

namespace footfall {

namespace {

constexpr int kFallbackIterations = 12;  // bisection along the shift: 2^-12 of it

/// Crouch depths tried when the legs do not reach at the nominal height:
/// quarters of the feet's height spread (at most the robot's step height),
/// so a foot placed a step lower can be reached with the body lowered by as
/// much, and on level feet the body never crouches (it must not buy reach).
constexpr int kCrouchLevels = 4;

template <typename Feet>
double height_spread(const Feet& feet, double limit_m) {
  double lo = feet[0].z(), hi = feet[0].z();
  for (const auto& f : feet) {
    lo = std::min(lo, f.z());
    hi = std::max(hi, f.z());
  }
  return std::min(hi - lo, limit_m);
}

/// (cos yaw, sin yaw) of a body. With zero pitch it is R's first column
/// exactly (roll does not enter it), which saves the trigonometry.
Eigen::Vector2d heading_of(const BodyPose& body, const Eigen::Matrix3d& R_WB) {
  if (body.pitch_rad == 0.0) return {R_WB(0, 0), R_WB(1, 0)};
  return {std::cos(body.yaw_rad), std::sin(body.yaw_rad)};
}

constexpr NameTable<MaskReason, kMaskReasonCount> kMaskReasons{
    "mask reason",
    {"none", "no_foothold", "step_too_high", "swing_out_of_reach", "stance_out_of_reach",
     "feet_cross_sides"}};

}  // namespace

std::string_view to_string(MaskReason reason) { return kMaskReasons.name(reason); }

StepModel::StepModel(StepModelConfig config, ReferencePath path)
    : config_(std::move(config)), path_(std::move(path)), reach_(config_.robot) {
  config_.robot.validate();
  config_.grid.validate();
  FOOTFALL_CHECK(std::isfinite(config_.com.fixed_step_m), config_.com.fixed_step_m);
  const RefineOptions& r = config_.refine;
  FOOTFALL_CHECK(
      r.pull_weight_per_m >= 0.0 && std::isfinite(r.pull_weight_per_m) && r.reach_slack > 0.0 &&
          r.reach_slack <= 1.0 && r.nominal_step_cells >= 0 && r.solver.max_evaluations > 0,
      r.pull_weight_per_m, r.reach_slack, r.nominal_step_cells, r.solver.max_evaluations);
  FOOTFALL_CHECK(
      std::isfinite(config_.reward.fall_reward) && std::isfinite(config_.reward.stuck_reward) &&
          std::isfinite(config_.reward.fall_epsilon_m) && config_.reward.fall_epsilon_m >= 0.0 &&
          std::isfinite(config_.reward.progress_per_m) && config_.reward.step_cost >= 0.0 &&
          std::isfinite(config_.reward.step_cost),
      config_.reward.fall_reward, config_.reward.stuck_reward, config_.reward.fall_epsilon_m);
  FOOTFALL_CHECK(config_.goal_tolerance_m >= 0.0 && std::isfinite(config_.goal_tolerance_m),
                 config_.goal_tolerance_m);
  FOOTFALL_CHECK(config_.min_side_fraction >= 0.0 && config_.min_side_fraction < 1.0,
                 config_.min_side_fraction);
}

bool StepModel::legs_reach(const Stance& stance, const Eigen::Matrix3d& R_WB) const {
  for (Leg leg : kLegs) {
    if (!reach_.reachable(foot_from_hip_B(config_.robot, stance, R_WB, leg))) return false;
  }
  return true;
}

bool StepModel::legs_solvable(const Stance& stance, const Eigen::Matrix3d& R_WB,
                              double& longest2) const {
  // solve_legs' distance pass, then its IK's success without the angles.
  const double reach2 = config_.robot.leg_length_m() * config_.robot.leg_length_m();
  std::array<Eigen::Vector3d, 4> p_HF;
  longest2 = 0.0;
  for (Leg leg : kLegs) {
    p_HF[index(leg)] = foot_from_hip_B(config_.robot, stance, R_WB, leg);
    const double d2 = p_HF[index(leg)].squaredNorm();
    if (!(d2 <= reach2)) return false;
    longest2 = std::max(longest2, d2);
  }
  for (Leg leg : kLegs)
    if (!reach_.solvable(p_HF[index(leg)])) return false;
  return true;
}

bool StepModel::swing_reaches_crouched(const State& s, Leg leg,
                                       const Eigen::Vector3d& target) const {
  // The body lowered over the three stance feet until the swing foot reaches
  // its target; the stance legs must reach theirs from there too.
  std::array<Eigen::Vector3d, 4> feet = s.stance.p_WF;
  feet[index(leg)] = target;
  const double spread = height_spread(feet, config_.robot.max_step_height_m);
  if (!(spread > 0.0)) return false;
  BodyPose lowered = s.stance.body;
  for (int k = 1; k <= kCrouchLevels; ++k) {
    lowered.p_WB.z() = s.stance.body.p_WB.z() - spread * k / kCrouchLevels;
    const auto reaches = [&](Leg l, const Eigen::Vector3d& foot) {
      const Eigen::Vector2d h = config_.robot.hip_B(l);
      const Eigen::Vector3d p_WH = lowered.p_WB + s.R_WB * Eigen::Vector3d(h.x(), h.y(), 0.0);
      return reach_.reachable(s.R_WB.transpose() * (foot - p_WH));
    };
    if (!reaches(leg, target)) continue;
    bool stance_reaches = true;
    for (Leg l : kLegs)
      if (l != leg && !reaches(l, s.stance.foot(l))) stance_reaches = false;
    if (stance_reaches) return true;
  }
  return false;
}

bool StepModel::shift_com(const std::array<Eigen::Vector3d, 4>& feet, Leg next_leg,
                          const Eigen::Vector2d& from_xy, Transition& out, StepPass pass) const {
  // The body's orientation and height follow the feet alone, so they are the
  // same for every COM position tried below: compute them (and R) once.
  State& next = out.next;
  next.stance.p_WF = feet;
  next.stance.next_leg = next_leg;
  // heading = (cos yaw, sin yaw): the same numbers rotation_rpy and heading_of
  // would compute (with zero pitch, R's first column is exactly them).
  Eigen::Vector2d heading;
  next.stance.body = body_following_feet(config_.robot, feet, from_xy, heading);
  next.R_WB =
      rotation_rpy(next.stance.body.roll_rad, next.stance.body.pitch_rad, heading.x(), heading.y());
  const auto reachable_at = [&](const Eigen::Vector2d& xy) {  // a probe: no joint angles
    next.stance.body.p_WB.head<2>() = xy;
    return legs_reach(next.stance, next.R_WB);
  };
  double longest2 = 0.0;  // of the last solve: what reach slack needs
  if (!config_.joint_angles) next.q.fill(Eigen::Vector3d::Zero());
  const auto solve_at = [&](const Eigen::Vector2d& xy) {
    next.stance.body.p_WB.head<2>() = xy;
    if (!config_.joint_angles) return legs_solvable(next.stance, next.R_WB, longest2);
    return solve_legs(config_.robot, next.stance, next.R_WB, next.q, longest2);
  };
  // Where the legs do not reach at the nominal height (a foot placed a step
  // lower), the body crouches: the shallowest of the crouch levels that lets
  // every leg reach at `xy` is taken.
  const double nominal_z = next.stance.body.p_WB.z();
  const auto crouch_at = [&](const Eigen::Vector2d& xy) {
    // Only reached when the nominal height fails: most candidates never pay.
    const double spread = height_spread(feet, config_.robot.max_step_height_m);
    for (int k = 1; spread > 0.0 && k <= kCrouchLevels; ++k) {
      next.stance.body.p_WB.z() = nominal_z - spread * k / kCrouchLevels;
      if (reachable_at(xy) && solve_at(xy)) return true;
    }
    next.stance.body.p_WB.z() = nominal_z;
    return false;
  };
  Eigen::Vector2d target;
  out.refine_fell_back = false;
  if (config_.com_rule == ComRule::kRefine && pass == StepPass::kFull) {
    // The nominal body position: over the feet's centroid, on the path.
    Eigen::Vector2d centroid = Eigen::Vector2d::Zero();
    for (const auto& f : feet) centroid += 0.25 * f.head<2>();
    const ComShiftInput in = make_com_shift_input(
        config_.robot, feet, next_leg, next.R_WB, next.stance.body.p_WB.z(), heading, from_xy,
        path_.project(centroid).point, config_.grid.cell_m, config_.refine);
    const ComRefinement r = refine_com(in, config_.refine);
    target = r.com_xy;
    out.refine_fell_back = r.fell_back;
  } else {
    target = com_target(config_.com_rule, feet, next_leg, from_xy, heading, config_.com);
  }
  out.com_fell_back = false;
  if (!solve_at(target) && !crouch_at(target)) {
    // Fallback: the reachable point nearest the target along the shift.
    next.stance.body.p_WB.z() = nominal_z;
    if (!reachable_at(from_xy)) {
      out.masked_by = MaskReason::kStanceOutOfReach;
      return false;
    }
    double lo = 0.0, hi = 1.0;
    for (int i = 0; i < kFallbackIterations; ++i) {
      const double mid = 0.5 * (lo + hi);
      (reachable_at(from_xy + mid * (target - from_xy)) ? lo : hi) = mid;
    }
    out.com_fell_back = true;
    if (!solve_at(from_xy + lo * (target - from_xy))) {
      out.masked_by = MaskReason::kStanceOutOfReach;
      return false;
    }
  }
  // Feet on their own side of the body (a turn must not cross the legs).
  if (config_.keep_feet_on_their_side) {
    const double min_y = config_.min_side_fraction * 0.5 * config_.robot.body_width_m;
    for (Leg leg : kLegs) {
      const double y = foot_B(next.stance, next.R_WB, leg).y();
      if (is_left(leg) ? y < min_y : y > -min_y) {
        out.masked_by = MaskReason::kFeetCrossSides;
        return false;
      }
    }
  }
  complete_state(path_, next);
  next.reach_slack = reach_slack_of(config_.robot, longest2);
  return true;
}

bool StepModel::ground_at(Eigen::Vector3d& foot, FootGround& ground) const {
  const FootholdCell* c = config_.terrain->at(foot.x(), foot.y());
  if (c == nullptr || !c->valid()) return false;
  foot.z() = c->height_m;
  ground.slope_rad = c->slope_rad;
  ground.roughness_m = c->roughness_m;
  ground.edge_distance_m = c->edge_distance_m;
  return true;
}

Transition StepModel::start(const Eigen::Vector2d& p_W_xy, double yaw_rad) const {
  Stance nominal = nominal_stance(config_.robot, p_W_xy, yaw_rad, 0.0, config_.first_leg);
  Transition t;
  if (config_.terrain) {
    for (Leg leg : kLegs) {
      Eigen::Vector3d& f = nominal.p_WF[index(leg)];
      if (!ground_at(f, t.next.ground[index(leg)])) {
        const FootholdCell* c = config_.terrain->at(f.x(), f.y());
        throw Error("start pose: foot " + std::string(to_string(leg)) + " at (" +
                    std::to_string(f.x()) + ", " + std::to_string(f.y()) + ") " +
                    (c == nullptr
                         ? std::string("is off the terrain")
                         : "has no valid foothold (" + std::string(to_string(c->reason)) + ")"));
      }
    }
  }
  if (!shift_com(nominal.p_WF, config_.first_leg, p_W_xy, t, StepPass::kFull))
    throw Error("start pose: the robot cannot stand with its feet under its hips");
  t.outcome = is_fall(t.next, config_.reward) ? StepOutcome::kFall : StepOutcome::kStable;
  t.reward = step_reward(t.next, config_.reward);
  return t;
}

Transition StepModel::start() const {
  const auto& pts = path_.points();
  const Eigen::Vector2d d = pts[1] - pts[0];
  return start(pts[0], std::atan2(d.y(), d.x()));
}

StepOutcome StepModel::step(const State& s, int a, Transition& out, StepPass pass) const {
  out.action = a;
  out.outcome = StepOutcome::kInfeasible;
  out.masked_by = MaskReason::kNoFoothold;
  const Leg leg = s.stance.next_leg;
  const Eigen::Vector2d d_B = config_.grid.offset_B_unchecked(a);
  const Eigen::Vector2d u = heading_of(s.stance.body, s.R_WB);
  Eigen::Vector3d target = s.stance.foot(leg);
  target.x() += u.x() * d_B.x() - u.y() * d_B.y();
  target.y() += u.y() * d_B.x() + u.x() * d_B.y();
  out.next.ground = s.ground;
  out.next.step_dz_m = 0.0;
  if (config_.terrain) {
    const double z_before = target.z();
    if (!ground_at(target, out.next.ground[index(leg)])) return out.outcome;
    out.next.step_dz_m = target.z() - z_before;
    if (std::abs(out.next.step_dz_m) > config_.robot.max_step_height_m + kHeightTolerance_m) {
      out.masked_by = MaskReason::kStepTooHigh;
      return out.outcome;
    }
  }

  // The swing leg must reach its target from the body pose before the shift.
  const Eigen::Vector2d h = config_.robot.hip_B(leg);
  const Eigen::Vector3d p_WH = s.stance.body.p_WB + s.R_WB * Eigen::Vector3d(h.x(), h.y(), 0.0);
  if (!reach_.reachable(s.R_WB.transpose() * (target - p_WH)) &&
      !swing_reaches_crouched(s, leg, target)) {
    out.masked_by = MaskReason::kSwingOutOfReach;
    return out.outcome;
  }

  std::array<Eigen::Vector3d, 4> feet = s.stance.p_WF;
  feet[index(leg)] = target;
  if (!shift_com(feet, next_in_sequence(leg), s.stance.body.p_WB.head<2>(), out, pass))
    return out.outcome;
  out.masked_by = MaskReason::kNone;
  out.outcome = is_fall(out.next, config_.reward) ? StepOutcome::kFall : StepOutcome::kStable;
  out.reward = step_reward(out.next, config_.reward);
  if (config_.reward.progress_per_m != 0.0)
    out.reward += config_.reward.progress_per_m * (out.next.path.arclength_m - s.path.arclength_m);
  if (out.outcome == StepOutcome::kStable) out.reward -= config_.reward.step_cost;
  return out.outcome;
}

}  // namespace footfall
