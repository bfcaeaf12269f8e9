#pragma once
// Physical parameters of the simulated quadcopter and the helpers a controller derives from them.
//
// Rotor layout (X configuration, body frame FRD, seen from above):
//
//               front (+x)
//     0 (CW)  \   /  1 (CCW)
//               [B]           -> right (+y)
//     3 (CCW) /   \  2 (CW)
//
//   rotor 0 front-left, 1 front-right, 2 rear-right, 3 rear-left (clockwise from above, as
//   Paparazzi numbers the Bebop). "CW" means clockwise seen from above, which is a positive
//   rotation about +z_B (down). A rotor spinning at w about s*z_B (s = kRotorSpin[i]) pulls
//   k*w^2 along -z_B and puts a drag reaction torque -s*c*w^2 (plus -s*I_r*dw/dt while it
//   spins up) about z_B on the body, so the CCW pair (1, 3) yaws the nose right (+yaw).

#include <Eigen/Core>

#include <array>
#include <string>

namespace swiftlet::sim {

/// Spin direction of each rotor about +z_B: +1 clockwise seen from above, -1 counter-clockwise.
inline constexpr std::array<double, 4> kRotorSpin{+1.0, -1.0, +1.0, -1.0};

struct VehicleParams {
  double mass_kg = 0.452;                                   // kg
  Eigen::Vector3d inertia_kgm2{1.8e-3, 1.9e-3, 3.3e-3};     // kg m^2, principal axes = body FRD
  double arm_length_m = 0.12;                               // m, centre to each rotor axis
  double rotor_thrust_coefficient = 2.3094e-6;              // N/(rad/s)^2, T = k w^2
  double rotor_torque_coefficient = 3.7e-8;                 // N m/(rad/s)^2, drag torque = c w^2
  double rotor_inertia_kgm2 = 5.0e-6;                       // kg m^2, propeller + motor bell
  double rotor_time_constant_s = 0.02;                      // s, first-order speed response
  double rotor_speed_min_radps = 300.0;                     // rad/s, in-flight idle
  double rotor_speed_max_radps = 1200.0;                    // rad/s
  double drag_coefficient_kgps = 0.57;                      // kg/s, F_A = -Cd v
  double max_tilt_deg = 70.0;                               // deg
  double max_roll_pitch_rate_degps = 360.0;                 // deg/s
  double max_yaw_rate_degps = 180.0;                        // deg/s
  double gravity_mps2 = 9.81;                               // m/s^2

  template <class V>
  void visit(V& v) {
    v.number("mass_kg", mass_kg, 0.01, 50.0, "kg, total take-off mass");
    v.vector("inertia_kgm2", inertia_kgm2, 1e-7, 10.0, "kg m^2, principal moments of inertia [Ixx, Iyy, Izz] in FRD");
    v.number("arm_length_m", arm_length_m, 0.01, 2.0, "m, distance from the centre of mass to each rotor axis");
    v.number("rotor_thrust_coefficient", rotor_thrust_coefficient, 1e-9, 1e-2, "N/(rad/s)^2, rotor thrust T = k w^2");
    v.number("rotor_torque_coefficient", rotor_torque_coefficient, 0.0, 1e-3,
             "N m/(rad/s)^2, rotor drag torque = c w^2 about the spin axis");
    v.number("rotor_inertia_kgm2", rotor_inertia_kgm2, 0.0, 1e-2, "kg m^2, rotor + motor bell inertia about its axis");
    v.number("rotor_time_constant_s", rotor_time_constant_s, 1e-3, 0.5, "s, first-order motor speed time constant");
    v.number("rotor_speed_min_radps", rotor_speed_min_radps, 0.0, 1e4, "rad/s, lowest commanded rotor speed");
    v.number("rotor_speed_max_radps", rotor_speed_max_radps, 1.0, 1e4, "rad/s, highest commanded rotor speed");
    v.number("drag_coefficient_kgps", drag_coefficient_kgps, 0.0, 10.0, "kg/s, linear aerodynamic drag F = -Cd v");
    v.number("max_tilt_deg", max_tilt_deg, 1.0, 89.0, "deg, largest roll/pitch angle");
    v.number("max_roll_pitch_rate_degps", max_roll_pitch_rate_degps, 1.0, 2000.0, "deg/s, largest roll/pitch rate");
    v.number("max_yaw_rate_degps", max_yaw_rate_degps, 1.0, 2000.0, "deg/s, largest yaw rate");
    v.number("gravity_mps2", gravity_mps2, 0.0, 20.0, "m/s^2, gravitational acceleration (along +z of NED)");
  }

  /// Cross-field checks: "" when valid.
  std::string validate() const;

  double max_tilt_rad() const;
  double max_roll_pitch_rate_radps() const;
  double max_yaw_rate_radps() const;
  double weight_N() const { return mass_kg * gravity_mps2; }
  double hover_rotor_speed_radps() const;
  double max_collective_thrust_N() const;
  double max_thrust_to_weight() const { return max_collective_thrust_N() / weight_N(); }
  /// Position of rotor i (0..3) relative to the centre of mass, body FRD, m.
  Eigen::Vector3d rotor_position_B_m(int i) const;
  /// Maps rotor thrusts T_i = k w_i^2 (N) to [collective thrust N (along -z_B), tau_x, tau_y, tau_z N m],
  /// rotors at constant speed (the spin-up torque is not in it).
  Eigen::Matrix4d effectiveness() const;
  /// Rotor speeds (rad/s) that produce this collective thrust (N) and body torque (N m, FRD) at steady
  /// state, each clamped to [speed_min, speed_max].
  Eigen::Vector4d rotor_speeds_for(double thrust_N, const Eigen::Vector3d& torque_B_Nm) const;
};

}  // namespace swiftlet::sim
