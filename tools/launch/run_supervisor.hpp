#pragma once
// The launch's supervisor: starts the run plan's components (as processes or, with --compose, on
// threads of the launcher), watches them, applies the scenario's faults and `swiftlet ctl`
// requests, tells the lockstep clock who joins and leaves, and ends them all at the end. It
// decides nothing about the run's outcome: a component that fails is reported to on_failure.

#include "common/dds_node.hpp"
#include "common/lockstep.hpp"
#include "common/process.hpp"
#include "tools/launch/hosted_component.hpp"
#include "tools/launch/run_events.hpp"
#include "tools/launch/run_plan.hpp"

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace swiftlet::launch {

class RunSupervisor {
 public:
  /// on_failure(what) is called (from the watchdog thread) for a component that exited
  /// unexpectedly and is not restarted.
  RunSupervisor(const RunPlan& plan, RunEvents& events, std::function<void(const std::string&)> on_failure);
  ~RunSupervisor();

  /// What faults need of the run loop: its clock, the lockstep follower (nullptr in real
  /// time), the parameter requests of `set` faults, and whether a component has published its
  /// health (a real-time swap stops the old one once the new one is up).
  void attach(const Executor& executor, LockstepFollower* follower, Publisher<msg::ParamRequest>& param_pub,
              std::function<bool(const std::string&)> is_up);
  void detach();

  /// Starts every component that starts with the run, then the watchdog.
  void start_all();
  /// At every step of the run loop at now_ns, t_s s into the flight: the faults due, swaps waiting for
  /// their replacement, restarts waiting for their stop.
  void step(std::int64_t now_ns, double t_s);
  /// Real time, before the flight: stops c and starts it again, as a new DDS participant with new
  /// DDS-Security handshakes; why goes into the run's events.
  void restart_now(const PlannedComponent& c, const std::string& why);
  /// A `swiftlet ctl` command (swap, kill, stop, start, restart) with its arguments: what was
  /// done, or with ok false why it was refused.
  std::string request(const std::string& command, const std::string& args, bool& ok);
  /// Stops the watchdog: from now on an exit is the end of the run, not a failure.
  void stop_watching();
  /// Ends every component: all told to stop at once, so that none waits on another's clock;
  /// processes that linger get SIGKILL.
  void end_all();

  /// The log (relative to the run directory) of the first component that exited unexpectedly, or "".
  std::string failed_log() const;

 private:
  struct Child;
  struct PendingStop {
    const PlannedComponent* old;
    const PlannedComponent* replacement;
    std::chrono::steady_clock::time_point deadline;
  };

  void start(const PlannedComponent& c);
  void apply_fault(const Fault& f);
  void end_component(const PlannedComponent* c, bool kill);
  bool running(const PlannedComponent* c);
  void watch();

  const RunPlan& plan_;
  RunEvents& events_;
  std::function<void(const std::string&)> on_failure_;
  const Executor* executor_ = nullptr;
  LockstepFollower* follower_ = nullptr;
  Publisher<msg::ParamRequest>* param_pub_ = nullptr;
  std::function<bool(const std::string&)> is_up_;

  mutable std::mutex mutex_;  // children_, failed_log_
  std::vector<std::unique_ptr<Child>> children_;
  std::unique_ptr<ChildProcess> discovery_server_;  // discovery: server; ended after the components
  std::string failed_log_;
  int next_participant_id_ = 1;  // the launcher is 0
  std::size_t next_fault_ = 0;
  std::vector<std::pair<std::int64_t, const PlannedComponent*>> pending_restarts_;  // (ns, component)
  std::vector<PendingStop> pending_stops_;  // real-time swaps waiting for the replacement
  std::vector<std::int64_t> pending_link_ups_;  // ns at which a link_down fault's link comes up
  std::atomic<bool> finished_{false};
  std::thread watchdog_;
};

}  // namespace swiftlet::launch
