#include "common/executor.hpp"

#include "common/time.hpp"

#include <algorithm>
#include <chrono>
#include <stdexcept>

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
  return LoopTrigger([this, state] {
    {
      // Under the lock, so that spin() sees either the flag before it waits or the notify after.
      std::lock_guard lock(mutex_);
      state->pending = true;
      ++fires_;
    }
    wake_.notify_one();
  });
}

std::int64_t RealTimeExecutor::now_ns() const { return system_ns(); }

std::int64_t RealTimeExecutor::due_ns(const Loop& l) const {
  if (l.trigger && l.trigger->pending) return std::min(l.next_ns, l.last_start_ns + l.min_interval_ns);
  return l.next_ns;
}

void RealTimeExecutor::spin() {
  const std::int64_t start = monotonic_ns();
  for (auto& l : loops_) {
    l.next_ns = start + l.period_ns;
    l.last_start_ns = start - l.min_interval_ns;  // a fire before spin() runs at once
  }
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
      if (due->trigger) due->trigger->pending = false;  // fires from now on give one more run
    }
    run(*due);
  }
}

void RealTimeExecutor::run(Loop& l) {
  const std::int64_t t = monotonic_ns();
  l.stats.record_start(t);
  l.fn(now_ns());
  if (l.trigger) {
    // The fallback counts from the last run, whatever started it: no run is ever more than a
    // period after the previous one, and a steady input stream never adds fallback runs.
    l.last_start_ns = t;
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
