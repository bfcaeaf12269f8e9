#pragma once
// Roll, pitch and yaw against quaternions, both ways, the direction in each name. ZYX Euler
// angles (yaw about world z, then pitch about y, then roll about x) of a Hamilton quaternion
// rotating body FRD to world NED, as docs/architecture.md (Messages) states the convention.
// Eigen and the standard library only.

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace swiftlet {

/// Roll, pitch, yaw (rad) of q_WB; q_WB need not be of unit norm. Pitch is in [-pi/2, pi/2].
inline Eigen::Vector3d rpy_from_quaternion(const Eigen::Quaterniond& q_WB) {
  const Eigen::Matrix3d R_WB = q_WB.normalized().toRotationMatrix();
  return {std::atan2(R_WB(2, 1), R_WB(2, 2)), std::asin(std::clamp(-R_WB(2, 0), -1.0, 1.0)),
          std::atan2(R_WB(1, 0), R_WB(0, 0))};
}

/// q_WB of roll, pitch, yaw (rad).
inline Eigen::Quaterniond quaternion_from_rpy(double roll_rad, double pitch_rad, double yaw_rad) {
  return Eigen::AngleAxisd(yaw_rad, Eigen::Vector3d::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Eigen::Vector3d::UnitY()) *
         Eigen::AngleAxisd(roll_rad, Eigen::Vector3d::UnitX());
}

}  // namespace swiftlet
