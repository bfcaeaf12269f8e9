#include "components/estimator/outage_monitor.hpp"

namespace swiftlet::estimator {

bool OutageMonitor::on_accepted(std::int64_t stamp_ns) {
  const bool after_gap = !any_ || double(stamp_ns - last_ns_) * 1e-9 > params_.outage_s;
  if (after_gap && trusted_) {
    // The gap ended before update() saw it.
    trusted_ = false;
    ++outages_;
  }
  streak_ = after_gap ? 1 : streak_ + 1;
  any_ = true;
  last_ns_ = stamp_ns;
  if (!trusted_ && streak_ >= params_.recovery_samples) trusted_ = true;
  return after_gap;
}

void OutageMonitor::on_rejected() {
  if (!trusted_) streak_ = 0;
}

void OutageMonitor::update(std::int64_t now_ns) {
  if (trusted_ && double(now_ns - last_ns_) * 1e-9 > params_.outage_s) {
    trusted_ = false;
    streak_ = 0;
    ++outages_;
  }
}

}  // namespace swiftlet::estimator
