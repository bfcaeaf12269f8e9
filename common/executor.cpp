#include "common/executor.hpp"

#include "common/time.hpp"

#include <sys/prctl.h>

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <utility>

namespace swiftlet {
namespace {

void check_rate(const std::string& name, double rate_hz) {
  if (!(rate_hz > 0.0 && rate_hz <= 100000.0)) {
    throw std::invalid_argument("loop '" + name + "': rate " + std::to_string(rate_hz) +
                                " Hz is out of range; allowed: (0, 100000]");
  }
}

}  // namespace

LoopTrigger Executor::add_triggered(const std::string& name, double rate_hz, double max_rate_hz, LoopFn fn) {
  check_rate(name, max_rate_hz);
  add_periodic(name, rate_hz, std::move(fn));
  return LoopTrigger{};
}

void RealTimeExecutor::add_periodic(const std::string& name, double rate_hz, LoopFn fn) {
  check_rate(name, rate_hz);
  const auto period = static_cast<std::int64_t>(1e9 / rate_hz);
  loops_.push_back(Loop{std::move(fn), period, -1, LoopStats(name, rate_hz), nullptr, 0, 0});
}

LoopTrigger RealTimeExecutor::add_triggered(const std::string& name, double rate_hz, double max_rate_hz, LoopFn fn) {
  check_rate(name, rate_hz);
  check_rate(name, max_rate_hz);
  if (max_rate_hz < rate_hz) {
    throw std::invalid_argument("loop '" + name + "': max rate " + std::to_string(max_rate_hz) +
                                " Hz is below its fallback rate " + std::to_string(rate_hz) + " Hz");
  }
  auto state = std::make_shared<TriggerState>();
  loops_.push_back(Loop{std::move(fn), static_cast<std::int64_t>(1e9 / rate_hz), -1, LoopStats(name, 0.0), state,
                        static_cast<std::int64_t>(1e9 / max_rate_hz), 0});
  const std::size_t index = loops_.size() - 1;  // loops_ is not added to once spin() runs
  return LoopTrigger([this, index] { fire(index); });
}

namespace {
// True on a thread while it runs a loop body: a fire from inside a body (an in-process sample
// delivered synchronously by the body's own publish) must not run a body inline.
thread_local bool in_body = false;
}  // namespace

void RealTimeExecutor::fire(std::size_t index) {
  Loop& l = loops_[index];
  {
    // Under the lock, so that spin() sees either the flag before it waits or the notify after.
    std::unique_lock lock(mutex_);
    const bool inline_run = spinning_ && !stop_.load() && !in_body && monotonic_ns() >= due_ns_if_fired(l) &&
                            run_mutex_.try_lock();
    if (!inline_run) {
      l.trigger->pending = true;
      ++fires_;
      lock.unlock();
      wake_.notify_one();
      return;
    }
    l.trigger->pending = false;
  }
  // The firing thread (a DDS listener) runs the body itself: handing the sample to the executor
  // thread costs a thread wake-up per hop; running inline cut two hops of the event-driven
  // rectangle by 50 and 34 us p50 (mocap to estimate, estimate to setpoint) on the 2-core CI
  // machine, against under 2 us for the body.
  std::lock_guard run_lock(run_mutex_, std::adopt_lock);
  try {
    run(l);
  } catch (...) {
    std::lock_guard lock(mutex_);
    if (!failure_) failure_ = std::current_exception();
    stop_.store(true);
    wake_.notify_all();
  }
}

std::int64_t RealTimeExecutor::now_ns() const { return system_ns(); }

std::int64_t RealTimeExecutor::due_ns_if_fired(const Loop& l) const {
  return std::min(l.next_ns, l.allowed_ns - (kTriggerBurst - 1) * l.min_interval_ns);
}

std::int64_t RealTimeExecutor::due_ns(const Loop& l) const {
  return l.trigger && l.trigger->pending ? due_ns_if_fired(l) : l.next_ns;
}

void RealTimeExecutor::spin() {
  // Timer slack lets the kernel wake a sleeping thread up to 50 us late (the default for normal
  // threads) to batch wake-ups; a loop at 512 Hz wants its deadline, so 1 ns.
  prctl(PR_SET_TIMERSLACK, 1UL, 0UL, 0UL, 0UL);
  {
    std::lock_guard lock(mutex_);
    const std::int64_t start = monotonic_ns();
    for (auto& l : loops_) {
      l.next_ns = start + l.period_ns;
      l.allowed_ns = start;  // a fire before spin() runs at once
    }
    spinning_ = true;
  }
  // However spin() ends (stop, or a body's exception), no body may run after it returns: no
  // new inline run starts once spinning_ is false, and one under way is waited out.
  struct EndSpin {
    RealTimeExecutor& e;
    ~EndSpin() {
      {
        std::lock_guard lock(e.mutex_);
        e.spinning_ = false;
      }
      std::lock_guard wait(e.run_mutex_);
    }
  } end_spin{*this};
  while (!stop_.load()) {
    Loop* due = nullptr;
    {
      std::unique_lock lock(mutex_);
      std::int64_t due_at = 0;
      for (auto& l : loops_) {
        const std::int64_t t = due_ns(l);
        if (!due || t < due_at) {
          due = &l;
          due_at = t;
        }
      }
      if (!due) {
        wake_.wait(lock, [&] { return stop_.load(); });
        break;
      }
      const std::uint64_t seen = fires_;
      const auto deadline = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(due_at));
      if (wake_.wait_until(lock, deadline, [&] { return stop_.load() || fires_ != seen; })) {
        if (stop_.load()) break;
        continue;  // a loop was triggered meanwhile: it may now be due before `due`
      }
    }
    std::lock_guard run_lock(run_mutex_);  // waits out a body running inline on a listener thread
    {
      std::lock_guard lock(mutex_);
      if (stop_.load()) break;
      if (due_ns(*due) > monotonic_ns()) continue;  // an inline run has just done it
      if (due->trigger) due->trigger->pending = false;  // fires from now on give one more run
    }
    run(*due);
  }
  std::lock_guard lock(mutex_);
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

void RealTimeExecutor::run(Loop& l) {
  const std::int64_t t = monotonic_ns();
  l.stats.record_start(t);
  in_body = true;
  try {
    l.fn(now_ns());
  } catch (...) {
    in_body = false;
    throw;
  }
  in_body = false;
  std::lock_guard lock(mutex_);
  if (l.trigger) {
    // The fallback counts from the last run, whatever started it: no run is ever more than a
    // period after the previous one, and a steady input stream never adds fallback runs.
    // The rate limit is a budget (generic cell rate algorithm): each run moves allowed_ns on by
    // one interval from no earlier than now, and a run may start up to kTriggerBurst - 1
    // intervals before allowed_ns. Inputs that come in pairs (an estimate, then the setpoint
    // made from it) run at once; only a sustained flood is paced at max_rate_hz.
    l.allowed_ns = std::max(l.allowed_ns, t) + l.min_interval_ns;
    l.next_ns = t + l.period_ns;
    return;
  }
  l.next_ns += l.period_ns;
  const std::int64_t after = monotonic_ns();
  if (after >= l.next_ns + l.period_ns) {
    const std::int64_t behind = (after - l.next_ns) / l.period_ns;
    l.stats.record_overrun(static_cast<std::uint64_t>(behind));
    l.next_ns += behind * l.period_ns;
  }
}

void RealTimeExecutor::stop() {
  {
    // Under the lock for the same reason as a fire: spin() cannot miss it between check and wait.
    std::lock_guard lock(mutex_);
    stop_.store(true);
  }
  wake_.notify_all();
}

std::vector<LoopReport> RealTimeExecutor::take_loop_reports() {
  std::vector<LoopReport> out;
  const std::int64_t t = monotonic_ns();
  for (auto& l : loops_) out.push_back(l.stats.take(t));
  return out;
}

}  // namespace swiftlet
