#pragma once
// Conversions between Eigen and the fixed-size arrays of the IDL types. Quaternions are stored
// on the wire as (w, x, y, z), Hamilton.
// Copies only: no DDS calls, and no change of frame or unit.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace swiftlet {

inline Eigen::Vector3d to_eigen(const std::array<double, 3>& a) { return {a[0], a[1], a[2]}; }
inline Eigen::Vector4d to_eigen(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }
inline Eigen::Quaterniond to_quat(const std::array<double, 4>& a) { return {a[0], a[1], a[2], a[3]}; }

inline std::array<double, 3> to_array(const Eigen::Vector3d& v) { return {v.x(), v.y(), v.z()}; }
inline std::array<double, 4> to_array(const Eigen::Vector4d& v) { return {v[0], v[1], v[2], v[3]}; }
inline std::array<double, 4> to_array(const Eigen::Quaterniond& q) { return {q.w(), q.x(), q.y(), q.z()}; }

template <std::size_t N>
bool all_finite(const std::array<double, N>& a) {
  for (double x : a) {
    if (!std::isfinite(x)) return false;
  }
  return true;
}

template <std::size_t N>
std::array<double, N> nan_array() {
  std::array<double, N> a;
  a.fill(std::numeric_limits<double>::quiet_NaN());
  return a;
}

/// A wire quaternion is usable when finite and of unit norm within tol.
inline bool is_unit_quaternion(const std::array<double, 4>& q, double tol = 1e-3) {
  if (!all_finite(q)) return false;
  const double n2 = q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3];
  return std::abs(n2 - 1.0) < 2.0 * tol;
}

}  // namespace swiftlet
