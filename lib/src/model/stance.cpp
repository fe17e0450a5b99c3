#include "footfall/model/stance.hpp"

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

namespace footfall {

Eigen::Matrix3d BodyPose::R_WB() const {
  return (Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d Stance::hip_W(const RobotModel& robot, Leg leg) const {
  const Eigen::Vector2d h = robot.hip_B(leg);
  return body.p_WB + body.R_WB() * Eigen::Vector3d(h.x(), h.y(), 0.0);
}

namespace {

/// Slope (dz/dx, dz/dy) of the least-squares plane through the feet; zero when
/// the feet are level or their footprint is degenerate.
Eigen::Vector2d plane_slope(const std::array<Eigen::Vector3d, 4>& p) {
  const double z0 = p[0].z();
  if (p[1].z() == z0 && p[2].z() == z0 && p[3].z() == z0) return Eigen::Vector2d::Zero();
  Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
  Eigen::Vector3d b = Eigen::Vector3d::Zero();
  for (const auto& f : p) {
    const Eigen::Vector3d row(f.x(), f.y(), 1.0);
    A += row * row.transpose();
    b += row * f.z();
  }
  if (std::abs(A.determinant()) < 1e-12) return Eigen::Vector2d::Zero();
  const Eigen::Vector3d coeff = A.ldlt().solve(b);
  return coeff.head<2>();
}

/// atan(x), with ±0 returned as it is (as atan does) without the call: level feet.
double atan_or_zero(double x) { return x == 0.0 ? x : std::atan(x); }

}  // namespace

BodyPose body_following_feet(const RobotModel& robot, const std::array<Eigen::Vector3d, 4>& p_WF,
                             const Eigen::Vector2d& p_W_com_xy) {
  Eigen::Vector2d heading;
  return body_following_feet(robot, p_WF, p_W_com_xy, heading);
}

BodyPose body_following_feet(const RobotModel& robot, const std::array<Eigen::Vector3d, 4>& p_WF,
                             const Eigen::Vector2d& p_W_com_xy, Eigen::Vector2d& heading) {
  const Eigen::Vector3d front = 0.5 * (p_WF[index(Leg::kLF)] + p_WF[index(Leg::kRF)]);
  const Eigen::Vector3d hind = 0.5 * (p_WF[index(Leg::kLH)] + p_WF[index(Leg::kRH)]);
  BodyPose pose;
  pose.yaw_rad = std::atan2(front.y() - hind.y(), front.x() - hind.x());
  const Eigen::Vector2d g = plane_slope(p_WF);
  const double c = std::cos(pose.yaw_rad);
  const double s = std::sin(pose.yaw_rad);
  const double slope_forward = g.x() * c + g.y() * s;
  const double slope_left = -g.x() * s + g.y() * c;
  pose.pitch_rad = -atan_or_zero(slope_forward);  // ground rising ahead: nose up (negative pitch)
  pose.roll_rad = atan_or_zero(slope_left);       // ground rising to the left: left side up
  heading = {c, s};
  const double mean_z = 0.25 * (p_WF[0].z() + p_WF[1].z() + p_WF[2].z() + p_WF[3].z());
  pose.p_WB = {p_W_com_xy.x(), p_W_com_xy.y(), mean_z + robot.nominal_height_m};
  return pose;
}

Stance nominal_stance(const RobotModel& robot, const Eigen::Vector2d& p_W_xy, double yaw_rad,
                      double ground_z, Leg first_leg) {
  Stance stance;
  const Eigen::Rotation2Dd R(yaw_rad);
  for (Leg leg : kLegs) {
    const Eigen::Vector2d xy = p_W_xy + R * robot.hip_B(leg);
    stance.p_WF[index(leg)] = {xy.x(), xy.y(), ground_z};
  }
  stance.body = body_following_feet(robot, stance.p_WF, p_W_xy);
  stance.next_leg = first_leg;
  return stance;
}

double wrap_angle(double angle_rad) {
  constexpr double kPi = std::numbers::pi;
  if (angle_rad > -kPi && angle_rad <= kPi) return angle_rad;  // already wrapped: exact
  double a = std::fmod(angle_rad + kPi, 2.0 * kPi);
  if (a <= 0.0) a += 2.0 * kPi;
  return a - kPi;
}

}  // namespace footfall
