// The estimator process: predicts with every sensors/imu sample, corrects with every mocap/pose
// sample at its stamp, and publishes estimator/state once the first mocap sample has given it a
// position: for every IMU sample, and in event mode also for every accepted mocap sample.

#include "components/entries.hpp"
#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/paths.hpp"
#include "common/time.hpp"
#include "components/estimator/estimator_node_params.hpp"
#include "components/estimator/state_estimator.hpp"
#include "components/estimator/state_msg.hpp"
#include "vehicle/vehicle_file.hpp"

#include <spdlog/fmt/fmt.h>

#include <vector>

namespace swiftlet::estimator {
namespace {

VehicleModel load_model(const EstimatorNodeParams& p) {
  return VehicleModel::of(vehicle::load_vehicle_file(resolve_deploy_path(p.vehicle_file)), p.model);
}

class EstimatorNode {
 public:
  EstimatorNode(ComponentContext& ctx, const EstimatorNodeParams& p)
      : ctx_(ctx), p_(p), model_(load_model(p)), est_(p.estimator, model_) {
    imu_sub_ = ctx.node.subscriber(topics::kImu, 64);
    mocap_sub_ = ctx.node.subscriber(topics::kMocapPose, 64);
    state_pub_ = ctx.node.publisher(topics::kState, p.ownership_strength);
    const LoopTrigger wake = add_loop(ctx.executor, "estimator", p.loop, [this](std::int64_t t) { tick(t); });
    if (p.loop.event()) {
      // Both inputs wake it, and both publish an estimate: a mocap sample is folded in and the
      // corrected estimate (still stamped with the last IMU sample) goes out at once, so the
      // position loop does not wait up to an IMU period for it.
      publish_on_mocap_ = true;
      imu_sub_->on_sample([wake](const msg::ImuSample&) { wake.fire(); });
      mocap_sub_->on_sample([wake](const msg::MocapPose&) { wake.fire(); });
    }
    ctx.log->info("{}; path model mass_scale {}, drag_scale {}",
                  vehicle::summary(p.vehicle_file, vehicle::load_vehicle_file(resolve_deploy_path(p.vehicle_file))),
                  p.model.mass_scale, p.model.drag_scale);
    ctx.log->info("{} estimator, model m {} kg, Cd {} kg/s; alpha p {} v {} heading {}; gate {} m + {} m/s; outage {} s",
                  est_.filter().name(), model_.mass_kg, model_.drag_coefficient_kgps,
                  p.estimator.complementary.alpha_position, p.estimator.complementary.alpha_velocity,
                  p.estimator.complementary.attitude.alpha_heading, p.estimator.gate.jump_gate_m,
                  p.estimator.gate.jump_gate_speed_mps, p.estimator.outage.outage_s);
  }

 private:
  bool take_imu() {
    bool any = false;
    imu_sub_->drain([&](const msg::ImuSample& s) {
      const ImuResult r = est_.add_imu(ImuInput{static_cast<std::int64_t>(s.stamp_ns()), to_eigen(s.w_WB_B()), to_eigen(s.f_B())});
      if (r == ImuResult::Nan || r == ImuResult::Stale) {
        ctx_.node.drops().add(topics::kImu, to_string(r));
        return;
      }
      if (r == ImuResult::Clamped) ctx_.node.drops().add(topics::kImu, to_string(r));  // used, but flagged
      any = true;
    });
    return any;
  }

  /// Returns whether a sample was accepted.
  bool take_mocap() {
    bool any = false;
    mocap_sub_->drain([&](const msg::MocapPose& s) {
      MocapInput m;
      m.stamp_ns = static_cast<std::int64_t>(s.stamp_ns());
      m.seq = s.seq();
      m.p_WB = to_eigen(s.p_WB());
      m.q_WB = to_quat(s.q_WB());
      m.tracked = s.tracked();
      const MocapResult r = est_.add_mocap(m);
      if (r == MocapResult::Accepted) {
        ++window_accepted_;
        any = true;
      } else {
        ctx_.node.drops().add(topics::kMocapPose, to_string(r));
      }
    });
    return any;
  }

  void tick(std::int64_t now_ns) {
    // IMU first so that the history covers the stamps of the mocap samples that follow.
    const bool new_imu = take_imu();
    const bool new_mocap = take_mocap();
    update_health(now_ns);
    if (!(new_imu || (publish_on_mocap_ && new_mocap)) || !est_.initialized()) return;
    const Estimate e = est_.estimate();
    msg::StateEstimate out = state_msg(e, ctx_.node.name(), p_.ownership_strength);
    state_pub_->publish(out);
  }

  // Health: accepted mocap rate over about one second, mocap age, trust.
  void update_health(std::int64_t now_ns) {
    if (window_start_ns_ < 0) window_start_ns_ = now_ns;
    const double window_s = ns_to_s(now_ns - window_start_ns_);
    if (window_s >= 1.0) {
      mocap_rate_hz_ = double(window_accepted_) / window_s;
      window_accepted_ = 0;
      window_start_ns_ = now_ns;
    }
    if (est_.count(ImuResult::First) == 0) {
      ctx_.health.set(msg::HEALTH_STARTING, "waiting for sensors/imu");
      return;
    }
    if (!est_.initialized()) {
      ctx_.health.set(msg::HEALTH_STARTING, "waiting for mocap/pose");
      return;
    }
    const Estimate e = est_.estimate();
    const std::string detail = fmt::format("mocap {:.1f} Hz accepted, age {:.3f} s", mocap_rate_hz_, e.mocap_age_s);
    if (e.position_trusted) {
      ctx_.health.set(msg::HEALTH_OK, detail);
    } else {
      ctx_.health.set(msg::HEALTH_DEGRADED, "position not trusted: " + detail);
    }
  }

  ComponentContext& ctx_;
  EstimatorNodeParams p_;
  VehicleModel model_;
  StateEstimator est_;
  std::int64_t window_start_ns_ = -1;
  std::uint64_t window_accepted_ = 0;
  double mocap_rate_hz_ = 0.0;
  bool publish_on_mocap_ = false;  // event mode: an accepted mocap sample publishes an estimate too
  std::unique_ptr<Subscriber<msg::ImuSample>> imu_sub_;
  std::unique_ptr<Subscriber<msg::MocapPose>> mocap_sub_;
  std::unique_ptr<Publisher<msg::StateEstimate>> state_pub_;
};

}  // namespace
}  // namespace swiftlet::estimator

namespace swiftlet {

int estimator_main(int argc, char** argv, Hosted* hosted) {
  return component_main<estimator::EstimatorNode, estimator::EstimatorNodeParams>(argc, argv, hosted, "estimator",
                                                                                  "swiftlet state estimator (complementary filter)");
}

}  // namespace swiftlet
