#pragma once
#include "components/natnet/natnet_params.hpp"

namespace swiftlet::natnet {

/// Parameters of the NatNet ingest process: how often it polls its sockets, and the stream.
struct NatNetNodeParams {
  double loop_rate_hz = 1000.0;  // Hz, loop that polls the sockets (frames wait at most one period)
  NatNetParams natnet;

  template <class V>
  void visit(V& v) {
    v.number("loop_rate_hz", loop_rate_hz, 10.0, 10000.0,
             "Hz, node loop: polls the data and command sockets and publishes each new pose");
    v.group("natnet", natnet);
  }

  std::string validate() const {
    const std::string e = natnet.validate();
    return e.empty() ? e : "in group 'natnet': " + e;
  }
};

}  // namespace swiftlet::natnet
