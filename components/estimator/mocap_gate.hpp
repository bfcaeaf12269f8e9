#pragma once
// Rejection of mocap samples before they reach a filter.
// No DDS: Eigen and the standard library only; the node does the topics.

#include "components/estimator/estimator_params.hpp"
#include "components/estimator/estimator_types.hpp"

#include <cstdint>

namespace swiftlet::estimator {

class MocapGate {
 public:
  explicit MocapGate(const MocapGateParams& params) : params_(params) {}

  /// Classifies a sample; newest_imu_ns is the stamp of the newest IMU sample (have_imu false
  /// when there is none). Does not change the gate: call accept() for a sample that is used.
  MocapResult check(const MocapInput& m, bool have_imu, std::int64_t newest_imu_ns) const;
  /// Records a used sample as the reference for the next checks.
  void accept(const MocapInput& m);
  void reset() { have_last_ = false; }

  bool have_last() const { return have_last_; }
  std::int64_t last_stamp_ns() const { return last_stamp_ns_; }

 private:
  MocapGateParams params_;
  bool have_last_ = false;
  std::int64_t last_stamp_ns_ = 0;
  std::uint64_t last_seq_ = 0;
  Eigen::Vector3d last_p_WB_{Eigen::Vector3d::Zero()};
};

}  // namespace swiftlet::estimator
