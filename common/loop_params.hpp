#pragma once
// A node's main loop as parameters, the same keys in every component that has them: its rate,
// what runs it (`trigger`) and, for a node that follows an owned topic, the ownership lease; and
// add_loop(), which adds the loop they describe to the executor. No DDS: the node fires the
// returned trigger from its subscribers.

#include "common/executor.hpp"

#include <string>

namespace swiftlet {

/// What differs between components: the rate's key, range and meaning, what wakes the loop in
/// event mode, and the lease's meaning (null: the component has no lease key).
struct LoopKeys {
  const char* rate_key;
  double min_hz;
  double max_hz;
  const char* rate_doc;
  const char* trigger_doc;
  const char* lease_doc = nullptr;
};

/// Loop parameters; a component's params struct holds one and visits it with its LoopKeys.
struct LoopParams {
  double rate_hz = 512.0;            // Hz, the loop's rate (its upper bound in event mode is 4x)
  std::string trigger = "periodic";  // "periodic" (poll at rate_hz) or "event" (on each input)
  double ownership_lease_s = 0.02;   // s, a writer of an owned topic silent this long loses it

  bool event() const { return trigger == "event"; }

  template <class V>
  void visit(V& v, const LoopKeys& k) {
    v.number(k.rate_key, rate_hz, k.min_hz, k.max_hz, k.rate_doc);
    v.choice("trigger", trigger, {"periodic", "event"}, k.trigger_doc);
    if (k.lease_doc) v.number("ownership_lease_s", ownership_lease_s, 0.001, 5.0, k.lease_doc);
  }
};

/// Adds the loop `name` running body: periodic at rate_hz, or, with trigger event, run on each
/// fire of the returned trigger at most kEventMaxRateFactor times the rate (and at the rate
/// without input). The trigger of a periodic loop does nothing.
inline LoopTrigger add_loop(Executor& executor, const std::string& name, const LoopParams& p, LoopFn body) {
  if (p.event()) return executor.add_triggered(name, p.rate_hz, kEventMaxRateFactor * p.rate_hz, std::move(body));
  executor.add_periodic(name, p.rate_hz, std::move(body));
  return LoopTrigger{};
}

}  // namespace swiftlet
