// The plant process: integrates the vehicle under the latest motor command and publishes
// sim/truth and sensors/imu every tick.

#include "components/entries.hpp"
#include "common/component.hpp"
#include "common/eigen_msg.hpp"
#include "common/paths.hpp"
#include "sim/imu.hpp"
#include "sim/plant.hpp"
#include "components/plant/plant_node_params.hpp"
#include "components/plant/truth_msg.hpp"
#include "vehicle/vehicle_file.hpp"

#include <cmath>

namespace swiftlet::sim {
namespace {

class PlantNode {
 public:
  PlantNode(ComponentContext& ctx, const PlantNodeParams& p) : ctx_(ctx), p_(p), plant_(load_vehicle(p)), imu_(p.imu) {
    PlantState s;
    s.p_WB = p.p_WB_initial;
    s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(p.yaw_initial_deg * M_PI / 180.0, Eigen::Vector3d::UnitZ()));
    plant_.reset(s);
    dt_s_ = 1.0 / p.rate_hz;
    truth_pub_ = ctx.node.publisher(topics::kTruth);
    imu_pub_ = ctx.node.publisher(topics::kImu);
    cmd_sub_ = ctx.node.subscriber(topics::kMotorCommand);
    ctx.executor.add_periodic("plant", p.rate_hz, [this](std::int64_t t) { tick(t); });
    ctx.log->info("{}", vehicle::summary(p.vehicle_file, plant_.params()));
  }

 private:
  static VehicleParams load_vehicle(const PlantNodeParams& p) {
    return vehicle::load_vehicle_file(resolve_deploy_path(p.vehicle_file));
  }

  void take_commands(std::int64_t now_ns) {
    const double max = plant_.params().rotor_speed_max_radps;
    cmd_sub_->drain([&](const msg::MotorCommand& c) {
      if (!all_finite(c.rotor_speed_radps())) {
        ctx_.node.drops().add(topics::kMotorCommand, "nan");
        return;
      }
      for (double w : c.rotor_speed_radps()) {
        if (w < 0.0 || w > 1.5 * max) {
          ctx_.node.drops().add(topics::kMotorCommand, "out-of-range");
          return;
        }
      }
      cmd_radps_ = to_eigen(c.rotor_speed_radps());
      last_cmd_ns_ = now_ns;
    });
    const bool timed_out = last_cmd_ns_ < 0 || double(now_ns - last_cmd_ns_) * 1e-9 > p_.motor_timeout_s;
    if (timed_out) {
      cmd_radps_.setZero();
      ctx_.health.set(last_cmd_ns_ < 0 ? msg::HEALTH_STARTING : msg::HEALTH_DEGRADED,
                      last_cmd_ns_ < 0 ? "waiting for attitude/motor_command" : "motor commands timed out: rotors idle");
    } else {
      ctx_.health.set(msg::HEALTH_OK, "flying");
    }
  }

  void tick(std::int64_t stamp_ns) {
    take_commands(stamp_ns);
    for (int i = 0; i < p_.substeps; ++i) plant_.step(dt_s_ / p_.substeps, cmd_radps_);
    msg::GroundTruth truth = plant::truth_msg(plant_, stamp_ns);
    truth_pub_->publish(truth);

    const ImuSample m = imu_.sample(plant_, dt_s_);
    msg::ImuSample imu;
    imu.stamp_ns(static_cast<std::uint64_t>(stamp_ns));
    imu.w_WB_B(to_array(m.w_WB_B));
    imu.f_B(to_array(m.f_B));
    imu_pub_->publish(imu);
  }

  ComponentContext& ctx_;
  PlantNodeParams p_;
  Plant plant_;
  Imu imu_;
  double dt_s_ = 0.0;
  Eigen::Vector4d cmd_radps_{Eigen::Vector4d::Zero()};
  std::int64_t last_cmd_ns_ = -1;
  std::unique_ptr<Publisher<msg::GroundTruth>> truth_pub_;
  std::unique_ptr<Publisher<msg::ImuSample>> imu_pub_;
  std::unique_ptr<Subscriber<msg::MotorCommand>> cmd_sub_;
};

}  // namespace
}  // namespace swiftlet::sim

namespace swiftlet {

int plant_main(int argc, char** argv, Hosted* hosted) {
  return component_main<sim::PlantNode, sim::PlantNodeParams>(argc, argv, hosted, "plant",
                                                              "swiftlet plant simulator");
}

}  // namespace swiftlet
