#pragma once
// SIGINT and SIGTERM as a callback on a thread of their own, the one place a process handles
// them: no other code installs a signal handler.
#include <functional>
#include <thread>

namespace swiftlet {

/// Blocks SIGINT and SIGTERM in the calling thread and every thread it starts afterwards (call
/// it first in main, before DDS starts its threads), and runs on_signal on a watcher thread when
/// one arrives. The handler runs in a normal thread, so it may lock and notify.
class ShutdownSignals {
 public:
  explicit ShutdownSignals(std::function<void(int signal)> on_signal);
  ~ShutdownSignals();
  ShutdownSignals(const ShutdownSignals&) = delete;
  ShutdownSignals& operator=(const ShutdownSignals&) = delete;

 private:
  std::thread watcher_;
};

}  // namespace swiftlet
