#pragma once
// The plant's state on the wire (msg::GroundTruth on sim/truth): the plant node publishes it, an
// `--inproc` run records it (tools/inproc/). One builder, so that both say the same.

#include "common/eigen_msg.hpp"
#include "common/messages.hpp"
#include "sim/plant.hpp"

#include <cmath>
#include <cstdint>

namespace swiftlet::plant {

/// plant's state now, stamped stamp_ns; seq is the caller's to set where no DDS writer numbers
/// samples.
inline msg::GroundTruth truth_msg(const sim::Plant& plant, std::int64_t stamp_ns) {
  const sim::PlantState& s = plant.state();
  msg::GroundTruth truth;
  truth.stamp_ns(static_cast<std::uint64_t>(stamp_ns));
  truth.p_WB(to_array(s.p_WB));
  truth.v_WB_W(to_array(s.v_WB_W));
  truth.a_WB_W(to_array(plant.a_WB_W()));
  truth.q_WB(to_array(s.q_WB));
  truth.w_WB_B(to_array(s.w_WB_B));
  truth.rotor_speed_radps(to_array(s.rotor_speed_radps));
  truth.on_ground(plant.on_ground());
  truth.touchdown_speed_mps(plant.touchdown_count() ? plant.last_touchdown_speed_mps() : std::nan(""));
  return truth;
}

}  // namespace swiftlet::plant
