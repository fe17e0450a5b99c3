#include "footfall/model/leg_kinematics.hpp"

#include <algorithm>
#include <cmath>

namespace footfall {

namespace {
// Rounding puts a configuration that sits exactly on a limit a few ulps
// outside it; such a solution is accepted and clamped onto the limit.
constexpr double kLimitTolerance_rad = 1e-9;

bool clamp_into(double lo, double hi, double& q) {
  if (q < lo - kLimitTolerance_rad || q > hi + kLimitTolerance_rad) return false;
  q = std::clamp(q, lo, hi);
  return true;
}
}  // namespace

Eigen::Vector3d leg_forward(const RobotModel& robot, const JointAngles& q) {
  const double l1 = robot.thigh_length_m;
  const double l2 = robot.shank_length_m;
  // Sagittal plane of the leg (after abduction): x forward, z' down the leg.
  const double x = -l1 * std::sin(q[1]) - l2 * std::sin(q[1] + q[2]);
  const double z = -l1 * std::cos(q[1]) - l2 * std::cos(q[1] + q[2]);
  // Abduction rotates that plane about the body x axis.
  return {x, -z * std::sin(q[0]), z * std::cos(q[0])};
}

bool within_limits(const RobotModel& robot, const JointAngles& q) {
  const JointLimits& l = robot.limits;
  return q[0] >= l.abduction_min_rad && q[0] <= l.abduction_max_rad && q[1] >= l.flexion_min_rad &&
         q[1] <= l.flexion_max_rad && q[2] >= l.knee_min_rad && q[2] <= l.knee_max_rad;
}

std::optional<JointAngles> leg_inverse(const RobotModel& robot, const Eigen::Vector3d& p_HF) {
  const double l1 = robot.thigh_length_m;
  const double l2 = robot.shank_length_m;
  const double r2 = p_HF.y() * p_HF.y() + p_HF.z() * p_HF.z();  // squared reach in the y-z plane
  const double d2 = p_HF.x() * p_HF.x() + r2;
  const double reach = l1 + l2;
  if (!(d2 <= reach * reach) || r2 <= 0.0) return std::nullopt;  // also rejects NaN
  // Each angle is checked against its limits as soon as it is known, so that
  // a rejected foot skips the trigonometry after it.
  const JointLimits& l = robot.limits;
  JointAngles q;
  q[0] = std::atan2(p_HF.y(), -p_HF.z());  // abduction
  if (!clamp_into(l.abduction_min_rad, l.abduction_max_rad, q[0])) return std::nullopt;
  const double c = (d2 - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (c > 1.0 || c < -1.0) return std::nullopt;
  q[2] = -std::acos(c);  // knee
  if (!clamp_into(l.knee_min_rad, l.knee_max_rad, q[2])) return std::nullopt;
  // flexion = atan2(v, u) − atan2(B, A) with B = l2·sin(knee), A = l1 + l2·cos(knee),
  // folded into one atan2 by the angle-difference identity.
  const double u = std::sqrt(r2);  // distance down the leg plane
  const double v = -p_HF.x();      // backward component
  const double B = -l2 * std::sqrt(1.0 - c * c);
  const double A = l1 + l2 * c;
  q[1] = std::atan2(v * A - u * B, u * A + v * B);
  if (!clamp_into(l.flexion_min_rad, l.flexion_max_rad, q[1])) return std::nullopt;
  return q;
}

namespace {
double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  return a.x() * b.y() - a.y() * b.x();
}
}  // namespace

LegReach::LegReach(const RobotModel& robot)
    : l1_(robot.thigh_length_m),
      l2_(robot.shank_length_m),
      reach2_(robot.leg_length_m() * robot.leg_length_m()),
      robot_(robot) {
  const JointLimits& l = robot.limits;
  constexpr double kHalfPi = 1.5707963267948966;
  fast_abduction_ = l.abduction_min_rad > -kHalfPi && l.abduction_max_rad < kHalfPi;
  tan_abd_min_ = std::tan(l.abduction_min_rad - kLimitTolerance_rad);
  tan_abd_max_ = std::tan(l.abduction_max_rad + kLimitTolerance_rad);
  // knee = −acos(c) ∈ [lo, hi] ≤ 0  ⇔  c ∈ [cos(lo), cos(hi)] (acos decreases).
  cos_knee_lo_ = std::cos(std::min(0.0, l.knee_min_rad - kLimitTolerance_rad));
  cos_knee_hi_ = std::cos(std::min(0.0, l.knee_max_rad + kLimitTolerance_rad));
  const double f0 = l.flexion_min_rad - kLimitTolerance_rad;
  const double f1 = l.flexion_max_rad + kLimitTolerance_rad;
  flex_min_dir_ = {std::cos(f0), std::sin(f0)};
  flex_max_dir_ = {std::cos(f1), std::sin(f1)};
  flex_span_ge_pi_ = f1 - f0 >= 3.141592653589793;

  // solvable(): the limits leg_inverse tests, each with a band of kBand_rad
  // either side. Outside the bands the trig-free test's rounding (~1e-15 rad)
  // cannot change the answer; inside one, leg_inverse decides.
  constexpr double kBand_rad = 1e-10;
  constexpr double kPi = 3.141592653589793;
  constexpr double kAwayFromFold = 1e-3;  // bounds this close to 0 or π: leg_inverse decides
  const double a_lo = l.abduction_min_rad - kLimitTolerance_rad;  // as clamp_into forms them
  const double a_hi = l.abduction_max_rad + kLimitTolerance_rad;
  const bool abd_ok = a_lo - kBand_rad > -kHalfPi + kAwayFromFold &&
                      a_hi + kBand_rad < kHalfPi - kAwayFromFold && a_lo < a_hi;
  abd_lo_ = {std::tan(a_lo + kBand_rad), std::tan(a_lo - kBand_rad)};
  abd_hi_ = {std::tan(a_hi - kBand_rad), std::tan(a_hi + kBand_rad)};
  // knee = −acos(c) ∈ [k_lo, k_hi]  ⇔  acos(c) ∈ [−k_hi, −k_lo]; acos decreases.
  const double acos_max = -(l.knee_min_rad - kLimitTolerance_rad);
  const double acos_min = -(l.knee_max_rad + kLimitTolerance_rad);
  const auto away_from_fold = [&](double a) {
    return a - kBand_rad > kAwayFromFold && a + kBand_rad < kPi - kAwayFromFold;
  };
  knee_lo_free_ = acos_max >= 3.2;  // acos never exceeds π
  knee_hi_free_ = acos_min <= 0.0;  // acos is never negative
  const bool knee_ok = (knee_lo_free_ || away_from_fold(acos_max)) &&
                       (knee_hi_free_ || away_from_fold(acos_min)) && acos_min < acos_max;
  knee_lo_ = {std::cos(acos_max - kBand_rad), std::cos(acos_max + kBand_rad)};  // c ≥ in
  knee_hi_ = {std::cos(acos_min + kBand_rad), std::cos(acos_min - kBand_rad)};  // c ≤ in
  const double fl = l.flexion_min_rad - kLimitTolerance_rad;
  const double fh = l.flexion_max_rad + kLimitTolerance_rad;
  const bool flex_ok =
      fl - kBand_rad > -kPi + kAwayFromFold && fh + kBand_rad < kPi - kAwayFromFold && fl < fh;
  const auto dir = [](double a) { return Eigen::Vector2d(std::cos(a), std::sin(a)); };
  flex_lo_in_ = dir(fl + kBand_rad);
  flex_hi_in_ = dir(fh - kBand_rad);
  flex_lo_out_ = dir(fl - kBand_rad);
  flex_hi_out_ = dir(fh + kBand_rad);
  flex_in_ge_pi_ = fh - fl - 2.0 * kBand_rad >= kPi;
  flex_out_ge_pi_ = fh - fl + 2.0 * kBand_rad >= kPi;
  exact_fast_ = abd_ok && knee_ok && flex_ok;
}

bool LegReach::reachable(const Eigen::Vector3d& p_HF) const {
  const double r2 = p_HF.y() * p_HF.y() + p_HF.z() * p_HF.z();
  const double d2 = p_HF.x() * p_HF.x() + r2;
  if (!(d2 <= reach2_) || r2 <= 0.0) return false;
  if (!fast_abduction_) return leg_inverse(robot_, p_HF).has_value();
  // abduction = atan2(y, −z) within (−π/2, π/2) limits: the foot is below the
  // hip and y / (−z) lies between the tangents of the limits.
  const double down = -p_HF.z();
  if (!(down > 0.0) || p_HF.y() < tan_abd_min_ * down || p_HF.y() > tan_abd_max_ * down)
    return false;
  const double c = (d2 - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_);
  if (c < cos_knee_lo_ || c > cos_knee_hi_ || c > 1.0 || c < -1.0) return false;
  // flexion = atan2(n, d) as in leg_inverse; test the direction (d, n) against the arc.
  const double u = std::sqrt(r2);
  const double v = -p_HF.x();
  const double B = -l2_ * std::sqrt(1.0 - c * c);
  const double A = l1_ + l2_ * c;
  const Eigen::Vector2d dir(u * A + v * B, v * A - u * B);
  if (flex_span_ge_pi_)  // outside the limits = strictly inside the complementary arc
    return !(cross(flex_max_dir_, dir) > 0.0 && cross(dir, flex_min_dir_) > 0.0);
  return cross(flex_min_dir_, dir) >= 0.0 && cross(dir, flex_max_dir_) >= 0.0;
}

namespace {
/// Direction `d` on the arc from `lo` counter-clockwise to `hi` (span ≥ π: not
/// strictly inside the complementary arc).
bool on_arc(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi, bool span_ge_pi,
            const Eigen::Vector2d& d) {
  if (span_ge_pi) return !(cross(hi, d) > 0.0 && cross(d, lo) > 0.0);
  return cross(lo, d) >= 0.0 && cross(d, hi) >= 0.0;
}
}  // namespace

bool LegReach::solvable(const Eigen::Vector3d& p_HF) const {
  // The same prefix as leg_inverse, term for term: the same reach and c.
  const double r2 = p_HF.y() * p_HF.y() + p_HF.z() * p_HF.z();
  const double d2 = p_HF.x() * p_HF.x() + r2;
  if (!(d2 <= reach2_) || r2 <= 0.0) return false;
  const auto exact = [&] { return leg_inverse(robot_, p_HF).has_value(); };
  if (!exact_fast_) return exact();
  // Abduction atan2(y, down) against its limits, as y against tan(limit)·down.
  const double down = -p_HF.z();
  if (!(down > 1e-100)) return exact();  // at or above the hip's level: rare
  const double y = p_HF.y();
  if (y < abd_lo_.out * down || y > abd_hi_.out * down) return false;
  bool sure = y >= abd_lo_.in * down && y <= abd_hi_.in * down;
  const double c = (d2 - l1_ * l1_ - l2_ * l2_) / (2.0 * l1_ * l2_);
  if (c > 1.0 || c < -1.0) return false;
  if (!knee_lo_free_) {
    if (c < knee_lo_.out) return false;
    sure = sure && c >= knee_lo_.in;
  }
  if (!knee_hi_free_) {
    if (c > knee_hi_.out) return false;
    sure = sure && c <= knee_hi_.in;
  }
  const double u = std::sqrt(r2);
  const double v = -p_HF.x();
  const double B = -l2_ * std::sqrt(1.0 - c * c);
  const double A = l1_ + l2_ * c;
  const Eigen::Vector2d dir(u * A + v * B, v * A - u * B);
  if (!(std::abs(dir.x()) + std::abs(dir.y()) > 1e-12)) return exact();
  if (!on_arc(flex_lo_out_, flex_hi_out_, flex_out_ge_pi_, dir)) return false;
  sure = sure && on_arc(flex_lo_in_, flex_hi_in_, flex_in_ge_pi_, dir);
  return sure || exact();
}

}  // namespace footfall
