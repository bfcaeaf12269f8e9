#pragma once
// Whether the position estimate is trustworthy: lost after outage_s without an accepted mocap
// sample, regained after recovery_samples consecutive accepted samples (each within outage_s of
// the one before, no rejected sample between them).
// No DDS: Eigen and the standard library only; the node does the topics.

#include "components/estimator/estimator_params.hpp"

#include <cstdint>

namespace swiftlet::estimator {

class OutageMonitor {
 public:
  explicit OutageMonitor(const OutageParams& params) : params_(params) {}

  /// An accepted sample with this stamp (ns). Returns true when it ends a gap longer than
  /// outage_s (or is the first): the filter should take its position outright.
  bool on_accepted(std::int64_t stamp_ns);
  /// A rejected sample: breaks a recovery streak in progress.
  void on_rejected();
  /// Advances to now_ns (ns, the estimate's stamp): trust ends when the newest accepted sample
  /// is older than outage_s.
  void update(std::int64_t now_ns);

  bool trusted() const { return trusted_; }
  bool any() const { return any_; }
  std::int64_t last_accepted_ns() const { return last_ns_; }
  /// Times trust was lost since construction.
  std::uint64_t outages() const { return outages_; }

 private:
  OutageParams params_;
  bool any_ = false;
  bool trusted_ = false;
  int streak_ = 0;
  std::int64_t last_ns_ = 0;
  std::uint64_t outages_ = 0;
};

}  // namespace swiftlet::estimator
