#pragma once
// Waiting in real-time tests: a condition polled until it holds or a generous limit runs out, so
// that a test asserts that something happened, never how fast. It starts and stops nothing.

#include <chrono>
#include <thread>

namespace swiftlet::test {

/// Polls pred every `poll` for up to `timeout` of wall time; true once it holds (asked once more
/// when the time is up).
template <class Pred>
bool wait_for(Pred pred, std::chrono::milliseconds timeout = std::chrono::milliseconds(5000),
              std::chrono::milliseconds poll = std::chrono::milliseconds(2)) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(poll);
  }
  return pred();
}

}  // namespace swiftlet::test
