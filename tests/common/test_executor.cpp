// RealTimeExecutor's triggered loops (Executor::add_triggered). Behavioural: every wait has a
// generous bound and nothing asserts how fast a loop ran, only what ran and how often at most.
#include "common/executor.hpp"
#include "tests/common/wait_for.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

namespace {

using namespace std::chrono_literals;
using swiftlet::LoopTrigger;
using swiftlet::RealTimeExecutor;

// Polls pred every ms for up to `limit` (wall time); true once it holds.
template <class P>
bool eventually(P pred, std::chrono::milliseconds limit = 5000ms) {
  return swiftlet::test::wait_for(pred, limit, 1ms);
}

// Spins an executor on its own thread; stops and joins on destruction.
struct Spinner {
  explicit Spinner(RealTimeExecutor& e) : exec(e), thread([&e] { e.spin(); }) {}
  ~Spinner() { join(); }
  void join() {
    exec.stop();
    if (thread.joinable()) thread.join();
  }
  RealTimeExecutor& exec;
  std::thread thread;
};

constexpr double kSlowFallbackHz = 0.05;  // 20 s: never reached within a test

TEST(TriggeredLoop, RunsOnTheFiringThreadWhenNoBodyRuns) {
  RealTimeExecutor exec;
  std::atomic<int> runs{0};
  std::thread::id ran_on;
  const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 1000.0, [&](std::int64_t) {
    ran_on = std::this_thread::get_id();
    ++runs;
  });
  Spinner s(exec);
  std::this_thread::sleep_for(20ms);
  EXPECT_EQ(runs.load(), 0) << "ran without a fire long before its fallback period";
  trig.fire();
  ASSERT_TRUE(eventually([&] { return runs.load() == 1; }));
  trig.fire();
  ASSERT_TRUE(eventually([&] { return runs.load() == 2; }));
  s.join();
  EXPECT_EQ(ran_on, std::this_thread::get_id());  // inline: no hand-off to the executor thread
}

TEST(TriggeredLoop, NeverRunsBesideAnotherBody) {
  RealTimeExecutor exec;
  std::atomic<int> inside{0}, most{0}, triggered{0}, periodic{0};
  auto body = [&](std::atomic<int>& count) {
    return [&](std::int64_t) {
      const int n = ++inside;
      most = std::max(most.load(), n);
      std::this_thread::sleep_for(200us);
      --inside;
      ++count;
    };
  };
  const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 100000.0, body(triggered));
  exec.add_periodic("p", 1000.0, body(periodic));
  Spinner s(exec);
  std::atomic<bool> done{false};
  std::vector<std::thread> firing;
  for (int i = 0; i < 3; ++i) {
    firing.emplace_back([&] {
      while (!done.load()) {
        trig.fire();
        std::this_thread::sleep_for(100us);
      }
    });
  }
  const bool ran = eventually([&] { return triggered.load() >= 50 && periodic.load() >= 50; });
  done = true;
  for (auto& t : firing) t.join();
  s.join();
  EXPECT_TRUE(ran) << "triggered " << triggered.load() << ", periodic " << periodic.load();
  EXPECT_EQ(most.load(), 1);
}

TEST(TriggeredLoop, AnExceptionFromAnInlineBodyComesOutOfSpin) {
  RealTimeExecutor exec;
  const LoopTrigger trig =
      exec.add_triggered("t", kSlowFallbackHz, 1000.0, [](std::int64_t) { throw std::runtime_error("body failed"); });
  std::exception_ptr thrown;
  std::thread t([&] {
    try {
      exec.spin();
    } catch (...) {
      thrown = std::current_exception();
    }
  });
  std::this_thread::sleep_for(20ms);  // spinning: the fire runs the body inline, here
  EXPECT_NO_THROW(trig.fire());       // a DDS listener thread must never see it
  t.join();
  ASSERT_TRUE(thrown);
  EXPECT_THROW(std::rethrow_exception(thrown), std::runtime_error);
  EXPECT_TRUE(exec.stopped());
}

TEST(TriggeredLoop, FiresBeforeSpinGiveOneRun) {
  RealTimeExecutor exec;
  std::atomic<int> runs{0};
  const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 1000.0, [&](std::int64_t) { ++runs; });
  for (int i = 0; i < 100; ++i) trig.fire();
  Spinner s(exec);
  ASSERT_TRUE(eventually([&] { return runs.load() >= 1; }));
  std::this_thread::sleep_for(100ms);
  s.join();
  EXPECT_EQ(runs.load(), 1);
}

TEST(TriggeredLoop, ABurstDuringARunGivesOneMoreRun) {
  RealTimeExecutor exec;
  std::atomic<int> runs{0};
  std::atomic<bool> in_first{false};
  std::atomic<bool> release{false};
  const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 1000.0, [&](std::int64_t) {
    if (++runs == 1) {
      in_first = true;
      while (!release.load()) std::this_thread::sleep_for(1ms);
    }
  });
  Spinner s(exec);
  std::thread first([&] { trig.fire(); });  // may run the (blocking) first body inline
  ASSERT_TRUE(eventually([&] { return in_first.load(); }));
  std::thread burst([&] {
    for (int i = 0; i < 1000; ++i) trig.fire();
  });
  burst.join();
  release = true;
  first.join();
  ASSERT_TRUE(eventually([&] { return runs.load() >= 2; }));
  std::this_thread::sleep_for(100ms);
  s.join();
  EXPECT_EQ(runs.load(), 2);
}

TEST(TriggeredLoop, RunsAtItsRateWithoutInput) {
  RealTimeExecutor exec;
  std::atomic<int> runs{0};
  exec.add_triggered("t", 50.0, 1000.0, [&](std::int64_t) { ++runs; });
  Spinner s(exec);
  // 50 Hz fallback: 5 runs take 0.1 s nominally; allow 50x for a loaded machine.
  ASSERT_TRUE(eventually([&] { return runs.load() >= 5; }));
  s.join();
  const auto reports = exec.take_loop_reports();
  ASSERT_EQ(reports.size(), 1u);
  EXPECT_EQ(reports[0].name, "t");
  EXPECT_EQ(reports[0].target_hz, 0.0);  // event-driven: no nominal period
  EXPECT_EQ(reports[0].runs, static_cast<std::uint64_t>(runs.load()));
}

TEST(TriggeredLoop, MaxRateBoundsRunsUnderConstantFiring) {
  RealTimeExecutor exec;
  std::atomic<int> runs{0};
  const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 20.0, [&](std::int64_t) { ++runs; });
  Spinner s(exec);
  const auto start = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() - start < 300ms) trig.fire();
  s.join();
  const double elapsed_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  // At most one run per 50 ms after a burst of kTriggerBurst; a slow machine only gives fewer.
  EXPECT_GE(runs.load(), 1);
  EXPECT_LE(runs.load(), static_cast<int>(elapsed_s * 20.0) + static_cast<int>(swiftlet::kTriggerBurst) + 1);
}

TEST(TriggeredLoop, ABurstRunsWithoutWaitingForTheMaxRate) {
  RealTimeExecutor exec;
  std::atomic<int> runs{0};
  // 1 Hz max: without the burst budget, the second run would wait a second.
  const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 1.0, [&](std::int64_t) { ++runs; });
  Spinner s(exec);
  for (int i = 0; i < static_cast<int>(swiftlet::kTriggerBurst); ++i) {
    trig.fire();
    EXPECT_TRUE(eventually([&] { return runs.load() == i + 1; }, 500ms)) << "run " << i + 1;
  }
  trig.fire();  // the budget is spent: this one waits for the max rate
  std::this_thread::sleep_for(200ms);
  EXPECT_EQ(runs.load(), static_cast<int>(swiftlet::kTriggerBurst));
}

TEST(TriggeredLoop, PeriodicLoopsKeepRunningBesideIt) {
  RealTimeExecutor exec;
  std::atomic<int> periodic{0};
  std::atomic<int> triggered{0};
  const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 1000.0, [&](std::int64_t) { ++triggered; });
  exec.add_periodic("p", 100.0, [&](std::int64_t) { ++periodic; });
  Spinner s(exec);
  std::atomic<bool> done{false};
  std::thread firing([&] {
    while (!done.load()) {
      trig.fire();
      std::this_thread::sleep_for(1ms);
    }
  });
  const bool both = eventually([&] { return periodic.load() >= 10 && triggered.load() >= 10; });
  done = true;
  firing.join();
  EXPECT_TRUE(both) << "periodic " << periodic.load() << ", triggered " << triggered.load();
}

TEST(TriggeredLoop, StopsCleanlyFromInsideAndOutside) {
  {
    RealTimeExecutor exec;
    exec.add_triggered("t", kSlowFallbackHz, 1000.0, [](std::int64_t) {});
    Spinner s(exec);
    std::this_thread::sleep_for(10ms);
    s.join();  // idle, waiting for a fire 20 s away: stop() must wake it
    EXPECT_TRUE(exec.stopped());
  }
  {
    RealTimeExecutor exec;
    std::atomic<int> runs{0};
    const LoopTrigger trig = exec.add_triggered("t", kSlowFallbackHz, 1000.0, [&](std::int64_t) {
      ++runs;
      exec.stop();
    });
    std::thread t([&] { exec.spin(); });
    trig.fire();
    t.join();  // spin() returns after the body that stopped it
    trig.fire();  // after stop: harmless, nothing runs
    EXPECT_EQ(runs.load(), 1);
  }
}

TEST(TriggeredLoop, RejectsAMaxRateBelowTheFallback) {
  RealTimeExecutor exec;
  EXPECT_THROW(exec.add_triggered("t", 100.0, 50.0, [](std::int64_t) {}), std::invalid_argument);
  EXPECT_THROW(exec.add_triggered("t", 0.0, 50.0, [](std::int64_t) {}), std::invalid_argument);
}

// An executor without its own add_triggered (lockstep) runs the loop as periodic at rate_hz.
class RecordingExecutor final : public swiftlet::Executor {
 public:
  void add_periodic(const std::string& name, double rate_hz, swiftlet::LoopFn) override {
    added.emplace_back(name, rate_hz);
  }
  void spin() override {}
  void stop() override {}
  bool stopped() const override { return true; }
  std::int64_t now_ns() const override { return 0; }
  std::vector<swiftlet::LoopReport> take_loop_reports() override { return {}; }
  std::vector<std::pair<std::string, double>> added;
};

TEST(TriggeredLoop, DefaultIsPeriodicAtTheFallbackRate) {
  RecordingExecutor exec;
  const LoopTrigger trig = exec.add_triggered("t", 512.0, 2048.0, [](std::int64_t) {});
  trig.fire();  // does nothing
  ASSERT_EQ(exec.added.size(), 1u);
  EXPECT_EQ(exec.added[0].first, "t");
  EXPECT_EQ(exec.added[0].second, 512.0);
}

}  // namespace
