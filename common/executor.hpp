#pragma once
// Loops. Component code registers its loops on an Executor and never reads a clock itself, so the
// same code runs in real time (RealTimeExecutor) and stepped by the lockstep clock. A loop is
// periodic (add_periodic) or triggered (add_triggered: run on input arrival, with a periodic
// fallback); either way one body runs at a time, so component state needs no locks.

#include "common/loop_stats.hpp"

#include <atomic>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace swiftlet {

/// A loop body; stamp_ns is the time of this run on the stamp clock (sim time in lockstep, the
/// system clock in real time).
using LoopFn = std::function<void(std::int64_t stamp_ns)>;

/// Wakes one triggered loop (Executor::add_triggered). Cheap to copy. fire() is safe from any
/// thread, typically a Subscriber::on_sample callback on the DDS listener thread; the real-time
/// executor runs the body right there when it can, else marks the loop due and wakes its own
/// thread (RealTimeExecutor). A default-constructed trigger,
/// and the one a lockstep executor returns, does nothing. Do not fire it after its executor is
/// destroyed (components own the subscribers that fire it and die before the executor).
class LoopTrigger {
 public:
  LoopTrigger() = default;
  explicit LoopTrigger(std::function<void()> fire) : fire_(std::move(fire)) {}
  void fire() const {
    if (fire_) fire_();
  }

 private:
  std::function<void()> fire_;
};

/// A component in event mode (its `trigger: event` parameter) caps its triggered loop at this
/// multiple of its configured rate: headroom for inputs that arrive together (IMU and mocap)
/// without letting a flood of samples take the CPU.
inline constexpr double kEventMaxRateFactor = 4.0;

/// How many triggered runs may start back to back before the max rate paces them.
inline constexpr std::int64_t kTriggerBurst = 4;

class Executor {
 public:
  virtual ~Executor() = default;
  /// Runs fn at rate_hz, first at the first tick after spin() starts.
  virtual void add_periodic(const std::string& name, double rate_hz, LoopFn fn) = 0;
  /// Runs fn as soon as possible after the returned trigger fires, never beside another body: a burst
  /// of fires before the run starts gives one run, a fire during a run gives one more run after
  /// it, and runs start at most at max_rate_hz (>= rate_hz) on average, with bursts of up to
  /// kTriggerBurst runs back to back. Without a fire for 1/rate_hz it runs
  /// anyway, so timeouts and failsafes in fn keep working when the input stops.
  /// This default runs fn as a periodic loop at rate_hz and returns a trigger that does nothing.
  /// That is what lockstep wants: its clock releases inputs once per tick, so a run per due tick
  /// sees every input and stays deterministic, whereas runs on arrival would depend on thread
  /// timing. The real-time executor overrides it.
  virtual LoopTrigger add_triggered(const std::string& name, double rate_hz, double max_rate_hz, LoopFn fn);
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
/// behind skips the missed ticks, counted as overruns, instead of bursting to catch up. Triggered
/// loops run on fire (rate-limited) or 1/rate_hz after their previous run; their LoopStats have
/// target 0 Hz (event-driven: achieved rate only, no period error). A fire while no body runs
/// and the rate budget allows runs the body at once on the firing thread (inline), so a sample
/// is acted on in the DDS listener callback that delivered it; otherwise the executor thread
/// runs it. Either way one body runs at a time, so component state still needs no locks, and
/// an exception from an inline body stops the executor and comes out of spin().
class RealTimeExecutor final : public Executor {
 public:
  void add_periodic(const std::string& name, double rate_hz, LoopFn fn) override;
  LoopTrigger add_triggered(const std::string& name, double rate_hz, double max_rate_hz, LoopFn fn) override;
  void spin() override;
  void stop() override;
  bool stopped() const override { return stop_.load(); }
  std::int64_t now_ns() const override;
  std::vector<LoopReport> take_loop_reports() override;

 private:
  /// A triggered loop's fire flag; shared with its LoopTrigger, guarded by mutex_.
  struct TriggerState {
    bool pending = false;
  };
  struct Loop {
    LoopFn fn;
    std::int64_t period_ns;  // periodic: the period; triggered: the fallback period
    std::int64_t next_ns;    // CLOCK_MONOTONIC ns of the next periodic (or fallback) run
    LoopStats stats;
    std::shared_ptr<TriggerState> trigger;  // null for periodic loops
    std::int64_t min_interval_ns = 0;       // triggered: 1/max_rate_hz between run starts
    std::int64_t allowed_ns = 0;            // triggered: rate budget, see run()
  };
  /// When l is next due, CLOCK_MONOTONIC ns (call with mutex_ held).
  std::int64_t due_ns(const Loop& l) const;
  /// When a triggered l may run if it is fired now (call with mutex_ held).
  std::int64_t due_ns_if_fired(const Loop& l) const;
  /// LoopTrigger::fire() of loops_[index].
  void fire(std::size_t index);
  /// Runs a body; the caller holds run_mutex_.
  void run(Loop& l);

  std::vector<Loop> loops_;
  std::atomic<bool> stop_{false};
  std::mutex mutex_;       // the schedule: every Loop's timing fields, flags, fires_, failure_
  std::mutex run_mutex_;   // held while a body runs: one body at a time, on whichever thread
  std::condition_variable wake_;
  std::uint64_t fires_ = 0;  // guarded by mutex_: bumped by every fire, so spin() re-plans
  bool spinning_ = false;    // guarded by mutex_: fires run bodies inline only while spin() runs
  std::exception_ptr failure_;  // guarded by mutex_: what an inline body threw; spin() rethrows it
};

}  // namespace swiftlet
