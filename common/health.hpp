#pragma once
// The Health each process publishes. It reports what the component and the executor tell it;
// it decides no state of its own and never stops the process.
#include "common/dds_node.hpp"
#include "common/executor.hpp"

#include <spdlog/logger.h>

#include <memory>
#include <mutex>
#include <string>

namespace swiftlet {

using HealthState = msg::HealthState;

const char* to_string(HealthState s);

/// Publishes the process's Health on "<name>/health" from a loop of the executor: the state and
/// detail the component sets, the rate and jitter of every loop, and the dropped inputs.
class HealthReporter {
 public:
  HealthReporter(Node& node, Executor& executor, std::shared_ptr<spdlog::logger> log, double rate_hz);

  /// Sets the state; a change is logged once (warn when leaving OK).
  void set(HealthState state, const std::string& detail);
  HealthState state() const;

 private:
  void publish(std::int64_t stamp_ns);

  Node& node_;
  Executor& executor_;
  std::shared_ptr<spdlog::logger> log_;
  std::unique_ptr<Publisher<msg::Health>> pub_;
  mutable std::mutex mutex_;
  HealthState state_ = msg::HEALTH_STARTING;
  std::string detail_ = "starting";
};

}  // namespace swiftlet
