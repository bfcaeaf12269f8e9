#pragma once
// guidance::Mode on the wire (msg::GuidanceMode) and back: the node publishes it, tools that
// read recordings take it back. The wire has IDLE and LAND besides, which the library's modes
// have no counterpart for: they come back as Hold.
// For the node and the tools: the guidance library itself never includes it (no DDS types).

#include "common/messages.hpp"
#include "components/guidance/types.hpp"

namespace swiftlet::guidance {

inline msg::GuidanceMode to_msg(Mode m) {
  switch (m) {
    case Mode::Accelerate: return msg::GUIDANCE_ACCELERATE;
    case Mode::Transition: return msg::GUIDANCE_TRANSITION;
    case Mode::Brake: return msg::GUIDANCE_BRAKE;
    case Mode::Pid: return msg::GUIDANCE_PID;
    case Mode::Hold: return msg::GUIDANCE_HOLD;
  }
  return msg::GUIDANCE_HOLD;
}

inline Mode mode_from_msg(msg::GuidanceMode m) {
  switch (m) {
    case msg::GUIDANCE_ACCELERATE: return Mode::Accelerate;
    case msg::GUIDANCE_TRANSITION: return Mode::Transition;
    case msg::GUIDANCE_BRAKE: return Mode::Brake;
    case msg::GUIDANCE_PID: return Mode::Pid;
    default: return Mode::Hold;
  }
}

}  // namespace swiftlet::guidance
