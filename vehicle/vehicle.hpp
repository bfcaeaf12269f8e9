#pragma once
// The one description of a quadrotor: what every component that models the vehicle (plant,
// estimator, guidance, attitude) builds its model from, and what follows from it. Eigen and
// the standard library only; vehicle/vehicle_file.hpp loads it from deploy/vehicles/*.yaml.
//
// Frames: body FRD (x forward, y right, z down), world NED. Rotor i sits at
//   r_i = arm_length_m * (cos a_i, sin a_i, 0),   a_i = rotor_azimuth_deg[i] from +x_B toward +y_B,
// spins about s_i * z_B (s_i = rotor_spin[i]: +1 clockwise seen from above, -1 counter-clockwise),
// pulls T_i = k w_i^2 (N) along -z_B and puts the drag reaction torque -s_i c w_i^2 (N m, plus
// -s_i I_r dw_i/dt while it spins up) about z_B on the body. The shipped X layout, numbered as
// Paparazzi numbers the Bebop:
//
//               front (+x)
//     0 (CW)  \   /  1 (CCW)         a = [-45, 45, 135, -135] deg
//               [B]           -> right (+y)
//     3 (CCW) /   \  2 (CW)          s = [+1, -1, +1, -1]
//
// so the CCW pair (1, 3) yaws the nose right (+yaw).

#include <Eigen/Core>

#include <string>

namespace swiftlet::vehicle {

/// The deploy path every component reads when nothing names a vehicle (a hand-run process).
inline constexpr const char* kDefaultVehicleFile = "vehicles/bebop.yaml";

/// Every key of a vehicle file. The in-code values are the thesis's Bebop (Table I), the reference
/// vehicle of the unit tests; a vehicle FILE must give every key (vehicle/vehicle_file.hpp).
struct VehicleParams {
  double mass_kg = 0.452;                                   // kg
  Eigen::Vector3d inertia_kgm2{1.8e-3, 1.9e-3, 3.3e-3};     // kg m^2, principal axes = body FRD
  double arm_length_m = 0.12;                               // m, centre of mass to each rotor axis
  Eigen::Vector4d rotor_azimuth_deg{-45.0, 45.0, 135.0, -135.0};  // deg, from +x_B toward +y_B
  Eigen::Vector4d rotor_spin{+1.0, -1.0, +1.0, -1.0};       // -, +1 CW seen from above, -1 CCW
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
    v.number("mass_kg", mass_kg, 0.005, 50.0, "kg, total take-off mass");
    v.vector("inertia_kgm2", inertia_kgm2, 1e-8, 10.0, "kg m^2, principal moments of inertia [Ixx, Iyy, Izz] in FRD");
    v.number("arm_length_m", arm_length_m, 0.01, 2.0, "m, distance from the centre of mass to each rotor axis");
    v.vector("rotor_azimuth_deg", rotor_azimuth_deg, -180.0, 180.0,
             "deg, direction of each rotor from the centre, from +x_B (front) toward +y_B (right)");
    v.vector("rotor_spin", rotor_spin, -1.0, 1.0, "-, spin of each rotor: +1 clockwise seen from above, -1 counter-clockwise");
    v.number("rotor_thrust_coefficient", rotor_thrust_coefficient, 1e-10, 1e-2, "N/(rad/s)^2, rotor thrust T = k w^2");
    v.number("rotor_torque_coefficient", rotor_torque_coefficient, 0.0, 1e-3,
             "N m/(rad/s)^2, rotor drag torque = c w^2 about the spin axis");
    v.number("rotor_inertia_kgm2", rotor_inertia_kgm2, 0.0, 1e-2, "kg m^2, rotor + motor bell inertia about its axis");
    v.number("rotor_time_constant_s", rotor_time_constant_s, 1e-3, 0.5, "s, first-order motor speed time constant");
    v.number("rotor_speed_min_radps", rotor_speed_min_radps, 0.0, 1e5, "rad/s, lowest commanded rotor speed");
    v.number("rotor_speed_max_radps", rotor_speed_max_radps, 1.0, 1e5, "rad/s, highest commanded rotor speed");
    v.number("drag_coefficient_kgps", drag_coefficient_kgps, 1e-4, 10.0, "kg/s, linear aerodynamic drag F = -Cd v");
    v.number("max_tilt_deg", max_tilt_deg, 1.0, 89.0, "deg, largest roll/pitch angle");
    v.number("max_roll_pitch_rate_degps", max_roll_pitch_rate_degps, 1.0, 2000.0, "deg/s, largest roll/pitch rate");
    v.number("max_yaw_rate_degps", max_yaw_rate_degps, 1.0, 2000.0, "deg/s, largest yaw rate");
    v.number("gravity_mps2", gravity_mps2, 1.0, 20.0, "m/s^2, gravitational acceleration (along +z of NED)");
  }

  /// Cross-field checks (hover, tilt, layout, inertia): "" when valid, else a message naming the key.
  std::string validate() const;

  // Derived quantities (docs/vehicles.md has the equations).
  double max_tilt_rad() const;
  double max_roll_pitch_rate_radps() const;
  double max_yaw_rate_radps() const;
  double weight_n() const { return mass_kg * gravity_mps2; }
  /// w_h = sqrt(m g / (4 k)), rad/s: equal speeds, which the balanced layout validate() demands.
  double hover_rotor_speed_radps() const;
  /// 4 k w_max^2, N.
  double max_collective_thrust_n() const;
  double max_thrust_to_weight() const { return max_collective_thrust_n() / weight_n(); }
  /// acos(m g / T_max), rad: beyond it full thrust cannot hold altitude.
  double max_level_tilt_rad() const;
  /// Position of rotor i (0..3) relative to the centre of mass, body FRD, m.
  Eigen::Vector3d rotor_position_B_m(int i) const;
  /// Maps rotor thrusts T_i = k w_i^2 (N) to [collective thrust N (along -z_B), tau_x, tau_y, tau_z N m],
  /// rotors at constant speed (the spin-up torque is not in it).
  Eigen::Matrix4d effectiveness() const;
  /// INDI G1 at hover: rows roll, pitch, yaw angular acceleration (rad/s^2) and collective thrust
  /// (N) per rotor speed change (rad/s), linearised at w_h.
  Eigen::Matrix4d indi_g1() const;
  /// INDI G2: yaw angular acceleration (rad/s^2) per rotor acceleration (rad/s^2), -s_i I_r / Izz.
  Eigen::Vector4d indi_g2_yaw() const;
  /// Rotor speeds (rad/s) that produce this collective thrust (N) and body torque (N m, FRD) at steady
  /// state, each clamped to [speed_min, speed_max].
  Eigen::Vector4d rotor_speeds_for(double thrust_n, const Eigen::Vector3d& torque_B_Nm) const;
};

/// Deliberate model error: what a controller or estimator believes, as a factor on the truth of
/// the vehicle file. 1 everywhere unless an experiment says otherwise (docs/vehicles.md).
struct ModelScale {
  double mass_scale = 1.0;  // -, believed mass over the vehicle file's mass_kg
  double drag_scale = 1.0;  // -, believed drag over the vehicle file's drag_coefficient_kgps

  bool is_truth() const { return mass_scale == 1.0 && drag_scale == 1.0; }

  template <class V>
  void visit(V& v) {
    v.number("mass_scale", mass_scale, 0.1, 10.0, "-, modelled mass over the vehicle file's (1: the truth)");
    v.number("drag_scale", drag_scale, 0.1, 10.0, "-, modelled drag coefficient over the vehicle file's (1: the truth)");
  }
};

}  // namespace swiftlet::vehicle
