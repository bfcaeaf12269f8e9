#include "common/executor.hpp"

#include "common/time.hpp"

#include <chrono>
#include <stdexcept>

namespace swiftlet {

void RealTimeExecutor::add_periodic(const std::string& name, double rate_hz, LoopFn fn) {
  if (!(rate_hz > 0.0 && rate_hz <= 100000.0)) {
    throw std::invalid_argument("loop '" + name + "': rate " + std::to_string(rate_hz) +
                                " Hz is out of range; allowed: (0, 100000]");
  }
  const auto period = static_cast<std::int64_t>(1e9 / rate_hz);
  loops_.push_back(Loop{std::move(fn), period, -1, LoopStats(name, rate_hz)});
}

std::int64_t RealTimeExecutor::now_ns() const { return system_ns(); }

void RealTimeExecutor::spin() {
  const std::int64_t start = monotonic_ns();
  for (auto& l : loops_) l.next_ns = start + l.period_ns;
  while (!stop_.load()) {
    Loop* due = nullptr;
    for (auto& l : loops_) {
      if (!due || l.next_ns < due->next_ns) due = &l;
    }
    if (!due) {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stop_.load(); });
      break;
    }
    {
      std::unique_lock lock(mutex_);
      const auto deadline = std::chrono::steady_clock::time_point(std::chrono::nanoseconds(due->next_ns));
      if (wake_.wait_until(lock, deadline, [&] { return stop_.load(); })) break;
    }
    const std::int64_t t = monotonic_ns();
    due->stats.record_start(t);
    due->fn(now_ns());
    due->next_ns += due->period_ns;
    const std::int64_t after = monotonic_ns();
    if (after >= due->next_ns + due->period_ns) {
      const std::int64_t behind = (after - due->next_ns) / due->period_ns;
      due->stats.record_overrun(static_cast<std::uint64_t>(behind));
      due->next_ns += behind * due->period_ns;
    }
  }
}

void RealTimeExecutor::stop() {
  stop_.store(true);
  wake_.notify_all();
}

std::vector<LoopReport> RealTimeExecutor::take_loop_reports() {
  std::vector<LoopReport> out;
  const std::int64_t t = monotonic_ns();
  for (auto& l : loops_) out.push_back(l.stats.take(t));
  return out;
}

}  // namespace swiftlet
