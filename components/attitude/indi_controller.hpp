#pragma once
// INDI attitude controller after Smeur, Chu, de Croon, "Adaptive Incremental Nonlinear Dynamic
// Inversion for Attitude Control of Micro Air Vehicles", JGCD 39(3), 2016 (non-adaptive form).
// No DDS: Eigen and the standard library only; the node does the topics.
//
// The actuator state u is the rotor speed vector (rad/s), estimated from the commands through
// a first-order model. Angular acceleration is modelled around the current state as
//   wdot = wdot_f + G1 (u - u_f) + G2 (udot - udot_f),
// where wdot_f is the derivative of the low-passed gyro and u_f the actuator estimate passed
// through the SAME low-pass, so both describe the same (delayed) instant. With udot taken per
// sample, udot ~ (u - u_prev) / dt, solving for wdot = nu gives
//   (G1 + G2/dt) du = nu - wdot_f + (G2/dt) du_prev,    u_cmd = u_f + du.
// The fourth row maps the collective thrust setpoint: k sum(u^2) linearised at u_f.

#include "components/attitude/indi_params.hpp"
#include "components/attitude/lowpass2.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>

namespace swiftlet::attitude {

struct AttitudeSetpoint {
  Eigen::Quaterniond q_sp_WB{Eigen::Quaterniond::Identity()};  // desired attitude, body FRD -> world NED
  double thrust_n = 0.0;                                       // N, collective thrust along -z_B
  Eigen::Vector3d w_ff_WB_B{Eigen::Vector3d::Zero()};          // rad/s, body-rate feedforward, body FRD
};

enum class IndiStatus {
  Ok,             // command computed, inside all limits
  Saturated,      // rotor limits hit: roll/pitch kept first, then thrust, then yaw
  InputRejected,  // NaN/inf/degenerate input: the previous command is repeated, state untouched
};

struct IndiOutput {
  Eigen::Vector4d rotor_speed_cmd_radps{Eigen::Vector4d::Zero()};  // rad/s, rotor order of vehicle_params.hpp
  IndiStatus status = IndiStatus::Ok;
  Eigen::Vector3d w_sp_WB_B{Eigen::Vector3d::Zero()};  // rad/s, body-rate setpoint
  Eigen::Vector3d nu_B{Eigen::Vector3d::Zero()};       // rad/s^2, desired angular acceleration
  Eigen::Vector3d wdot_f_B{Eigen::Vector3d::Zero()};   // rad/s^2, filtered angular acceleration
};

/// Level attitude with the heading of q_WB and the given collective thrust (N): what the
/// attitude node flies when its setpoints go stale.
AttitudeSetpoint level_hover_setpoint(const Eigen::Quaterniond& q_WB, double hover_thrust_n);

class IndiController {
 public:
  /// dt_s passed to update() is clamped to [kDtMin_s, kDtMax_s]: below, a repeated or jittered
  /// stamp would blow up the G2/dt term; above, the increment linearisation no longer holds.
  static constexpr double kDtMin_s = 2.5e-4;
  static constexpr double kDtMax_s = 0.02;

  /// INDI for vehicle v (IndiParams::with_vehicle). params must pass swiftlet::params::check and
  /// v must be valid (the node validates both at start-up).
  IndiController(const IndiParams& params, const vehicle::VehicleParams& v);

  /// Forgets all history; the actuator estimate starts at rotor_speed_radps (clamped to the
  /// limits), e.g. the idle speed on the ground or the hover speed for a start in the air.
  void reset(const Eigen::Vector4d& rotor_speed_radps);
  void reset() { reset(Eigen::Vector4d::Constant(params_.rotor_speed_min_radps)); }

  /// One control step. gyro_w_WB_B: measured body rate (rad/s, FRD); q_WB: estimated attitude;
  /// dt_s: time since the previous update (s, from sample stamps).
  IndiOutput update(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B,
                    const Eigen::Quaterniond& q_WB, double dt_s);

  /// The last step again with a new setpoint or attitude, for inputs that arrive between two
  /// gyro samples (a setpoint made from a new mocap sample) so that they act at once rather
  /// than at the next update(). The filters and the actuator model stay where update() left
  /// them; the new command replaces the last one. The actuator model then integrates the new
  /// command over the whole interval, which overstates it by the part of the interval that the
  /// replaced command was out: at most one gyro period of one command, well inside the model's
  /// error. Before the first update() it returns InputRejected.
  IndiOutput resolve(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B,
                     const Eigen::Quaterniond& q_WB);

  const IndiParams& params() const { return params_; }
  /// True once update() has run since the last reset(): resolve() has a step to solve again.
  bool has_step() const { return initialised_; }
  std::uint64_t rejected_inputs() const { return rejected_inputs_; }
  std::uint64_t saturated_updates() const { return saturated_updates_; }
  /// Rotor speed the actuator model believes the motors have now, rad/s.
  const Eigen::Vector4d& actuator_estimate_radps() const { return u_act_; }

 private:
  Eigen::Vector4d allocate(const Eigen::Matrix4d& B, const Eigen::Vector4d& rhs, const Eigen::Vector4d& u_f,
                           bool& saturated) const;
  /// Counts and returns false for NaN/inf or degenerate inputs.
  bool inputs_usable(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B, const Eigen::Quaterniond& q_WB);
  IndiOutput rejected() const;
  /// The control law on the current filter state (after update() advanced it).
  IndiOutput solve(const AttitudeSetpoint& setpoint, const Eigen::Vector3d& gyro_w_WB_B, const Eigen::Quaterniond& q_WB);

  IndiParams params_;
  Eigen::Matrix<double, 3, 4> g1_;
  Eigen::Vector4d g2_yaw_;
  double max_tilt_rad_;
  Eigen::Vector3d max_rate_radps_;
  Lowpass2<3> gyro_filter_;
  Lowpass2<4> actuator_filter_;
  Eigen::Vector4d u_act_{Eigen::Vector4d::Zero()};     // rad/s, actuator model state
  Eigen::Vector4d u_cmd_{Eigen::Vector4d::Zero()};     // rad/s, last command
  Eigen::Vector4d du_prev_{Eigen::Vector4d::Zero()};   // rad/s, last u_cmd - u_f
  Eigen::Vector4d du_before_{Eigen::Vector4d::Zero()}; // rad/s, du_prev_ as the last update() found it
  double dt_ = 1.0 / 512.0;                            // s, clamped dt of the last update()
  bool initialised_ = false;
  std::uint64_t rejected_inputs_ = 0;
  std::uint64_t saturated_updates_ = 0;
};

}  // namespace swiftlet::attitude
