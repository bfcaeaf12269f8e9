#pragma once
// A mocap sample on the wire (msg::MocapPose on mocap/pose, the direct path): the mocap node
// publishes it, an `--inproc` run records it (tools/inproc/). One builder, so that both say the
// same. For the node and the tools: the mocap library itself never includes it (no DDS types).

#include "common/eigen_msg.hpp"
#include "common/messages.hpp"
#include "components/mocap/mocap_source.hpp"

#include <cstdint>

namespace swiftlet::mocap {

/// Sample s as the mock publishes it: it is the origin of downstream latency; seq is the caller's
/// to set where no DDS writer numbers samples.
inline msg::MocapPose pose_msg(const PoseSample& s) {
  msg::MocapPose m;
  m.stamp_ns(static_cast<std::uint64_t>(s.stamp_ns));
  m.origin_ns(static_cast<std::uint64_t>(s.stamp_ns));
  m.rigid_body_id(s.rigid_body_id);
  m.p_WB(to_array(s.p_WB));
  m.q_WB(to_array(s.q_WB));
  m.tracked(s.tracked);
  return m;
}

}  // namespace swiftlet::mocap
