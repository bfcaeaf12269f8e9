// The attitude process: copies the newest IMU sample, attitude and setpoint in, computes dt from
// IMU stamps, runs INDI and publishes attitude/motor_command. Stale setpoints: level at hover.
// A setpoint made from a newer mocap sample than the last command's is flown at once, solved
// again on the last gyro sample (IndiController::resolve), so a position correction does not
// wait for the next gyro sample.

#include "components/entries.hpp"
#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/ownership_arbiter.hpp"
#include "common/paths.hpp"
#include "common/time.hpp"
#include "components/attitude/attitude_node_params.hpp"
#include "components/attitude/indi_controller.hpp"
#include "vehicle/vehicle_file.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::attitude {
namespace {

class AttitudeNode {
 public:
  AttitudeNode(ComponentContext& ctx, const AttitudeNodeParams& p)
      : ctx_(ctx),
        p_(p),
        vehicle_(vehicle::load_vehicle_file(resolve_deploy_path(p.vehicle_file))),
        indi_(p.indi, vehicle_),
        arbiter_(s_to_ns(p.loop.ownership_lease_s)),
        state_arbiter_(s_to_ns(p.loop.ownership_lease_s)) {
    indi_.reset();
    imu_sub_ = ctx.node.subscriber(topics::kImu);
    setpoint_sub_ = ctx.node.subscriber(topics::kAttitudeSetpoint);
    if (p.attitude_source == "truth") {
      truth_sub_ = ctx.node.subscriber(topics::kTruth);
    } else {
      state_sub_ = ctx.node.subscriber(topics::kState);
    }
    cmd_pub_ = ctx.node.publisher(topics::kMotorCommand);
    const LoopTrigger wake = add_loop(ctx.executor, "attitude", p.loop, [this](std::int64_t t) { tick(t); });
    if (p.loop.event()) {
      // tick() acts once per gyro sample, and once more for a setpoint made from a new mocap
      // sample. With the attitude from the estimator, the estimate made from an IMU sample
      // arrives just after that sample, so it is the event: running on the IMU sample would fly
      // every cycle on the previous estimate, one IMU period late.
      if (state_sub_) {
        state_sub_->on_sample([wake](const msg::StateEstimate&) { wake.fire(); });
      } else {
        imu_sub_->on_sample([wake](const msg::ImuSample&) { wake.fire(); });
      }
      setpoint_sub_->on_sample([wake](const msg::AttitudeSetpoint&) { wake.fire(); });
    }
    ctx.log->info("{}; INDI effectiveness_scale {}, max tilt {} deg, G1 roll {:.5g} pitch {:.5g} yaw {:.5g} "
                  "rad/s^2 per rad/s (rotor 0)",
                  vehicle::summary(p.vehicle_file, vehicle_), p.indi.effectiveness_scale, indi_.params().max_tilt_deg,
                  indi_.params().g1_roll[0], indi_.params().g1_pitch[0], indi_.params().g1_yaw[0]);
    ctx.log->info("INDI at {} Hz, attitude from {}, setpoint timeout {} s", p.loop.rate_hz, p.attitude_source,
                  p.setpoint_timeout_s);
  }

 private:

  // The newest attitude (of the estimator that owns estimator/state) and the mocap stamp it
  // depends on, if it is usable.
  bool read_attitude(std::int64_t now_ns, Eigen::Quaterniond& q_WB, std::uint64_t& origin_ns, std::int64_t& stamp_ns) {
    std::array<double, 4> q{};
    if (truth_sub_) {
      const auto s = truth_sub_->latest();
      if (!s) return false;
      q = s->q_WB();
      stamp_ns = static_cast<std::int64_t>(s->stamp_ns());
      origin_ns = 0;
      vz_mps_ = s->v_WB_W()[2];
    } else {
      state_sub_->drain(
          [&](const msg::StateEstimate& e) { state_arbiter_.offer(e.writer().to_string(), e.strength(), now_ns, e); });
      const auto owner = state_arbiter_.owner(now_ns);
      if (!owner) return false;
      const msg::StateEstimate* s = &state_arbiter_.heard(*owner).sample;
      q = s->q_WB();
      stamp_ns = static_cast<std::int64_t>(s->stamp_ns());
      origin_ns = s->origin_ns();
      vz_mps_ = s->v_WB_W()[2];
    }
    if (!is_unit_quaternion(q)) {
      if (stamp_ns != last_bad_attitude_ns_) {
        ctx_.node.drops().add(truth_sub_ ? topics::kTruth.name : topics::kState.name, "bad-quaternion");
        last_bad_attitude_ns_ = stamp_ns;
      }
      return false;
    }
    q_WB = to_quat(q).normalized();
    return true;
  }

  void take_setpoints(std::int64_t now_ns) {
    const double max_thrust = vehicle_.max_collective_thrust_n();
    setpoint_sub_->drain([&](const msg::AttitudeSetpoint& s) {
      if (!all_finite(s.q_WB()) || !std::isfinite(s.thrust_n())) {
        ctx_.node.drops().add(topics::kAttitudeSetpoint, "nan");
        return;
      }
      if (!is_unit_quaternion(s.q_WB()) || s.thrust_n() < 0.0 || s.thrust_n() > max_thrust) {
        ctx_.node.drops().add(topics::kAttitudeSetpoint, "out-of-range");
        return;
      }
      arbiter_.offer(s.writer().to_string(), s.strength(), now_ns, s);
    });
    const auto owner = arbiter_.owner(now_ns);
    if (!owner) return;
    if (*owner != owner_) {
      ctx_.log->info("{}: following {} (strength {}){}", topics::kAttitudeSetpoint.name, *owner, arbiter_.heard(*owner).strength,
                     owner_.empty() ? "" : ", was " + owner_);
      owner_ = *owner;
    }
    const auto& heard = arbiter_.heard(*owner);
    const msg::AttitudeSetpoint& s = heard.sample;
    setpoint_.q_sp_WB = to_quat(s.q_WB()).normalized();
    setpoint_.thrust_n = s.thrust_n();
    setpoint_.w_ff_WB_B = all_finite(s.w_WB_B_ff()) ? to_eigen(s.w_WB_B_ff()) : Eigen::Vector3d::Zero();
    setpoint_origin_ns_ = s.origin_ns();
    last_setpoint_ns_ = heard.t_ns;
  }

  // A setpoint made from a newer mocap sample than the last command's, between two gyro
  // samples: worth a command now rather than at the next gyro sample.
  bool newer_setpoint(std::int64_t now_ns) const {
    return indi_.has_step() && setpoint_origin_ns_ > commanded_origin_ns_ &&
           ns_to_s(now_ns - last_setpoint_ns_) <= p_.setpoint_timeout_s;
  }

  void tick(std::int64_t now_ns) {
    take_setpoints(now_ns);
    const auto imu = imu_sub_->latest();
    Eigen::Quaterniond q_WB;
    std::uint64_t state_origin_ns = 0;
    std::int64_t attitude_stamp_ns = 0;
    const bool have_attitude = read_attitude(now_ns, q_WB, state_origin_ns, attitude_stamp_ns);
    if (!imu || !have_attitude) {
      ctx_.health.set(msg::HEALTH_STARTING, !imu ? "waiting for sensors/imu" : "waiting for a usable attitude");
      return;
    }
    const auto imu_stamp = static_cast<std::int64_t>(imu->stamp_ns());
    const bool new_gyro = imu_stamp != last_imu_ns_;
    if (!new_gyro && !newer_setpoint(now_ns)) return;  // nothing new to act on
    if (new_gyro && !all_finite(imu->w_WB_B())) {
      ctx_.node.drops().add(topics::kImu, "nan");
      last_imu_ns_ = imu_stamp;
      return;
    }
    const double input_age_s = ns_to_s(now_ns - std::min(imu_stamp, attitude_stamp_ns));
    if (input_age_s > p_.input_timeout_s) {
      ctx_.health.set(msg::HEALTH_DEGRADED, "sensor inputs stale: holding the last command");
      return;
    }
    const double dt_s = last_imu_ns_ < 0 ? 1.0 / p_.loop.rate_hz : ns_to_s(imu_stamp - last_imu_ns_);
    last_imu_ns_ = imu_stamp;

    msg::MotorCommand cmd;
    cmd.stamp_ns(static_cast<std::uint64_t>(now_ns));
    if (last_setpoint_ns_ < 0) {
      // Never commanded: rotors idle, INDI kept in step with the idle actuator state.
      indi_.reset();
      cmd.rotor_speed_radps(to_array(indi_.actuator_estimate_radps()));
      cmd.failsafe(false);
      ctx_.health.set(msg::HEALTH_STARTING, "idle: waiting for guidance/attitude_setpoint");
    } else {
      const double setpoint_age_s = ns_to_s(now_ns - last_setpoint_ns_);
      const bool stale = setpoint_age_s > p_.setpoint_timeout_s;
      const double stale_s = setpoint_age_s - p_.setpoint_timeout_s;
      const bool descending = stale && stale_s >= p_.failsafe.descend_after_s;
      AttitudeSetpoint sp = setpoint_;
      if (stale) {
        const double cos_tilt = (q_WB * Eigen::Vector3d::UnitZ()).z();
        sp = level_hover_setpoint(q_WB, failsafe_thrust_n(p_.failsafe, stale_s, vehicle_.mass_kg, vehicle_.gravity_mps2,
                                                           vz_mps_, cos_tilt, vehicle_.drag_coefficient_kgps));
      }
      const Eigen::Vector3d w = to_eigen(imu->w_WB_B());
      const IndiOutput out = new_gyro ? indi_.update(sp, w, q_WB, dt_s) : indi_.resolve(sp, w, q_WB);
      cmd.rotor_speed_radps(to_array(out.rotor_speed_cmd_radps));
      cmd.origin_ns(std::max(stale ? 0 : setpoint_origin_ns_, state_origin_ns));
      cmd.failsafe(stale);
      if (!stale) commanded_origin_ns_ = setpoint_origin_ns_;
      if (descending) {
        ctx_.health.set(msg::HEALTH_FAILSAFE, "setpoints stale: level, descending");
      } else if (stale) {
        ctx_.health.set(msg::HEALTH_FAILSAFE, "setpoints stale: level at hover thrust");
      } else {
        ctx_.health.set(msg::HEALTH_OK, out.status == IndiStatus::Saturated ? "tracking (rotors saturated)" : "tracking");
      }
    }
    cmd.setpoint_writer(owner_);
    cmd_pub_->publish(cmd);
  }

  ComponentContext& ctx_;
  AttitudeNodeParams p_;
  vehicle::VehicleParams vehicle_;
  IndiController indi_;
  OwnershipArbiter<msg::AttitudeSetpoint> arbiter_;
  OwnershipArbiter<msg::StateEstimate> state_arbiter_;
  std::string owner_;  // the setpoint writer followed
  AttitudeSetpoint setpoint_;
  std::uint64_t setpoint_origin_ns_ = 0;
  std::uint64_t commanded_origin_ns_ = 0;  // setpoint_origin_ns_ of the last command that flew a setpoint
  std::int64_t last_setpoint_ns_ = -1;
  std::int64_t last_imu_ns_ = -1;
  std::int64_t last_bad_attitude_ns_ = -1;
  double vz_mps_ = std::nan("");  // m/s, NED vertical velocity of the attitude source
  std::unique_ptr<Subscriber<msg::ImuSample>> imu_sub_;
  std::unique_ptr<Subscriber<msg::AttitudeSetpoint>> setpoint_sub_;
  std::unique_ptr<Subscriber<msg::GroundTruth>> truth_sub_;
  std::unique_ptr<Subscriber<msg::StateEstimate>> state_sub_;
  std::unique_ptr<Publisher<msg::MotorCommand>> cmd_pub_;
};

}  // namespace
}  // namespace swiftlet::attitude

namespace swiftlet {

int attitude_main(int argc, char** argv, Hosted* hosted) {
  return component_main<attitude::AttitudeNode, attitude::AttitudeNodeParams>(argc, argv, hosted, "attitude",
                                                                              "swiftlet INDI attitude loop");
}

}  // namespace swiftlet
