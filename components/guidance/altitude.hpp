#pragma once
// Altitude hold: PID on the NED altitude with the feedforward W / (cos(theta) cos(phi)) of the
// thesis (Part I section IV-A), so that the prediction's perfect-altitude assumption holds while
// the vehicle tilts. Also the thrust-limited tilt envelope both controllers command within.
// No DDS: Eigen and the standard library only; the node does the topics.

#include <algorithm>
#include <cmath>

#include "components/guidance/params.hpp"

namespace swiftlet::guidance {

/// Largest |tilt| (rad) on one axis while the other is at other_tilt_rad: within max_tilt and
/// such that hovering at both, W / (cos a cos b), stays within the thrust limit.
inline double tilt_limit_rad(const VehicleParams& v, double other_tilt_rad) {
  const double c = v.max_thrust_to_weight * std::cos(std::min(std::abs(other_tilt_rad), v.max_tilt_rad()));
  const double thrust_limited = c > 1.0 ? std::acos(1.0 / c) : 0.0;
  return std::min(v.max_tilt_rad(), thrust_limited);
}

class AltitudeController {
 public:
  AltitudeController(const AltitudeParams& p, const VehicleParams& v) : p_(p), v_(v) {}

  /// Collective thrust (N): m (g - a_z) / (cos(theta) cos(phi)), a_z the PID's downward
  /// acceleration, clamped to [0, max thrust]. z and vz are NED (down positive).
  double update(double z_target_m, double z_m, double vz_mps, double roll_rad, double pitch_rad, double dt_s) {
    const double e = z_target_m - z_m;
    const double unsat = p_.kp_per_s2 * e - p_.kd_per_s * vz_mps + p_.ki_per_s3 * integral_;
    const double az = std::clamp(unsat, -p_.max_vertical_accel_mps2, p_.max_vertical_accel_mps2);
    // Integrate only while the output is not saturated (anti-windup).
    if (az == unsat && p_.ki_per_s3 > 0.0) {
      integral_ += e * dt_s;
      const double lim = p_.integral_limit_mps2 / p_.ki_per_s3;
      integral_ = std::clamp(integral_, -lim, lim);
    }
    const double max_tilt = v_.max_tilt_rad();
    const double c = std::cos(std::min(std::abs(roll_rad), max_tilt)) * std::cos(std::min(std::abs(pitch_rad), max_tilt));
    const double thrust = v_.mass_kg * (v_.gravity_mps2 - az) / c;
    return std::clamp(thrust, 0.0, v_.max_thrust_to_weight * v_.weight_n());
  }
  void reset() { integral_ = 0.0; }

 private:
  AltitudeParams p_;
  VehicleParams v_;
  double integral_ = 0.0;  // m s, integral of the altitude error
};

}  // namespace swiftlet::guidance
