#include "components/estimator/attitude_filter.hpp"

#include "common/rotations.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::estimator {

double yaw_of(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R = q_WB.toRotationMatrix();
  return std::atan2(R(1, 0), R(0, 0));
}

double wrap_pi(double a_rad) {
  const double w = std::remainder(a_rad, 2.0 * M_PI);
  return w <= -M_PI ? w + 2.0 * M_PI : w;
}

void AttitudeFilter::initialize(const Eigen::Vector3d& f_B, double yaw_rad) {
  // At rest f_B = R_BW (0, 0, -g): roll and pitch follow from its direction.
  double roll = 0.0, pitch = 0.0;
  if (f_B.norm() > 1e-3) {
    roll = std::atan2(-f_B.y(), -f_B.z());
    pitch = std::atan2(f_B.x(), std::hypot(f_B.y(), f_B.z()));
  }
  q_WB_ = quaternion_from_rpy(roll, pitch, yaw_rad);
  bias_B_.setZero();
  w_WB_B_.setZero();
}

void AttitudeFilter::update(const Eigen::Vector3d& gyro_B, const Eigen::Vector3d& f_B, const Eigen::Vector3d& f_ref_W,
                            double dt_s) {
  Eigen::Vector3d correction_B = Eigen::Vector3d::Zero();
  const double f_norm = f_B.norm();
  const double ref_norm = f_ref_W.norm();
  // In free fall (or with a degenerate reference) the accelerometer says nothing about tilt.
  if (f_norm > 0.5 && ref_norm > 0.5) {
    const Eigen::Vector3d measured = f_B / f_norm;
    const Eigen::Vector3d predicted = q_WB_.conjugate() * (f_ref_W / ref_norm);
    // measured x predicted, applied as a body rate, turns the predicted vector onto the measured.
    correction_B = measured.cross(predicted);
    // Leave heading to mocap: drop the part about the world vertical.
    const Eigen::Vector3d down_B = q_WB_.conjugate() * Eigen::Vector3d::UnitZ();
    correction_B -= correction_B.dot(down_B) * down_B;
  }
  if (params_.gyro_bias_gain > 0.0) {
    bias_B_ -= params_.gyro_bias_gain * correction_B * dt_s;
    bias_B_ = bias_B_.cwiseMax(-params_.gyro_bias_limit_radps).cwiseMin(params_.gyro_bias_limit_radps);
  }
  w_WB_B_ = gyro_B - bias_B_;
  const Eigen::Vector3d omega_B = w_WB_B_ + params_.accel_gain * correction_B;
  const double angle = omega_B.norm() * dt_s;
  if (angle > 0.0) q_WB_ = q_WB_ * Eigen::Quaterniond(Eigen::AngleAxisd(angle, omega_B.normalized()));
  q_WB_.normalize();
}

void AttitudeFilter::rotate_heading(double dyaw_rad) {
  q_WB_ = (Eigen::Quaterniond(Eigen::AngleAxisd(dyaw_rad, Eigen::Vector3d::UnitZ())) * q_WB_).normalized();
}

}  // namespace swiftlet::estimator
