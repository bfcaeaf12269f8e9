#pragma once
// The launch's event log (flightplan, faults, exits, the end): kept for the recording's events
// table and shown on stderr as they happen. Thread-safe: the supervisor's watchdog adds to it.
// It records events and decides nothing about the run.

#include "common/executor.hpp"
#include "components/recorder/recording.hpp"

#include <cstdint>
#include <iostream>
#include <mutex>
#include <string>
#include <vector>

namespace swiftlet::launch {

class RunEvents {
 public:
  explicit RunEvents(bool quiet) : quiet_(quiet) {}

  /// Events from now on are stamped executor.now_ns() - t_start_ns; before, and after
  /// stop_clock(), at 0.
  void start_clock(const Executor* executor, std::int64_t t_start_ns) {
    std::lock_guard lock(mutex_);
    executor_ = executor;
    t_start_ns_ = t_start_ns;
  }
  void stop_clock() {
    std::lock_guard lock(mutex_);
    executor_ = nullptr;
  }

  /// An event at the flight time now, shown unless quiet.
  void add(const std::string& kind, const std::string& detail) {
    std::lock_guard lock(mutex_);
    const std::int64_t t = executor_ ? executor_->now_ns() - t_start_ns_ : 0;
    events_.push_back({t, kind, detail});
    if (!quiet_) std::cerr << "\rlaunch: " << kind << ": " << detail << "\033[K\n";
  }
  /// An event at t 0 that is not shown (the caller reports it another way).
  void note(const std::string& kind, const std::string& detail) {
    std::lock_guard lock(mutex_);
    events_.push_back({0, kind, detail});
  }

  std::vector<recorder::Recording::Event> all() const {
    std::lock_guard lock(mutex_);
    return events_;
  }

 private:
  const bool quiet_;
  mutable std::mutex mutex_;
  const Executor* executor_ = nullptr;
  std::int64_t t_start_ns_ = 0;
  std::vector<recorder::Recording::Event> events_;
};

}  // namespace swiftlet::launch
