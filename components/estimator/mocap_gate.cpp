#include "components/estimator/mocap_gate.hpp"

#include <cmath>

namespace swiftlet::estimator {

MocapResult MocapGate::check(const MocapInput& m, bool have_imu, std::int64_t newest_imu_ns) const {
  if (!m.tracked) return MocapResult::Untracked;
  if (!m.p_WB.allFinite() || !m.q_WB.coeffs().allFinite() || std::abs(m.q_WB.squaredNorm() - 1.0) > 2e-3) {
    return MocapResult::Nan;
  }
  if (!have_imu) return MocapResult::NoImu;
  if (have_last_) {
    if (m.seq == last_seq_) return MocapResult::SeqRepeat;
    if (m.stamp_ns <= last_stamp_ns_) return MocapResult::Stale;
  }
  if (double(newest_imu_ns - m.stamp_ns) * 1e-9 > params_.max_delay_s) return MocapResult::TooLate;
  if (have_last_) {
    // The allowance grows with the time since the last good sample so that the vehicle, having
    // really moved during a gap, is never locked out.
    const double elapsed_s = double(m.stamp_ns - last_stamp_ns_) * 1e-9;
    const double allowed_m = params_.jump_gate_m + params_.jump_gate_speed_mps * elapsed_s;
    if ((m.p_WB - last_p_WB_).norm() > allowed_m) return MocapResult::Jump;
  }
  return MocapResult::Accepted;
}

void MocapGate::accept(const MocapInput& m) {
  have_last_ = true;
  last_stamp_ns_ = m.stamp_ns;
  last_seq_ = m.seq;
  last_p_WB_ = m.p_WB;
}

}  // namespace swiftlet::estimator
