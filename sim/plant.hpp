#pragma once
// 6-DOF quadcopter plant: rigid body, four first-order rotors, linear drag, gravity, flat ground.
// No DDS: Eigen and the standard library only; components/plant/ does the topics.

#include "sim/vehicle_params.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <cstdint>

namespace swiftlet::sim {

struct PlantState {
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};               // m, world NED
  Eigen::Vector3d v_WB_W{Eigen::Vector3d::Zero()};             // m/s, world NED
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};     // body FRD -> world NED
  Eigen::Vector3d w_WB_B{Eigen::Vector3d::Zero()};             // rad/s, body FRD
  Eigen::Vector4d rotor_speed_radps{Eigen::Vector4d::Zero()};  // rad/s, rotor order of vehicle_params.hpp
};

/// Fixed-step RK4 integration of the vehicle. The ground is the plane z = 0 (NED): the vehicle
/// is on it when p_WB.z() >= 0 and rests there, level and still, until its thrust lifts it.
class Plant {
 public:
  explicit Plant(const VehicleParams& params);

  /// Replaces the state (rotor speeds are clamped to their limits); clears the touchdown record.
  void reset(const PlantState& state);

  /// Advances by dt_s (split into sub-steps of at most kMaxSubstep_s). A command with a NaN or
  /// infinite element is rejected and the previous command is kept; a dt_s that is not finite and
  /// positive is rejected and nothing moves. Both are counted.
  void step(double dt_s, const Eigen::Vector4d& rotor_speed_cmd_radps);

  /// Constant external force (N, world NED) and torque (N m, body FRD) added to the dynamics
  /// from the next step on, e.g. wind or a centre-of-mass offset; non-finite values set zero.
  void set_disturbance(const Eigen::Vector3d& f_W_N, const Eigen::Vector3d& tau_B_Nm);

  const PlantState& state() const { return state_; }
  /// Acceleration of the body in world at the current state, m/s^2 (zero while resting).
  const Eigen::Vector3d& a_WB_W() const { return a_WB_W_; }
  /// Angular acceleration of the body at the current state, rad/s^2, body FRD.
  const Eigen::Vector3d& wdot_WB_B() const { return wdot_WB_B_; }
  /// Collective thrust of the rotors at the current state, N (along -z_B).
  double thrust_n() const;
  bool on_ground() const { return on_ground_; }
  /// Speed |v_WB_W| at the last touchdown, m/s; 0 until the first one.
  double last_touchdown_speed_mps() const { return last_touchdown_speed_mps_; }
  /// Largest touchdown speed since reset, m/s.
  double max_touchdown_speed_mps() const { return max_touchdown_speed_mps_; }
  std::uint64_t touchdown_count() const { return touchdown_count_; }
  std::uint64_t rejected_commands() const { return rejected_commands_; }
  std::uint64_t rejected_steps() const { return rejected_steps_; }
  const Eigen::Vector4d& rotor_speed_cmd_radps() const { return cmd_radps_; }
  const VehicleParams& params() const { return params_; }

  static constexpr double kMaxSubstep_s = 0.005;

 private:
  using Vec17 = Eigen::Matrix<double, 17, 1>;
  Vec17 derivative(const Vec17& x) const;
  void substep(double dt_s);
  void resolve_contact();

  VehicleParams params_;
  Eigen::Vector3d inertia_inv_;
  // params_.rotor_position_B_m(i), m body FRD: its cos and sin are a third of derivative()'s
  // cost if taken at every evaluation (callgrind of an --inproc rectangle, 2026-12-23).
  std::array<Eigen::Vector3d, 4> rotor_position_B_m_;
  PlantState state_;
  Eigen::Vector4d cmd_radps_{Eigen::Vector4d::Zero()};
  Eigen::Vector3d f_dist_W_{Eigen::Vector3d::Zero()};    // N
  Eigen::Vector3d tau_dist_B_{Eigen::Vector3d::Zero()};  // N m
  Eigen::Vector3d a_WB_W_{Eigen::Vector3d::Zero()};
  Eigen::Vector3d wdot_WB_B_{Eigen::Vector3d::Zero()};
  bool on_ground_ = false;
  double last_touchdown_speed_mps_ = 0.0;
  double max_touchdown_speed_mps_ = 0.0;
  std::uint64_t touchdown_count_ = 0;
  std::uint64_t rejected_commands_ = 0;
  std::uint64_t rejected_steps_ = 0;
};

}  // namespace swiftlet::sim
