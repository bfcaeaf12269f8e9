#pragma once
#include "components/mocap/mocap_params.hpp"
#include "components/natnet/natnet_params.hpp"

namespace swiftlet::mocap {

/// Parameters of the mocap process: the source model plus how the node runs it.
struct MocapNodeParams {
  double loop_rate_hz = 1000.0;   // Hz, loop that samples truth and releases delayed samples
  std::string output = "dds";     // "dds": publish mocap/pose; "natnet": be a Motive server over UDP
  MocapParams mocap;
  natnet::NatNetServerParams natnet;  // the mock Motive server (output: natnet)

  template <class V>
  void visit(V& v) {
    v.number("loop_rate_hz", loop_rate_hz, 10.0, 10000.0,
             "Hz, node loop: feeds new truth and releases samples whose delivery time has come");
    v.choice("output", output, {"dds", "natnet"},
             "dds: publish mocap/pose directly; natnet: send NatNet frames over UDP as Motive does (real time only)");
    v.group("mocap", mocap);
    v.group("natnet", natnet);
  }

  std::string validate() const {
    if (const std::string e = mocap.validate(); !e.empty()) return "in group 'mocap': " + e;
    if (const std::string e = natnet.validate(); !e.empty()) return "in group 'natnet': " + e;
    return {};
  }
};

}  // namespace swiftlet::mocap
