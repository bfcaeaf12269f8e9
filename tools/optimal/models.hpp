#pragma once
// The two model levels of the time-optimal reference (docs/optimal.md, Model levels), written
// once for doubles and for jets (tools/optimal/jet.hpp). Both hold the yaw at the leg heading.
// No DDS and no flight: the solver, Eigen and the standard library only.
//
// (a) PointMassModel: the guidance's prediction model (components/guidance/prediction.hpp): a
//     point mass at constant altitude, attitude changing instantly, thrust W / (cos theta cos phi)
//     within the thrust limit, linear drag. Horizontal acceleration in the heading frame:
//     forward g tan(alpha) (alpha = -pitch), right g tan(phi) / cos(theta).
// (b) RigidBodyModel: the plant's translational dynamics with its attitude as a state: collective
//     thrust within the rotor limits [4 k w_min^2, 4 k w_max^2], roll and pitch rates within
//     max_roll_pitch_rate, linear drag, free altitude above the ground. Rotor spin-up and the
//     attitude loop's own dynamics are left out (docs/optimal.md says what that costs).

#include <Eigen/Core>

#include <array>
#include <cmath>
#include <string>

#include "components/guidance/params.hpp"
#include "vehicle/vehicle.hpp"

namespace swiftlet::optimal {

enum class ModelLevel { PointMass, RigidBody };

/// "point-mass" or "rigid-body", the names of the command line and the JSON.
inline const char* to_string(ModelLevel level) { return level == ModelLevel::PointMass ? "point-mass" : "rigid-body"; }

/// Simple bounds of one variable.
struct Bounds {
  double lower = -1e19;
  double upper = 1e19;
};

struct PointMassModel {
  static constexpr int kStates = 4;   // p_WB_W north, east (m); v_WB_W north, east (m/s)
  static constexpr int kInputs = 2;   // alpha forward tilt (rad, = -pitch), phi roll (rad)
  static constexpr int kPath = 1;     // cos(alpha) cos(phi), bounded below by the thrust limit
  static constexpr int kPosDims = 2;  // horizontal position only: the altitude is held
  static constexpr int kVelIndex = 2;

  double gravity_mps2 = 9.81;      // m/s^2
  double k_per_s = 1.0;            // 1/s, Cd / m
  double heading_rad = 0.0;        // rad, yaw of the heading frame
  double max_tilt_rad = 1.0;       // rad, |alpha| and |phi|
  double min_cos_tilt = 0.0;       // -, W / T_max: the thrust limit of altitude hold

  /// From the guidance's own model of the vehicle (mass, drag, gravity, thrust and tilt limits).
  static PointMassModel of(const guidance::VehicleParams& v, double heading_rad) {
    PointMassModel m;
    m.gravity_mps2 = v.gravity_mps2;
    m.k_per_s = v.decay_rate_per_s();
    m.heading_rad = heading_rad;
    m.max_tilt_rad = v.max_tilt_rad();
    m.min_cos_tilt = 1.0 / v.max_thrust_to_weight;
    return m;
  }

  template <class S>
  void dynamics(const S* x, const S* u, S* xdot) const {
    const S a_fwd = gravity_mps2 * tan(u[0]);
    const S a_right = gravity_mps2 * tan(u[1]) / cos(u[0]);
    const double c = std::cos(heading_rad), s = std::sin(heading_rad);
    xdot[0] = x[2];
    xdot[1] = x[3];
    xdot[2] = c * a_fwd - s * a_right - k_per_s * x[2];
    xdot[3] = s * a_fwd + c * a_right - k_per_s * x[3];
  }
  template <class S>
  void path(const S*, const S* u, S* c) const {
    c[0] = cos(u[0]) * cos(u[1]);
  }
  Bounds path_bounds(int) const { return {min_cos_tilt, 1.0}; }
  Bounds state_bounds(int) const { return {}; }
  Bounds input_bounds(int) const { return {-max_tilt_rad, max_tilt_rad}; }
  /// Inputs that hold a hover (level).
  std::array<double, kInputs> hover_inputs() const { return {0.0, 0.0}; }
  /// Forward tilt (rad) at a knot, for the switch of a rest-to-rest leg.
  double forward_tilt(const double*, const double* u) const { return u[0]; }
  static std::array<const char*, kStates> state_names() { return {"p_N_m", "p_E_m", "v_N_mps", "v_E_mps"}; }
  static std::array<const char*, kInputs> input_names() { return {"tilt_forward_rad", "roll_rad"}; }
};

struct RigidBodyModel {
  static constexpr int kStates = 8;   // p_WB_W NED (m), v_WB_W NED (m/s), roll phi, pitch theta (rad)
  static constexpr int kInputs = 3;   // collective thrust (N), roll rate dphi/dt, pitch rate dtheta/dt (rad/s)
  static constexpr int kPath = 1;     // body pitch rate q = dtheta/dt cos(phi) at yaw rate 0 (rad/s)
  static constexpr int kPosDims = 3;
  static constexpr int kVelIndex = 3;

  double mass_kg = 1.0;            // kg
  double gravity_mps2 = 9.81;      // m/s^2
  double k_per_s = 1.0;            // 1/s, Cd / m
  double heading_rad = 0.0;        // rad, yaw, held
  double max_tilt_rad = 1.0;       // rad, |phi| and |theta|
  double min_thrust_n = 0.0;       // N, 4 k w_min^2
  double max_thrust_n = 1.0;       // N, 4 k w_max^2
  double max_rate_radps = 1.0;     // rad/s, |p| and |q|

  /// From the vehicle file as it is: the plant's own constants.
  static RigidBodyModel of(const vehicle::VehicleParams& v, double heading_rad) {
    RigidBodyModel m;
    m.mass_kg = v.mass_kg;
    m.gravity_mps2 = v.gravity_mps2;
    m.k_per_s = v.drag_coefficient_kgps / v.mass_kg;
    m.heading_rad = heading_rad;
    m.max_tilt_rad = v.max_tilt_rad();
    m.min_thrust_n = 4.0 * v.rotor_thrust_coefficient * v.rotor_speed_min_radps * v.rotor_speed_min_radps;
    m.max_thrust_n = v.max_collective_thrust_n();
    m.max_rate_radps = v.max_roll_pitch_rate_radps();
    return m;
  }

  template <class S>
  void dynamics(const S* x, const S* u, S* xdot) const {
    // z_B in world for ZYX Euler angles (yaw psi, pitch theta, roll phi); thrust pulls along -z_B.
    const double cy = std::cos(heading_rad), sy = std::sin(heading_rad);
    const S sphi = sin(x[6]), cphi = cos(x[6]), sth = sin(x[7]), cth = cos(x[7]);
    const S zx = cy * sth * cphi + sy * sphi;
    const S zy = sy * sth * cphi - cy * sphi;
    const S zz = cth * cphi;
    const S thrust_acc = u[0] / mass_kg;
    for (int i = 0; i < 3; ++i) xdot[i] = x[3 + i];
    xdot[3] = -thrust_acc * zx - k_per_s * x[3];
    xdot[4] = -thrust_acc * zy - k_per_s * x[4];
    xdot[5] = gravity_mps2 - thrust_acc * zz - k_per_s * x[5];
    xdot[6] = u[1];
    xdot[7] = u[2];
  }
  template <class S>
  void path(const S* x, const S* u, S* c) const {
    // Yaw held: r = -q tan(phi), so dphi/dt = p and dtheta/dt = q / cos(phi).
    c[0] = u[2] * cos(x[6]);
  }
  Bounds path_bounds(int) const { return {-max_rate_radps, max_rate_radps}; }
  Bounds state_bounds(int i) const {
    if (i == 2) return {-1e19, 0.0};  // NED: the ground is z = 0 (the plant's)
    if (i >= 6) return {-max_tilt_rad, max_tilt_rad};
    return {};
  }
  Bounds input_bounds(int i) const {
    if (i == 0) return {min_thrust_n, max_thrust_n};
    if (i == 1) return {-max_rate_radps, max_rate_radps};
    return {-max_rate_radps / std::cos(max_tilt_rad), max_rate_radps / std::cos(max_tilt_rad)};  // the path bound is exact
  }
  std::array<double, kInputs> hover_inputs() const { return {mass_kg * gravity_mps2, 0.0, 0.0}; }
  double forward_tilt(const double* x, const double*) const { return -x[7]; }
  static std::array<const char*, kStates> state_names() {
    return {"p_N_m", "p_E_m", "p_D_m", "v_N_mps", "v_E_mps", "v_D_mps", "roll_rad", "pitch_rad"};
  }
  static std::array<const char*, kInputs> input_names() { return {"thrust_n", "roll_rate_radps", "pitch_rate_radps"}; }
};

}  // namespace swiftlet::optimal
