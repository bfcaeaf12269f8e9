#include "common/signals.hpp"

#include <pthread.h>
#include <signal.h>

namespace swiftlet {

namespace {
sigset_t shutdown_set() {
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  sigaddset(&set, SIGUSR2);  // sent by the destructor to end the watcher
  return set;
}
}  // namespace

ShutdownSignals::ShutdownSignals(std::function<void(int)> on_signal) {
  const sigset_t set = shutdown_set();
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  watcher_ = std::thread([set, on_signal = std::move(on_signal)] {
    for (;;) {
      int sig = 0;
      if (sigwait(&set, &sig) != 0) continue;
      if (sig == SIGUSR2) return;
      on_signal(sig);
    }
  });
}

ShutdownSignals::~ShutdownSignals() {
  pthread_kill(watcher_.native_handle(), SIGUSR2);
  watcher_.join();
}

}  // namespace swiftlet
