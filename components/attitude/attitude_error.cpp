#include "components/attitude/attitude_error.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::attitude {

Eigen::Quaterniond limit_tilt(const Eigen::Quaterniond& q_sp_WB, double max_tilt_rad) {
  const Eigen::Vector3d z_sp_W = q_sp_WB * Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::clamp(z_sp_W.z(), -1.0, 1.0));
  if (tilt <= max_tilt_rad) return q_sp_WB;
  const Eigen::Quaterniond q_tilt = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), z_sp_W);
  const Eigen::Quaterniond q_heading = q_tilt.conjugate() * q_sp_WB;  // pure rotation about z_B
  Eigen::Vector3d axis = q_tilt.vec();
  // Upside down FromTwoVectors picks an arbitrary axis; any horizontal axis is as good.
  axis = axis.norm() > 1e-9 ? Eigen::Vector3d(axis.normalized()) : Eigen::Vector3d::UnitX();
  return (Eigen::Quaterniond(Eigen::AngleAxisd(max_tilt_rad, axis)) * q_heading).normalized();
}

Eigen::Vector3d rate_setpoint(const Eigen::Quaterniond& q_WB, const Eigen::Quaterniond& q_sp_WB,
                              double gain_roll_pitch, double gain_yaw) {
  const Eigen::Vector3d z_W = q_WB * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d z_sp_W = q_sp_WB * Eigen::Vector3d::UnitZ();
  // Reduced setpoint: the smallest rotation that aligns the thrust axes, heading untouched.
  Eigen::Quaterniond q_red = q_sp_WB;
  if (z_W.dot(z_sp_W) > -1.0 + 1e-9) q_red = Eigen::Quaterniond::FromTwoVectors(z_W, z_sp_W) * q_WB;
  // Remaining rotation about z_B from the reduced to the full setpoint, blended by the yaw weight.
  Eigen::Quaterniond q_mix = q_red.conjugate() * q_sp_WB;
  if (q_mix.w() < 0.0) q_mix.coeffs() *= -1.0;
  const double yaw_weight = gain_roll_pitch > 1e-6 ? std::clamp(gain_yaw / gain_roll_pitch, 0.0, 1.0) : 1.0;
  const double half = std::atan2(q_mix.z(), q_mix.w());
  const Eigen::Quaterniond q_ref =
      q_red * Eigen::Quaterniond(std::cos(yaw_weight * half), 0.0, 0.0, std::sin(yaw_weight * half));
  Eigen::Quaterniond q_err = q_WB.conjugate() * q_ref;
  if (q_err.w() < 0.0) q_err.coeffs() *= -1.0;
  const Eigen::Vector3d e = 2.0 * q_err.vec();
  const double yaw_gain = yaw_weight > 0.0 ? gain_yaw / yaw_weight : 0.0;
  return {gain_roll_pitch * e.x(), gain_roll_pitch * e.y(), yaw_gain * e.z()};
}

double heading_rad(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R_WB = q_WB.toRotationMatrix();
  return std::atan2(R_WB(1, 0), R_WB(0, 0));
}

}  // namespace swiftlet::attitude
