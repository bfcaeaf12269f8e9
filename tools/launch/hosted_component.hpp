#pragma once
// A component run on a thread of the launcher (`swiftlet launch --compose`): what ChildProcess
// is for a component run as a process of its own. Its samples to and from the other hosted
// components go by Fast DDS's intra-process delivery, on the writer's thread.
// Node code must not depend on being hosted: only common/component.hpp sees the difference.

#include "common/component.hpp"
#include "common/process.hpp"
#include "components/entries.hpp"

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

namespace swiftlet::launch {

/// The entry point of a scenario component's executable (plant, mocap, estimator, guidance,
/// attitude, recorder); nullptr for any other name.
ComponentEntry component_entry(const std::string& executable);

class HostedComponent {
 public:
  /// Starts entry(argv) on a thread of its own (argv[0] is only a name).
  HostedComponent(ComponentEntry entry, std::vector<std::string> argv);
  ~HostedComponent();  // stops it and waits for it
  HostedComponent(const HostedComponent&) = delete;
  HostedComponent& operator=(const HostedComponent&) = delete;

  /// Non-blocking; how it ended (exited, with the entry's return code) once it has.
  std::optional<ExitStatus> poll();
  /// What SIGTERM is to a process: its executor stops, the thread winds down.
  void request_stop() { hosted_.stop.request(); }
  /// request_stop(), then waits until it has ended. A thread cannot be killed: past grace it
  /// says so on stderr and waits on.
  ExitStatus terminate(std::chrono::milliseconds grace = std::chrono::milliseconds(1500));

 private:
  std::vector<std::string> argv_;
  Hosted hosted_;
  std::mutex mutex_;
  std::condition_variable ended_cv_;
  std::optional<ExitStatus> status_;  // guarded by mutex_
  std::thread thread_;
};

}  // namespace swiftlet::launch
