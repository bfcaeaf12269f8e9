#pragma once
// The in-process simulation harness: the plant (RK4) with its IMU, the INDI attitude loop and,
// when asked for, the mocap model and the state estimator, stepped together on simulated time
// without DDS. What flies the setpoints (guidance, a test's script, a PD on truth) is the
// caller's, one control period at a time. tools/sim_flight.hpp, the attitude and estimator
// tests and the benchmarks build their loops on it. It lives in tools/ so that the algorithm
// libraries stay free of the plant.

#include "components/attitude/indi_controller.hpp"
#include "components/estimator/state_estimator.hpp"
#include "components/mocap/mocap_source.hpp"
#include "sim/imu.hpp"
#include "sim/plant.hpp"

#include <Eigen/Geometry>

#include <cstdint>
#include <memory>

namespace swiftlet::tools {

struct HarnessConfig {
  sim::VehicleParams vehicle;       // the plant (deploy/vehicles/*.yaml)
  sim::ImuParams imu;               // IMU noise; its seed makes a run reproducible
  attitude::IndiParams indi;        // the attitude loop (its model: from `vehicle`)
  double control_rate_hz = 512.0;   // Hz, IMU and INDI (and the caller's setpoints)
  int plant_substeps = 4;           // -, plant RK4 steps per control period (2048 Hz)
  Eigen::Vector3d p_start_WB{0.0, 0.0, -1.0};  // m, NED: the hover it starts in
  double yaw_start_rad = 0.0;                  // rad
  bool start_hovering = true;  // false: at rest at p_start_WB, rotors stopped, INDI at its idle (a launch's start)
};

/// The estimator and its mocap input, fed by the harness at every control period.
struct EstimationConfig {
  mocap::MocapParams mocap;
  estimator::EstimatorParams estimator;
};

/// What the caller's setpoint is computed from, at the start of a control period.
struct HarnessTick {
  std::int64_t index = 0;                 // -, control periods before this one
  double dt_s = 0.0;                      // s, the control period
  const sim::PlantState& truth;           // the plant's state now
  const sim::ImuSample& imu;              // the IMU's sample of it
};

class SimHarness {
 public:
  /// Starts in hover at config.p_start_WB: level, still, rotors at hover speed.
  explicit SimHarness(const HarnessConfig& config);

  /// Adds the mocap model and the estimator; from the next step on every IMU sample and every
  /// mocap pose released feed it.
  void add_estimation(const EstimationConfig& config);

  /// One control period: the IMU samples the plant, the estimation (if any) takes it and the
  /// poses due, setpoint(tick) gives the attitude setpoint, INDI its rotor commands, and the
  /// plant steps plant_substeps times to the next period. Returns INDI's output.
  template <class SetpointFn>
  attitude::IndiOutput step(SetpointFn&& setpoint) {
    attitude::IndiOutput out;
    step_commanded([&](const HarnessTick& tick) {
      const attitude::AttitudeSetpoint sp = setpoint(tick);
      out = indi_.update(sp, tick.imu.w_WB_B, tick.truth.q_WB, dt_s_);
      return out.rotor_speed_cmd_radps;
    });
    return out;
  }

  /// One control period whose rotor command (rad/s) the caller computes, for an attitude loop
  /// around indi() of its own (another attitude source, idle, failsafes): the IMU samples the
  /// plant, the estimation (if any) takes it, command(tick) gives the rotor speeds the plant
  /// steps plant_substeps times under.
  template <class CommandFn>
  void step_commanded(CommandFn&& command) {
    const sim::ImuSample imu = imu_.sample(plant_, dt_s_);
    if (estimation_) estimate(imu);
    const Eigen::Vector4d cmd = command(HarnessTick{ticks_, dt_s_, plant_.state(), imu});
    for (int k = 0; k < substeps_; ++k) plant_.step(dt_s_ / substeps_, cmd);
    ++ticks_;
  }

  std::int64_t ticks() const { return ticks_; }
  double dt_s() const { return dt_s_; }
  sim::Plant& plant() { return plant_; }
  const sim::Plant& plant() const { return plant_; }
  attitude::IndiController& indi() { return indi_; }
  const HarnessConfig& config() const { return config_; }

  /// The estimator (add_estimation first).
  const estimator::StateEstimator& estimator() const { return estimation_->estimator; }
  std::uint64_t mocap_delivered() const { return estimation_ ? estimation_->delivered : 0; }
  std::uint64_t mocap_accepted() const { return estimation_ ? estimation_->accepted : 0; }

 private:
  struct Estimation {
    mocap::MocapSource mocap;
    estimator::StateEstimator estimator;
    std::uint64_t seq = 0;
    std::uint64_t delivered = 0;
    std::uint64_t accepted = 0;
  };
  void estimate(const sim::ImuSample& imu);

  HarnessConfig config_;
  double dt_s_;
  int substeps_;
  std::int64_t period_ns_;
  sim::Plant plant_;
  sim::Imu imu_;
  attitude::IndiController indi_;
  std::unique_ptr<Estimation> estimation_;
  std::int64_t ticks_ = 0;
};

}  // namespace swiftlet::tools
