#pragma once
// Loops. Component code registers its loops on an Executor and never reads a clock itself, so the
// same code runs in real time (RealTimeExecutor) and, later, stepped by the lockstep clock.

#include "common/loop_stats.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace swiftlet {

/// A loop body; stamp_ns is the time of this run on the stamp clock (sim time in lockstep, the
/// system clock in real time).
using LoopFn = std::function<void(std::int64_t stamp_ns)>;

class Executor {
 public:
  virtual ~Executor() = default;
  /// Runs fn at rate_hz, first at the first tick after spin() starts.
  virtual void add_periodic(const std::string& name, double rate_hz, LoopFn fn) = 0;
  /// Runs loops until stop(); returns after the current loop body finishes.
  virtual void spin() = 0;
  /// Safe from any thread and from a signal-watching thread.
  virtual void stop() = 0;
  virtual bool stopped() const = 0;
  /// The stamp clock, ns.
  virtual std::int64_t now_ns() const = 0;
  /// Rate and jitter of every loop since the previous call (call from a loop body).
  virtual std::vector<LoopReport> take_loop_reports() = 0;
};

/// Loops on CLOCK_MONOTONIC at absolute deadlines (no drift); a loop that falls a period or more
/// behind skips the missed ticks, counted as overruns, instead of bursting to catch up.
class RealTimeExecutor final : public Executor {
 public:
  void add_periodic(const std::string& name, double rate_hz, LoopFn fn) override;
  void spin() override;
  void stop() override;
  bool stopped() const override { return stop_.load(); }
  std::int64_t now_ns() const override;
  std::vector<LoopReport> take_loop_reports() override;

 private:
  struct Loop {
    LoopFn fn;
    std::int64_t period_ns;
    std::int64_t next_ns;
    LoopStats stats;
  };
  std::vector<Loop> loops_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;
  std::condition_variable wake_;
};

}  // namespace swiftlet
