#pragma once
// The estimate on the wire (msg::StateEstimate on estimator/state): the estimator node publishes
// it, an `--inproc` run records it (tools/inproc/). One builder, so that both say the same.
// For the node and the tools: the estimator library itself never includes it (no DDS types).

#include "common/eigen_msg.hpp"
#include "common/messages.hpp"
#include "components/estimator/estimator_types.hpp"

#include <cstdint>
#include <string>

namespace swiftlet::estimator {

/// The estimate e as writer publishes it with its ownership strength; seq is the caller's to set
/// where no DDS writer numbers samples.
inline msg::StateEstimate state_msg(const Estimate& e, const std::string& writer, std::int32_t strength) {
  msg::StateEstimate out;
  out.stamp_ns(static_cast<std::uint64_t>(e.filter.stamp_ns));
  out.origin_ns(static_cast<std::uint64_t>(e.origin_ns));
  out.p_WB(to_array(e.filter.p_WB));
  out.v_WB_W(to_array(e.filter.v_WB_W));
  out.a_WB_W(to_array(e.filter.a_WB_W));
  out.q_WB(to_array(e.filter.q_WB));
  out.w_WB_B(to_array(e.filter.w_WB_B));
  out.position_trusted(e.position_trusted);
  out.mocap_age_s(e.mocap_age_s);
  out.writer(writer.substr(0, 31));
  out.strength(static_cast<std::uint32_t>(strength));
  return out;
}

}  // namespace swiftlet::estimator
