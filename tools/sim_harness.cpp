#include "tools/sim_harness.hpp"

#include <algorithm>
#include <cmath>

namespace swiftlet::tools {

SimHarness::SimHarness(const HarnessConfig& config)
    : config_(config),
      dt_s_(1.0 / config.control_rate_hz),
      substeps_(std::max(config.plant_substeps, 1)),
      period_ns_(std::llround(1e9 / config.control_rate_hz)),
      plant_(config.vehicle),
      imu_(config.imu),
      indi_(config.indi, config.vehicle) {
  sim::PlantState s;
  s.p_WB = config.p_start_WB;
  s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(config.yaw_start_rad, Eigen::Vector3d::UnitZ()));
  if (config.start_hovering) {
    s.rotor_speed_radps.setConstant(config.vehicle.hover_rotor_speed_radps());
    plant_.reset(s);
    indi_.reset(s.rotor_speed_radps);
  } else {
    plant_.reset(s);
    indi_.reset();
  }
}

void SimHarness::add_estimation(const EstimationConfig& config) {
  estimation_ = std::make_unique<Estimation>(
      Estimation{mocap::MocapSource(config.mocap),
                 estimator::StateEstimator(config.estimator, estimator::VehicleModel::of(config_.vehicle))});
}

void SimHarness::estimate(const sim::ImuSample& imu) {
  Estimation& e = *estimation_;
  const std::int64_t t_ns = ticks_ * period_ns_;
  const sim::PlantState& x = plant_.state();
  e.estimator.add_imu(estimator::ImuInput{t_ns, imu.w_WB_B, imu.f_B});
  e.mocap.add_truth(mocap::TruthPose{t_ns, x.p_WB, x.q_WB});
  for (const mocap::PoseSample& ps : e.mocap.release(t_ns)) {
    ++e.delivered;
    const auto r = e.estimator.add_mocap(estimator::MocapInput{ps.stamp_ns, e.seq++, ps.p_WB, ps.q_WB, ps.tracked});
    if (r == estimator::MocapResult::Accepted) ++e.accepted;
  }
}

}  // namespace swiftlet::tools
