#pragma once
// Lockstep clock (ARCHITECTURE.md, Clock modes). The plant is the master: per tick it runs its
// own loops, publishes Clock(t) with the per-topic count of every sample published so far by
// all participants, and waits for StepDone(t) from each follower. A follower, on Clock(t),
// waits until its readers have received those counts, releases exactly those samples to the
// component, runs the loops due at t, publishes, and answers StepDone with its own counts.
// Components see the same samples in the same order every run: the run is deterministic.

#include "common/dds_node.hpp"
#include "common/executor.hpp"

#include <atomic>
#include <chrono>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace swiftlet {

/// A lockstep protocol failure: a sample or an acknowledgement did not arrive in time.
class LockstepError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct LockstepOptions {
  std::chrono::nanoseconds timeout{std::chrono::seconds(10)};           // wall time to wait for a sample or ack
  std::chrono::nanoseconds discovery_timeout{std::chrono::seconds(30)};  // master: for the followers to appear
};

/// Shared by master and follower: loops scheduled in sim time.
class LockstepLoops {
 public:
  void add(const std::string& name, double rate_hz, LoopFn fn);
  /// Runs every loop due at t (each at most once per tick).
  void run_due(std::int64_t t_ns);
  std::vector<LoopReport> take_reports(std::int64_t t_ns);
  std::int64_t min_period_ns() const;

 private:
  struct Loop {
    LoopFn fn;
    std::int64_t period_ns;
    std::int64_t next_ns;
    LoopStats stats;
  };
  std::vector<Loop> loops_;
};

/// Waits until every reader of node has received counts[topic] samples (topics absent from
/// counts and the clock topics themselves are released as they come), then releases them.
/// Throws LockstepError naming the topic when a count is not reached within timeout; returns
/// false (releasing nothing) when stop is set meanwhile.
bool release_inputs(Node& node, const std::map<std::string, std::uint64_t>& counts, std::chrono::nanoseconds timeout,
                    const std::atomic<bool>& stop);

/// What master and follower share: loops in sim time, the stop flag and the current tick.
class LockstepExecutor : public Executor {
 public:
  void add_periodic(const std::string& name, double rate_hz, LoopFn fn) override { loops_.add(name, rate_hz, std::move(fn)); }
  void stop() override {
    stop_.store(true);
    node_.notify_arrival();
  }
  bool stopped() const override { return stop_.load(); }
  std::int64_t now_ns() const override { return now_ns_.load(); }
  std::vector<LoopReport> take_loop_reports() override { return loops_.take_reports(now_ns_.load()); }

 protected:
  LockstepExecutor(Node& node, LockstepOptions options) : node_(node), options_(options) {}

  Node& node_;
  LockstepOptions options_;
  LockstepLoops loops_;
  std::atomic<bool> stop_{false};
  std::atomic<std::int64_t> now_ns_{0};
};

class LockstepFollower final : public LockstepExecutor {
 public:
  LockstepFollower(Node& node, LockstepOptions options = {});
  ~LockstepFollower() override;
  void spin() override;
  /// Asks the master to stop after the current tick (sent with this tick's StepDone).
  void request_stop() { stop_requested_ = true; }
  std::uint64_t ticks() const { return ticks_; }

 private:
  void say_hello();

  std::unique_ptr<Subscriber<msg::Clock>> clock_sub_;
  std::unique_ptr<Publisher<msg::StepDone>> done_pub_;
  bool stop_requested_ = false;
  std::uint64_t ticks_ = 0;
};

class LockstepMaster final : public LockstepExecutor {
 public:
  /// followers: how many lockstep participants besides the master answer every tick. The tick
  /// is the period of the master's fastest loop. end_ns: stop after this sim time (0: never).
  LockstepMaster(Node& node, int followers, std::int64_t end_ns = 0, LockstepOptions options = {});
  ~LockstepMaster() override;
  void spin() override;

 private:
  /// The start-up handshake; returns each follower's published counts (all 0).
  std::map<std::string, std::map<std::string, std::uint64_t>> wait_for_followers();

  int followers_;
  std::int64_t end_ns_;
  std::unique_ptr<Publisher<msg::Clock>> clock_pub_;
  std::unique_ptr<Subscriber<msg::StepDone>> done_sub_;
};

}  // namespace swiftlet
