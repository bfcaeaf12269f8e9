#pragma once
// Attitude: gyro integration, roll and pitch corrected toward the accelerometer (a Mahony-type
// complementary filter with a gyro-bias integrator), heading corrected from mocap.
// No DDS: Eigen and the standard library only; the node does the topics.
//
// The accelerometer measures f = a - g, not gravity. Compared with gravity alone (a = 0) it
// tilts the estimate during every acceleration. The reference here is f_W = a_ref_W - g e_z with
// a_ref_W the filtered acceleration of the position/velocity estimate, which the mocap samples
// keep honest; at hover it reduces to plain gravity.

#include "components/estimator/estimator_params.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace swiftlet::estimator {

class AttitudeFilter {
 public:
  explicit AttitudeFilter(const AttitudeFilterParams& params) : params_(params) {}

  /// Roll and pitch from a specific-force sample taken at rest (f_B, m/s^2), heading yaw_rad.
  void initialize(const Eigen::Vector3d& f_B, double yaw_rad);
  /// Integrates the bias-corrected gyro over dt_s with the accelerometer correction toward
  /// f_ref_W (m/s^2, NED: the specific force the attitude should make the accelerometer read).
  void update(const Eigen::Vector3d& gyro_B, const Eigen::Vector3d& f_B, const Eigen::Vector3d& f_ref_W, double dt_s);
  /// Rotates the estimate by dyaw_rad about the world vertical (down).
  void rotate_heading(double dyaw_rad);

  const Eigen::Quaterniond& q_WB() const { return q_WB_; }
  /// Bias-corrected body rate of the latest update, rad/s.
  const Eigen::Vector3d& w_WB_B() const { return w_WB_B_; }
  const Eigen::Vector3d& gyro_bias_B() const { return bias_B_; }

 private:
  AttitudeFilterParams params_;
  Eigen::Quaterniond q_WB_{Eigen::Quaterniond::Identity()};
  Eigen::Vector3d w_WB_B_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d bias_B_{Eigen::Vector3d::Zero()};
};

/// ZYX yaw of q_WB, rad in (-pi, pi].
double yaw_of(const Eigen::Quaterniond& q_WB);
/// The angle wrapped to (-pi, pi], rad.
double wrap_pi(double a_rad);

}  // namespace swiftlet::estimator
