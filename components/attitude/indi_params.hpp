#pragma once
// Parameters of the INDI attitude controller. Rotor order and spin directions are those of
// sim/vehicle_params.hpp (0 front-left CW, 1 front-right CCW, 2 rear-right CW, 3 rear-left CCW);
// the signs of the effectiveness rows carry the layout, so another layout needs only new rows.
// Defaults are linearised at hover for deploy/vehicles/bebop.yaml.

#include <Eigen/Core>

#include <string>

namespace swiftlet::attitude {

struct IndiParams {
  double attitude_gain_roll_pitch = 12.0;  // 1/s, attitude error -> body rate
  double attitude_gain_yaw = 5.0;          // 1/s
  double rate_gain_roll_pitch = 40.0;      // 1/s, rate error -> angular acceleration
  double rate_gain_yaw = 15.0;             // 1/s
  double filter_cutoff_hz = 25.0;          // Hz, 2nd-order Butterworth on gyro and actuator state
  double actuator_time_constant_s = 0.02;  // s, first-order model of the rotor speed response
  // Control effectiveness: angular acceleration per rotor speed change, rad/s^2 per rad/s.
  Eigen::Vector4d g1_roll{0.15085, -0.15085, -0.15085, 0.15085};
  Eigen::Vector4d g1_pitch{0.14291, 0.14291, -0.14291, -0.14291};
  Eigen::Vector4d g1_yaw{-0.015536, 0.015536, -0.015536, 0.015536};
  // Yaw reaction of rotor spin-up: rad/s^2 of body yaw per rad/s^2 of rotor acceleration (I_r/Izz).
  Eigen::Vector4d g2_yaw{-0.0015152, 0.0015152, -0.0015152, 0.0015152};
  double rotor_thrust_coefficient = 2.3094e-6;  // N/(rad/s)^2, T = k w^2, maps the thrust setpoint
  double rotor_speed_min_radps = 300.0;         // rad/s
  double rotor_speed_max_radps = 1200.0;        // rad/s
  double max_tilt_deg = 70.0;                   // deg, setpoints beyond are tilted back to it
  double max_roll_pitch_rate_degps = 360.0;     // deg/s
  double max_yaw_rate_degps = 180.0;            // deg/s

  template <class V>
  void visit(V& v) {
    v.number("attitude_gain_roll_pitch", attitude_gain_roll_pitch, 0.0, 100.0, "1/s, roll/pitch attitude P gain");
    v.number("attitude_gain_yaw", attitude_gain_yaw, 0.0, 100.0, "1/s, yaw attitude P gain");
    v.number("rate_gain_roll_pitch", rate_gain_roll_pitch, 0.0, 500.0, "1/s, roll/pitch rate P gain");
    v.number("rate_gain_yaw", rate_gain_yaw, 0.0, 500.0, "1/s, yaw rate P gain");
    v.number("filter_cutoff_hz", filter_cutoff_hz, 1.0, 200.0,
             "Hz, cut-off of the 2nd-order Butterworth applied to gyro and actuator state");
    v.number("actuator_time_constant_s", actuator_time_constant_s, 1e-3, 0.5,
             "s, first-order rotor speed response assumed by the actuator model");
    v.vector("g1_roll", g1_roll, -100.0, 100.0, "rad/s^2 per rad/s, roll acceleration per rotor speed");
    v.vector("g1_pitch", g1_pitch, -100.0, 100.0, "rad/s^2 per rad/s, pitch acceleration per rotor speed");
    v.vector("g1_yaw", g1_yaw, -100.0, 100.0, "rad/s^2 per rad/s, yaw acceleration per rotor speed (drag torque)");
    v.vector("g2_yaw", g2_yaw, -1.0, 1.0, "(rad/s^2)/(rad/s^2), yaw acceleration per rotor acceleration (spin-up)");
    v.number("rotor_thrust_coefficient", rotor_thrust_coefficient, 1e-9, 1e-2, "N/(rad/s)^2, rotor thrust T = k w^2");
    v.number("rotor_speed_min_radps", rotor_speed_min_radps, 0.0, 1e4, "rad/s, lowest rotor speed command");
    v.number("rotor_speed_max_radps", rotor_speed_max_radps, 1.0, 1e4, "rad/s, highest rotor speed command");
    v.number("max_tilt_deg", max_tilt_deg, 1.0, 89.0, "deg, largest tilt of the attitude setpoint");
    v.number("max_roll_pitch_rate_degps", max_roll_pitch_rate_degps, 1.0, 2000.0, "deg/s, roll/pitch rate limit");
    v.number("max_yaw_rate_degps", max_yaw_rate_degps, 1.0, 2000.0, "deg/s, yaw rate limit");
  }

  /// Cross-field checks: "" when valid.
  std::string validate() const;
};

}  // namespace swiftlet::attitude
