#pragma once
#include "components/mocap/mocap_params.hpp"

namespace swiftlet::mocap {

/// Parameters of the mocap process: the source model plus how the node runs it.
struct MocapNodeParams {
  double loop_rate_hz = 1000.0;   // Hz, loop that samples truth and releases delayed samples
  MocapParams mocap;

  template <class V>
  void visit(V& v) {
    v.number("loop_rate_hz", loop_rate_hz, 10.0, 10000.0,
             "Hz, node loop: feeds new truth and releases samples whose delivery time has come");
    v.group("mocap", mocap);
  }

  std::string validate() const {
    const std::string e = mocap.validate();
    return e.empty() ? e : "in group 'mocap': " + e;
  }
};

}  // namespace swiftlet::mocap
