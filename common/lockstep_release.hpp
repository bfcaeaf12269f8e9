#pragma once
// Which of a reader's arrived samples a lockstep tick makes visible. Standard library only.

#include <algorithm>
#include <cstddef>
#include <cstdint>

namespace swiftlet {

/// Puts the `n` samples published first at the front of `pending` (a deque or vector of
/// entries with a `source_ns`, the writer's CLOCK_REALTIME at write()), keeping each writer's
/// order. With one writer, arrival order is publication order. With two (a hot standby), a
/// sample one writer publishes in this tick can overtake one the other published in the tick
/// before, since they come over different sockets: releasing the first n by arrival then picks
/// a different sample in some runs. The writers' clocks give the order that counts: every
/// participant of a lockstep run is on one host, and a sample of the tick before was written
/// before its writer's StepDone, which the master had before it sent this tick.
template <class Pending>
void order_for_release(Pending& pending, std::size_t n) {
  if (pending.size() <= n || n == 0) return;  // all of them, or none: arrival order stays
  std::stable_sort(pending.begin(), pending.end(), [](const auto& a, const auto& b) { return a.source_ns < b.source_ns; });
}

/// How many of `pending` were written before `before_ns` (the writers' clock, as `source_ns`);
/// every one when before_ns is 0. A follower waits until the samples a tick counts are in by this
/// rather than by how many arrived: a counted sample of one writer can still be on its way (a
/// writer that has just matched the reader resends its history) while the other writer's sample
/// of this very tick is in, and counting arrivals would then release the wrong one.
template <class Pending>
std::size_t written_before(const Pending& pending, std::int64_t before_ns) {
  if (before_ns == 0) return pending.size();
  return static_cast<std::size_t>(
      std::count_if(pending.begin(), pending.end(), [&](const auto& s) { return s.source_ns < before_ns; }));
}

}  // namespace swiftlet
