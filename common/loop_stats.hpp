#pragma once
// A loop's achieved rate and jitter, from the times its body started. Standard library only: no
// clock of its own (the executor passes the times), no DDS.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace swiftlet {

/// One loop's rate and jitter over a reporting window.
struct LoopReport {
  std::string name;
  double target_hz = 0.0;         // Hz; 0 for event-driven loops
  double achieved_hz = 0.0;       // Hz over the window
  double period_error_p99_us = 0.0;  // us, p99 of |period - 1/target|
  std::uint64_t runs = 0;         // runs since start
  std::uint64_t overruns = 0;     // ticks skipped because the loop ran late by a period or more
};

/// Collects the start times of one loop and summarizes them per window. Not thread-safe: used
/// only by whoever runs the loop's body, one at a time (the executor serializes them).
class LoopStats {
 public:
  LoopStats(std::string name, double target_hz) : report_{std::move(name), target_hz} {
    periods_ns_.reserve(4096);
  }

  void record_start(std::int64_t t_mono_ns) {
    if (last_ns_ >= 0 && periods_ns_.size() < periods_ns_.capacity()) periods_ns_.push_back(t_mono_ns - last_ns_);
    if (window_start_ns_ < 0) window_start_ns_ = t_mono_ns;
    last_ns_ = t_mono_ns;
    ++window_runs_;
    ++report_.runs;
  }
  void record_overrun(std::uint64_t skipped) { report_.overruns += skipped; }

  /// Summarizes the window ending at t_mono_ns and starts a new one.
  LoopReport take(std::int64_t t_mono_ns) {
    const double window_s = window_start_ns_ < 0 ? 0.0 : double(t_mono_ns - window_start_ns_) * 1e-9;
    report_.achieved_hz = window_s > 0.0 ? double(window_runs_) / window_s : 0.0;
    report_.period_error_p99_us = 0.0;
    if (report_.target_hz > 0.0 && !periods_ns_.empty()) {
      const double nominal_ns = 1e9 / report_.target_hz;
      std::vector<double> err(periods_ns_.size());
      for (std::size_t i = 0; i < err.size(); ++i) err[i] = std::abs(double(periods_ns_[i]) - nominal_ns);
      const auto k = static_cast<std::size_t>(std::ceil(0.99 * double(err.size()))) - 1;
      std::nth_element(err.begin(), err.begin() + static_cast<std::ptrdiff_t>(k), err.end());
      report_.period_error_p99_us = err[k] * 1e-3;
    }
    periods_ns_.clear();
    window_runs_ = 0;
    window_start_ns_ = t_mono_ns;
    return report_;
  }

 private:
  LoopReport report_;
  std::vector<std::int64_t> periods_ns_;
  std::int64_t last_ns_ = -1;
  std::int64_t window_start_ns_ = -1;
  std::uint64_t window_runs_ = 0;
};

}  // namespace swiftlet
