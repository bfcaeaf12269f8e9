#include "tools/inproc/inproc_flight.hpp"

#include "common/eigen_msg.hpp"
#include "common/params.hpp"
#include "common/paths.hpp"
#include "common/rotations.hpp"
#include "common/topics.hpp"
#include "components/attitude/failsafe.hpp"
#include "components/guidance/flightplan_file.hpp"
#include "components/guidance/guidance_setup.hpp"
#include "components/guidance/flightplan_msg.hpp"
#include "components/guidance/step_msgs.hpp"
#include "components/estimator/state_msg.hpp"
#include "components/mocap/pose_msg.hpp"
#include "components/plant/truth_msg.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

namespace swiftlet::inproc {
namespace {

double ns_s(std::int64_t ns) { return static_cast<double>(ns) * 1e-9; }

tools::HarnessConfig harness_config(const InprocComponents& c, const vehicle::VehicleParams& vehicle) {
  tools::HarnessConfig h;
  h.vehicle = vehicle;
  h.imu = c.plant.imu;
  h.indi = c.attitude.indi;
  h.control_rate_hz = c.plant.rate_hz;
  h.plant_substeps = c.plant.substeps;
  h.p_start_WB = c.plant.p_WB_initial;
  h.yaw_start_rad = c.plant.yaw_initial_deg * M_PI / 180.0;
  h.start_hovering = false;  // as the plant node starts: at rest, rotors stopped
  return h;
}

}  // namespace

InprocFlight::InprocFlight(const InprocComponents& c, const vehicle::VehicleParams& vehicle, InprocRecorder& recorder)
    : c_(c),
      vehicle_(vehicle),
      rec_(recorder),
      harness_(harness_config(c, vehicle)),
      mocap_(c.mocap.mocap),
      estimator_(c.estimator.estimator, estimator::VehicleModel::of(vehicle, c.estimator.model)),
      supervisor_(guidance::supervisor_params(c.guidance)),
      period_ns_(std::llround(1e9 / c.plant.rate_hz)) {
  if (!c.guidance.flightplan_file.empty()) {
    const std::string file = c.guidance.flightplan_file;
    if (const auto check = supervisor_.offer_plan(guidance::load_flightplan(resolve_deploy_path(file))); !check.ok()) {
      throw params::ParamError(file + ": refused: " + check.message);
    }
  }
  poses_.reserve(8);
}

void InprocFlight::step() {
  harness_.step_commanded([this](const tools::HarnessTick& t) { return tick(t); });
}

// The harness's tick k holds the plant after k periods; its samples are stamped k + 1 periods,
// so that no stamp is 0 (an origin_ns of 0 means "none").
Eigen::Vector4d InprocFlight::tick(const tools::HarnessTick& t) {
  now_ns_ = (t.index + 1) * period_ns_;
  publish_truth(t);
  mocap_tick();
  estimator_tick(t.imu);
  guidance_tick();
  const std::optional<msg::MotorCommand> cmd = attitude_tick(t.imu);
  if (now_ns_ >= next_health_ns_) {
    publish_health();
    next_health_ns_ = now_ns_ + 500'000'000;  // 2 Hz, the launcher's --health-rate default
  }
  return plant_command(cmd);
}

void InprocFlight::publish_truth(const tools::HarnessTick& t) {
  truth_ = plant::truth_msg(harness_.plant(), now_ns_);
  truth_.seq(truth_seq_++);
  rec_.add(topics::kTruth.name, truth_, now_ns_);

  imu_msg_.seq(imu_seq_++);
  imu_msg_.stamp_ns(static_cast<std::uint64_t>(now_ns_));
  imu_msg_.w_WB_B(to_array(t.imu.w_WB_B));
  imu_msg_.f_B(to_array(t.imu.f_B));
  rec_.add(topics::kImu.name, imu_msg_, now_ns_);
}

void InprocFlight::mocap_tick() {
  mocap_.add_truth(mocap::TruthPose{now_ns_, to_eigen(truth_.p_WB()), to_quat(truth_.q_WB()).normalized()});
  poses_.clear();
  for (const mocap::PoseSample& s : mocap_.release(now_ns_)) {
    msg::MocapPose m = mocap::pose_msg(s);
    m.seq(pose_seq_++);
    rec_.add(topics::kMocapPose.name, m, now_ns_);
    poses_.push_back(m);
  }
  const mocap::MocapStats& st = mocap_.stats();
  if (st.dropout > mocap_counted_.dropout) mocap_h_.drop(topics::kMocapPose.name, "dropout", st.dropout - mocap_counted_.dropout);
  if (st.outage > mocap_counted_.outage) mocap_h_.drop(topics::kMocapPose.name, "outage", st.outage - mocap_counted_.outage);
  mocap_counted_ = st;
  mocap_h_.set(st.untracked > 0 ? msg::HEALTH_DEGRADED : msg::HEALTH_OK, st.untracked > 0 ? "samples untracked" : "publishing");
}

void InprocFlight::estimator_tick(const sim::ImuSample& imu) {
  using estimator::ImuResult;
  using estimator::MocapResult;
  const ImuResult r = estimator_.add_imu(estimator::ImuInput{now_ns_, imu.w_WB_B, imu.f_B});
  const bool new_imu = r != ImuResult::Nan && r != ImuResult::Stale;
  if (r == ImuResult::Nan || r == ImuResult::Stale || r == ImuResult::Clamped) estimator_h_.drop(topics::kImu.name, to_string(r));
  for (const msg::MocapPose& p : poses_) {
    const MocapResult m = estimator_.add_mocap(
        estimator::MocapInput{static_cast<std::int64_t>(p.stamp_ns()), p.seq(), to_eigen(p.p_WB()), to_quat(p.q_WB()), p.tracked()});
    if (m != MocapResult::Accepted) estimator_h_.drop(topics::kMocapPose.name, to_string(m));
  }
  if (!estimator_.initialized()) {
    estimator_h_.set(msg::HEALTH_STARTING, "waiting for mocap/pose");
    return;
  }
  const estimator::Estimate e = estimator_.estimate();
  estimator_h_.set(e.position_trusted ? msg::HEALTH_OK : msg::HEALTH_DEGRADED,
                   e.position_trusted ? "estimating" : "position not trusted");
  if (!new_imu) return;
  msg::StateEstimate out = estimator::state_msg(e, c_.estimator_name, c_.estimator.ownership_strength);
  out.seq(state_seq_++);
  rec_.add(topics::kState.name, out, now_ns_);
  estimate_ = std::move(out);
}

std::string InprocFlight::offer_flightplan(const guidance::Flightplan& plan) {
  msg::Flightplan m = guidance::to_msg(plan);
  m.seq(plan_seq_++);
  m.stamp_ns(static_cast<std::uint64_t>(now_ns_));
  rec_.add(topics::kFlightplan.name, m, now_ns_);
  const guidance::PlanCheck check = supervisor_.offer_plan(plan);
  if (check.ok()) return "";
  guidance_h_.drop(topics::kFlightplan.name, std::string(to_string(check.rule)));
  return check.message;
}

void InprocFlight::set_mocap(const std::string& assignment) {
  c_.mocap = mocap_after_set(c_.mocap, assignment);
  mocap_.set_params(c_.mocap.mocap);
}

void InprocFlight::guidance_tick() {
  setpoint_msg_.reset();
  if (!estimate_) {
    guidance_h_.set(msg::HEALTH_STARTING, "waiting for estimator/state");
    return;
  }
  const auto t_start = std::chrono::steady_clock::now();
  const guidance::Step step = supervisor_.step(now_ns_, guidance::supervised_estimate(*estimate_), std::nullopt);
  const auto solve_ns = std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::steady_clock::now() - t_start);
  using guidance::StepResult;
  switch (step.result) {
    case StepResult::Stale: guidance_h_.set(msg::HEALTH_DEGRADED, "estimator/state stale: no setpoints"); return;
    case StepResult::Repeated: return;
    case StepResult::InvalidState: guidance_h_.drop(topics::kState.name, "nan"); return;
    case StepResult::WaitingForPlan: guidance_h_.set(msg::HEALTH_STARTING, "waiting for mission/flightplan"); return;
    case StepResult::Command: break;
  }
  publish_guidance(step, solve_ns.count());
  switch (step.supervision) {
    case guidance::Supervision::Landing: guidance_h_.set(msg::HEALTH_FAILSAFE, "estimate not trusted: landing"); break;
    case guidance::Supervision::Holding: guidance_h_.set(msg::HEALTH_FAILSAFE, "estimate not trusted: holding position"); break;
    case guidance::Supervision::GeofenceHold:
      guidance_h_.set(msg::HEALTH_FAILSAFE, "geofence: braked to hold inside the fence");
      break;
    case guidance::Supervision::Flying: guidance_h_.set(msg::HEALTH_OK, "flying"); break;
  }
}

// As the guidance node publishes its setpoint and status.
void InprocFlight::publish_guidance(const guidance::Step& step, std::int64_t solve_ns) {
  const msg::StateEstimate& state = *estimate_;
  msg::AttitudeSetpoint sp = guidance::setpoint_msg(step, now_ns_, state.origin_ns(), c_.guidance_name,
                                                    static_cast<std::uint32_t>(c_.guidance.vehicle_id),
                                                    c_.guidance.ownership_strength);
  sp.seq(setpoint_seq_++);
  rec_.add(topics::kAttitudeSetpoint.name, sp, now_ns_);
  setpoint_msg_ = std::move(sp);

  msg::GuidanceStatus st = guidance::status_msg(step, *supervisor_.mission(), state, c_.guidance_name, solve_ns, {});
  st.seq(status_seq_++);
  rec_.add(topics::kGuidanceStatus.name, st, now_ns_);
  status_ = std::move(st);
}

// As the attitude node takes guidance/attitude_setpoint: checked, then flown.
void InprocFlight::take_setpoint() {
  if (!setpoint_msg_) return;
  const msg::AttitudeSetpoint& s = *setpoint_msg_;
  if (!all_finite(s.q_WB()) || !std::isfinite(s.thrust_n())) {
    attitude_h_.drop(topics::kAttitudeSetpoint.name, "nan");
    return;
  }
  if (!is_unit_quaternion(s.q_WB()) || s.thrust_n() < 0.0 || s.thrust_n() > vehicle_.max_collective_thrust_n()) {
    attitude_h_.drop(topics::kAttitudeSetpoint.name, "out-of-range");
    return;
  }
  setpoint_owner_ = s.writer().to_string();
  setpoint_.q_sp_WB = to_quat(s.q_WB()).normalized();
  setpoint_.thrust_n = s.thrust_n();
  setpoint_.w_ff_WB_B = all_finite(s.w_WB_B_ff()) ? to_eigen(s.w_WB_B_ff()) : Eigen::Vector3d::Zero();
  setpoint_origin_ns_ = s.origin_ns();
  last_setpoint_ns_ = now_ns_;
}

bool InprocFlight::read_attitude(Eigen::Quaterniond& q_WB, std::uint64_t& origin_ns, std::int64_t& stamp_ns, double& vz_mps) {
  std::array<double, 4> q{};
  if (c_.attitude.attitude_source == "truth") {
    q = truth_.q_WB();
    stamp_ns = static_cast<std::int64_t>(truth_.stamp_ns());
    origin_ns = 0;
    vz_mps = truth_.v_WB_W()[2];
  } else {
    if (!estimate_) return false;
    q = estimate_->q_WB();
    stamp_ns = static_cast<std::int64_t>(estimate_->stamp_ns());
    origin_ns = estimate_->origin_ns();
    vz_mps = estimate_->v_WB_W()[2];
  }
  if (!is_unit_quaternion(q)) {
    attitude_h_.drop(c_.attitude.attitude_source == "truth" ? topics::kTruth.name : topics::kState.name, "bad-quaternion");
    return false;
  }
  q_WB = to_quat(q).normalized();
  return true;
}

// As the attitude node's tick on a new gyro sample (one per plant tick: the resolve of a newer
// setpoint between gyro samples never arises).
std::optional<msg::MotorCommand> InprocFlight::attitude_tick(const sim::ImuSample& imu) {
  const attitude::AttitudeNodeParams& p = c_.attitude;
  take_setpoint();
  Eigen::Quaterniond q_WB;
  std::uint64_t state_origin_ns = 0;
  std::int64_t attitude_stamp_ns = 0;
  double vz_mps = std::nan("");
  if (!read_attitude(q_WB, state_origin_ns, attitude_stamp_ns, vz_mps)) {
    attitude_h_.set(msg::HEALTH_STARTING, "waiting for a usable attitude");
    return std::nullopt;
  }
  if (ns_s(now_ns_ - std::min(now_ns_, attitude_stamp_ns)) > p.input_timeout_s) {
    attitude_h_.set(msg::HEALTH_DEGRADED, "sensor inputs stale: holding the last command");
    return std::nullopt;
  }
  const double dt_s = last_imu_ns_ < 0 ? 1.0 / p.loop.rate_hz : ns_s(now_ns_ - last_imu_ns_);
  last_imu_ns_ = now_ns_;
  attitude::IndiController& indi = harness_.indi();
  msg::MotorCommand cmd;
  cmd.seq(cmd_seq_++);
  cmd.stamp_ns(static_cast<std::uint64_t>(now_ns_));
  if (last_setpoint_ns_ < 0) {
    indi.reset();  // never commanded: rotors idle, INDI in step with the idle actuator state
    cmd.rotor_speed_radps(to_array(indi.actuator_estimate_radps()));
    cmd.failsafe(false);
    attitude_h_.set(msg::HEALTH_STARTING, "idle: waiting for guidance/attitude_setpoint");
  } else {
    const double setpoint_age_s = ns_s(now_ns_ - last_setpoint_ns_);
    const bool stale = setpoint_age_s > p.setpoint_timeout_s;
    const double stale_s = setpoint_age_s - p.setpoint_timeout_s;
    attitude::AttitudeSetpoint sp = setpoint_;
    if (stale) {
      const double cos_tilt = (q_WB * Eigen::Vector3d::UnitZ()).z();
      sp = attitude::level_hover_setpoint(
          q_WB, attitude::failsafe_thrust_n(p.failsafe, stale_s, vehicle_.mass_kg, vehicle_.gravity_mps2, vz_mps, cos_tilt,
                                            vehicle_.drag_coefficient_kgps));
    }
    const attitude::IndiOutput out = indi.update(sp, imu.w_WB_B, q_WB, dt_s);
    cmd.rotor_speed_radps(to_array(out.rotor_speed_cmd_radps));
    cmd.origin_ns(std::max(stale ? 0 : setpoint_origin_ns_, state_origin_ns));
    cmd.failsafe(stale);
    attitude_h_.set(stale ? msg::HEALTH_FAILSAFE : msg::HEALTH_OK, stale ? "setpoints stale: level failsafe" : "tracking");
  }
  cmd.setpoint_writer(setpoint_owner_);
  rec_.add(topics::kMotorCommand.name, cmd, now_ns_);
  return cmd;
}

// As the plant node takes attitude/motor_command: checked, and idle after motor_timeout_s.
Eigen::Vector4d InprocFlight::plant_command(const std::optional<msg::MotorCommand>& cmd) {
  if (cmd) {
    const double max = harness_.plant().params().rotor_speed_max_radps;
    const auto& w = cmd->rotor_speed_radps();
    if (!all_finite(w)) {
      plant_h_.drop(topics::kMotorCommand.name, "nan");
    } else if (std::any_of(w.begin(), w.end(), [&](double x) { return x < 0.0 || x > 1.5 * max; })) {
      plant_h_.drop(topics::kMotorCommand.name, "out-of-range");
    } else {
      plant_cmd_radps_ = to_eigen(w);
      last_cmd_ns_ = now_ns_;
    }
  }
  if (last_cmd_ns_ < 0 || ns_s(now_ns_ - last_cmd_ns_) > c_.plant.motor_timeout_s) {
    plant_h_.set(last_cmd_ns_ < 0 ? msg::HEALTH_STARTING : msg::HEALTH_DEGRADED,
                 last_cmd_ns_ < 0 ? "waiting for attitude/motor_command" : "motor commands timed out: rotors idle");
    return Eigen::Vector4d::Zero();
  }
  plant_h_.set(msg::HEALTH_OK, "flying");
  return plant_cmd_radps_;
}

void InprocFlight::publish_health() {
  health(c_.plant_name, plant_h_, plant_hseq_);
  health(c_.mocap_name, mocap_h_, mocap_hseq_);
  health(c_.estimator_name, estimator_h_, estimator_hseq_);
  health(c_.guidance_name, guidance_h_, guidance_hseq_);
  health(c_.attitude_name, attitude_h_, attitude_hseq_);
}

void InprocFlight::health(const std::string& name, HealthNote& note, std::uint64_t& seq) {
  msg::Health h;
  h.seq(seq++);
  h.stamp_ns(static_cast<std::uint64_t>(now_ns_));
  h.name(name.substr(0, 31));
  h.state(note.state);
  h.detail(note.detail);
  for (const auto& [key, count] : note.drops) {
    if (h.drops().size() >= 32) break;
    msg::DropCount d;
    d.topic(key.first.substr(0, 47));
    d.reason(key.second.substr(0, 23));
    d.count(count);
    h.drops().push_back(d);
  }
  rec_.add(topics::health(name), h, now_ns_);
}

}  // namespace swiftlet::inproc
