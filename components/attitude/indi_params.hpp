#pragma once
// Parameters of the INDI attitude controller. The vehicle's facts (rotor constants and limits,
// control effectiveness G1/G2 linearised at hover, rate limits, actuator time constant) are not
// keys: with_vehicle() takes them from the vehicle description (vehicle/vehicle.hpp), and they
// are NaN until then. The keys are the gains, the filter and the operating limits.
// Declarations only, no DDS: common/params.hpp loads and checks them.

#include "vehicle/vehicle.hpp"

#include <Eigen/Core>

#include <limits>
#include <string>

namespace swiftlet::attitude {

struct IndiParams {
  double attitude_gain_roll_pitch = 12.0;  // 1/s, attitude error -> body rate
  double attitude_gain_yaw = 5.0;          // 1/s
  double rate_gain_roll_pitch = 40.0;      // 1/s, rate error -> angular acceleration
  double rate_gain_yaw = 15.0;             // 1/s
  double filter_cutoff_hz = 25.0;          // Hz, 2nd-order Butterworth on gyro and actuator state
  double max_tilt_deg = 0.0;               // deg, setpoints beyond are tilted back to it; 0: the vehicle's max_tilt_deg
  double effectiveness_scale = 1.0;        // -, G1 and G2 as believed over the vehicle's (1: the truth)

  // From the vehicle (with_vehicle), not keys.
  static constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
  double actuator_time_constant_s = kUnset;  // s, first-order model of the rotor speed response
  // Control effectiveness: angular acceleration per rotor speed change, rad/s^2 per rad/s.
  Eigen::Vector4d g1_roll = Eigen::Vector4d::Constant(kUnset);
  Eigen::Vector4d g1_pitch = Eigen::Vector4d::Constant(kUnset);
  Eigen::Vector4d g1_yaw = Eigen::Vector4d::Constant(kUnset);
  // Yaw reaction of rotor spin-up: rad/s^2 of body yaw per rad/s^2 of rotor acceleration (I_r/Izz).
  Eigen::Vector4d g2_yaw = Eigen::Vector4d::Constant(kUnset);
  double rotor_thrust_coefficient = kUnset;   // N/(rad/s)^2, T = k w^2, maps the thrust setpoint
  double rotor_speed_min_radps = kUnset;      // rad/s
  double rotor_speed_max_radps = kUnset;      // rad/s
  double max_roll_pitch_rate_degps = kUnset;  // deg/s
  double max_yaw_rate_degps = kUnset;         // deg/s

  /// A copy with the vehicle's facts filled in: G1/G2 at hover (VehicleParams::indi_g1,
  /// indi_g2_yaw) times effectiveness_scale, rotor constants and limits, rate limits, and the
  /// tilt limit when max_tilt_deg is 0.
  IndiParams with_vehicle(const vehicle::VehicleParams& v) const {
    IndiParams p = *this;
    const Eigen::Matrix4d g1 = v.indi_g1();
    p.g1_roll = effectiveness_scale * g1.row(0).transpose();
    p.g1_pitch = effectiveness_scale * g1.row(1).transpose();
    p.g1_yaw = effectiveness_scale * g1.row(2).transpose();
    p.g2_yaw = effectiveness_scale * v.indi_g2_yaw();
    p.actuator_time_constant_s = v.rotor_time_constant_s;
    p.rotor_thrust_coefficient = v.rotor_thrust_coefficient;
    p.rotor_speed_min_radps = v.rotor_speed_min_radps;
    p.rotor_speed_max_radps = v.rotor_speed_max_radps;
    p.max_roll_pitch_rate_degps = v.max_roll_pitch_rate_degps;
    p.max_yaw_rate_degps = v.max_yaw_rate_degps;
    if (p.max_tilt_deg == 0.0) p.max_tilt_deg = v.max_tilt_deg;
    return p;
  }

  template <class V>
  void visit(V& v) {
    v.number("attitude_gain_roll_pitch", attitude_gain_roll_pitch, 0.0, 100.0, "1/s, roll/pitch attitude P gain");
    v.number("attitude_gain_yaw", attitude_gain_yaw, 0.0, 100.0, "1/s, yaw attitude P gain");
    v.number("rate_gain_roll_pitch", rate_gain_roll_pitch, 0.0, 500.0, "1/s, roll/pitch rate P gain");
    v.number("rate_gain_yaw", rate_gain_yaw, 0.0, 500.0, "1/s, yaw rate P gain");
    v.number("filter_cutoff_hz", filter_cutoff_hz, 1.0, 200.0,
             "Hz, cut-off of the 2nd-order Butterworth applied to gyro and actuator state");
    v.number("max_tilt_deg", max_tilt_deg, 0.0, 89.0,
             "deg, largest tilt of the attitude setpoint; 0: the vehicle file's max_tilt_deg");
    v.number("effectiveness_scale", effectiveness_scale, 0.1, 10.0,
             "-, control effectiveness G1 and G2 INDI believes, over the vehicle's derived values (1: the truth)");
  }
};

}  // namespace swiftlet::attitude
