#pragma once
// The estimator as the node and the tests use it: IMU dt from stamps (clamped), mocap samples
// gated before they reach the filter and counted by reason, and the trust flag.
// No DDS: Eigen and the standard library only; the node does the topics.

#include "components/estimator/estimator.hpp"
#include "components/estimator/mocap_gate.hpp"
#include "components/estimator/outage_monitor.hpp"

#include <array>
#include <cstdint>
#include <memory>

namespace swiftlet::estimator {

class StateEstimator {
 public:
  /// params must pass swiftlet::params::check; throws std::invalid_argument for an unknown type.
  StateEstimator(const EstimatorParams& params, const VehicleModel& model);

  /// Predicts with one IMU sample, dt from the previous sample's stamp clamped to
  /// [dt_min_s, dt_max_s]. Nan and Stale samples change nothing.
  ImuResult add_imu(const ImuInput& imu);
  /// Gates one mocap sample and, when accepted, corrects the filter at its stamp.
  MocapResult add_mocap(const MocapInput& mocap);

  Estimate estimate() const;
  /// True once a mocap sample has given the filter a position.
  bool initialized() const { return filter_->state().position_initialized; }
  /// Mocap samples that ended with result r since construction.
  std::uint64_t count(MocapResult r) const { return mocap_counts_[static_cast<std::size_t>(r)]; }
  std::uint64_t count(ImuResult r) const { return imu_counts_[static_cast<std::size_t>(r)]; }
  const OutageMonitor& outage() const { return outage_; }
  const Estimator& filter() const { return *filter_; }
  const EstimatorParams& params() const { return params_; }

 private:
  EstimatorParams params_;
  std::unique_ptr<Estimator> filter_;
  MocapGate gate_;
  OutageMonitor outage_;
  bool have_imu_ = false;
  std::int64_t last_imu_ns_ = 0;
  std::array<std::uint64_t, kMocapResultCount> mocap_counts_{};
  std::array<std::uint64_t, 5> imu_counts_{};
};

}  // namespace swiftlet::estimator
