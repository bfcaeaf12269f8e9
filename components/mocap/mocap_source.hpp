#pragma once
// An Optitrack-like pose source over a WiFi link. Truth (NED) is sampled on a fixed grid at the
// mocap rate, expressed in Optitrack's Y-up axes, made noisy there, converted once back to NED,
// and delivered after latency + jitter unless the link drops it or tracking is out.

#include "components/mocap/mocap_params.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <deque>
#include <random>
#include <vector>

namespace swiftlet::mocap {

/// The true pose of the vehicle at one instant.
struct TruthPose {
  std::int64_t stamp_ns = 0;                                 // ns, sample time
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};             // m, NED
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};   // body FRD -> world NED
};

/// One mocap sample as the vehicle receives it, already in NED.
struct PoseSample {
  std::int64_t stamp_ns = 0;        // ns, camera sample time
  std::int64_t deliver_ns = 0;      // ns, time it reaches the vehicle (stamp + latency + jitter)
  std::uint64_t index = 0;          // -, grid index of the sample since reset (gaps where lost)
  std::uint32_t rigid_body_id = 0;  // -, mocap rigid-body id
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};             // m, NED; NaN when not tracked
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};   // body FRD -> NED; NaN when not tracked
  bool tracked = true;              // false during an outage in "untracked" mode
};

/// Why a sample never reached the vehicle.
enum class LossReason {
  Dropout,  // lost on the link (independent, dropout_probability)
  Outage,   // a scheduled outage in "silent" mode
};
const char* to_string(LossReason r);

struct MocapStats {
  std::uint64_t sampled = 0;    // grid instants sampled
  std::uint64_t delivered = 0;  // samples released by release()
  std::uint64_t untracked = 0;  // samples sent with tracked = false
  std::uint64_t dropout = 0;    // lost: LossReason::Dropout
  std::uint64_t outage = 0;     // lost: LossReason::Outage
  std::uint64_t skipped = 0;    // grid instants with no truth around them (truth stream gap)
};

class MocapSource {
 public:
  /// params must pass swiftlet::params::check.
  explicit MocapSource(const MocapParams& params);

  /// Forgets all truth, pending samples and statistics; restarts the random sequence.
  void reset();

  /// Feeds one truth sample (stamps increasing; older or repeated ones are ignored and counted).
  /// Samples every grid instant in (previous truth, this truth], interpolating between the two.
  void add_truth(const TruthPose& truth);

  /// The samples due by now_ns (deliver_ns <= now_ns), oldest first. Delivery never reorders.
  std::vector<PoseSample> release(std::int64_t now_ns);

  /// Applies new settings to the samples made from now on; a new rate restarts the sample grid
  /// at the last sample instant. The seed and the outage time base stay.
  void set_params(const MocapParams& params);

  /// Samples made but not yet delivered.
  std::size_t pending() const { return queue_.size(); }
  const MocapStats& stats() const { return stats_; }
  std::uint64_t ignored_truth() const { return ignored_truth_; }
  const MocapParams& params() const { return params_; }

 private:
  std::int64_t grid_ns(std::uint64_t k) const;
  bool in_outage(std::int64_t stamp_ns) const;
  void make_sample(std::int64_t stamp_ns, const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB);

  MocapParams params_;
  std::vector<Outage> outages_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::uniform_real_distribution<double> uniform_{0.0, 1.0};
  bool have_truth_ = false;
  TruthPose last_truth_;
  std::int64_t t0_ns_ = 0;       // first truth stamp: outage time base
  std::int64_t grid_origin_ns_ = 0;  // instant of grid index 0
  std::uint64_t next_k_ = 0;     // index of the next grid instant
  std::int64_t last_deliver_ns_ = 0;
  std::deque<PoseSample> queue_;
  MocapStats stats_;
  std::uint64_t ignored_truth_ = 0;
};

}  // namespace swiftlet::mocap
