#pragma once
// The pipeline of an `--inproc` run in one thread: the plant, its IMU and INDI in the simulation
// harness (tools/sim_harness.hpp), the mocap source, the state estimator, guidance's Supervisor
// and the attitude loop around INDI, each fed as its node feeds it (components/<name>/*_node.cpp)
// and each sample recorded as its node would publish it. Everything of one plant tick happens
// in that tick: there are no hop delays (a lockstep run adds one tick per hop). No DDS.

#include "components/attitude/indi_controller.hpp"
#include "components/estimator/state_estimator.hpp"
#include "components/guidance/supervisor.hpp"
#include "components/mocap/mocap_source.hpp"
#include "tools/inproc/inproc_config.hpp"
#include "tools/inproc/inproc_recorder.hpp"
#include "tools/sim_harness.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace swiftlet::inproc {

/// A component's health as its node would report it: the state, the reason and its drops.
struct HealthNote {
  msg::HealthState state = msg::HEALTH_STARTING;
  const char* detail = "starting";
  std::map<std::pair<std::string, std::string>, std::uint64_t> drops;  // (topic, reason) -> count

  void set(msg::HealthState s, const char* d) {
    state = s;
    detail = d;
  }
  void drop(const std::string& topic, const std::string& reason, std::uint64_t n = 1) { drops[{topic, reason}] += n; }
};

class InprocFlight {
 public:
  InprocFlight(const InprocComponents& c, const vehicle::VehicleParams& vehicle, InprocRecorder& recorder);

  /// One plant tick: truth and IMU, the mocap samples due, the estimate, guidance's setpoint and
  /// status, INDI's motor command, then the plant integrated to the next tick under it.
  void step();

  /// ns of sim time of the last step's samples (one plant period per step, from one period on).
  std::int64_t now_ns() const { return now_ns_; }
  std::int64_t period_ns() const { return period_ns_; }

  /// The launcher's flightplan, recorded on mission/flightplan and flown from the next step on;
  /// "" or why guidance refused it.
  std::string offer_flightplan(const guidance::Flightplan& plan);
  /// A set fault on the mocap (key=value in its parameters), from the next step on.
  void set_mocap(const std::string& assignment);

  const msg::GroundTruth& truth() const { return truth_; }
  const std::optional<msg::GuidanceStatus>& status() const { return status_; }

 private:
  Eigen::Vector4d tick(const tools::HarnessTick& tick);
  void publish_truth(const tools::HarnessTick& tick);
  void mocap_tick();
  void estimator_tick(const sim::ImuSample& imu);
  void guidance_tick();
  void publish_guidance(const guidance::Step& step, std::int64_t solve_ns);
  void take_setpoint();
  std::optional<msg::MotorCommand> attitude_tick(const sim::ImuSample& imu);
  bool read_attitude(Eigen::Quaterniond& q_WB, std::uint64_t& origin_ns, std::int64_t& stamp_ns, double& vz_mps);
  Eigen::Vector4d plant_command(const std::optional<msg::MotorCommand>& cmd);
  void publish_health();
  void health(const std::string& name, HealthNote& note, std::uint64_t& seq);

  InprocComponents c_;
  vehicle::VehicleParams vehicle_;
  InprocRecorder& rec_;
  tools::SimHarness harness_;
  mocap::MocapSource mocap_;
  estimator::StateEstimator estimator_;
  guidance::Supervisor supervisor_;
  std::int64_t period_ns_;
  std::int64_t now_ns_ = 0;
  std::int64_t next_health_ns_ = 0;

  // The newest samples, as each reader holds them.
  msg::GroundTruth truth_;
  msg::ImuSample imu_msg_;
  std::vector<msg::MocapPose> poses_;  // released this tick
  std::optional<msg::StateEstimate> estimate_;
  std::optional<msg::AttitudeSetpoint> setpoint_msg_;  // published this tick
  std::optional<msg::GuidanceStatus> status_;

  // What the nodes keep between ticks.
  mocap::MocapStats mocap_counted_;
  attitude::AttitudeSetpoint setpoint_;
  std::string setpoint_owner_;
  std::uint64_t setpoint_origin_ns_ = 0;
  std::int64_t last_setpoint_ns_ = -1;
  std::int64_t last_imu_ns_ = -1;
  Eigen::Vector4d plant_cmd_radps_{Eigen::Vector4d::Zero()};
  std::int64_t last_cmd_ns_ = -1;

  // seq: samples each writer published before.
  std::uint64_t truth_seq_ = 0, imu_seq_ = 0, pose_seq_ = 0, state_seq_ = 0, setpoint_seq_ = 0, status_seq_ = 0,
                cmd_seq_ = 0, plan_seq_ = 0;
  std::uint64_t plant_hseq_ = 0, mocap_hseq_ = 0, estimator_hseq_ = 0, guidance_hseq_ = 0, attitude_hseq_ = 0;
  HealthNote plant_h_, mocap_h_, estimator_h_, guidance_h_, attitude_h_;
};

}  // namespace swiftlet::inproc
