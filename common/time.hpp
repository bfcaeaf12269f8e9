#pragma once
// The clocks and ns/s conversions. Component code must not call these clocks: the executor
// (common/executor.hpp) gives it the time.
#include <cstdint>
#include <ctime>

namespace swiftlet {

inline constexpr std::int64_t kNsPerS = 1'000'000'000;

/// CLOCK_MONOTONIC in ns: what loops are scheduled on.
inline std::int64_t monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return std::int64_t(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

/// CLOCK_REALTIME in ns: what samples are stamped with in real-time mode, so stamps compare
/// across processes (and hosts with synchronized clocks).
inline std::int64_t system_ns() {
  timespec ts{};
  clock_gettime(CLOCK_REALTIME, &ts);
  return std::int64_t(ts.tv_sec) * kNsPerS + ts.tv_nsec;
}

inline double ns_to_s(std::int64_t ns) { return double(ns) * 1e-9; }
inline std::int64_t s_to_ns(double s) { return std::int64_t(s * 1e9); }

}  // namespace swiftlet
