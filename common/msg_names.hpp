#pragma once
// The IDL names of enumerators, for exports and echo ("GUIDANCE_BRAKE"). An enumerator this
// build does not know (a newer publisher) reads "UNKNOWN(n)", never a guess.

#include "common/messages.hpp"

#include <cstdint>
#include <string>

namespace swiftlet {

inline std::string enum_name(msg::GuidanceMode m) {
  switch (m) {
    case msg::GUIDANCE_IDLE: return "GUIDANCE_IDLE";
    case msg::GUIDANCE_ACCELERATE: return "GUIDANCE_ACCELERATE";
    case msg::GUIDANCE_TRANSITION: return "GUIDANCE_TRANSITION";
    case msg::GUIDANCE_BRAKE: return "GUIDANCE_BRAKE";
    case msg::GUIDANCE_PID: return "GUIDANCE_PID";
    case msg::GUIDANCE_HOLD: return "GUIDANCE_HOLD";
    case msg::GUIDANCE_LAND: return "GUIDANCE_LAND";
  }
  return "UNKNOWN(" + std::to_string(static_cast<std::uint32_t>(m)) + ")";
}

inline std::string enum_name(msg::HealthState s) {
  switch (s) {
    case msg::HEALTH_STARTING: return "HEALTH_STARTING";
    case msg::HEALTH_OK: return "HEALTH_OK";
    case msg::HEALTH_DEGRADED: return "HEALTH_DEGRADED";
    case msg::HEALTH_FAILSAFE: return "HEALTH_FAILSAFE";
    case msg::HEALTH_ERROR: return "HEALTH_ERROR";
  }
  return "UNKNOWN(" + std::to_string(static_cast<std::uint32_t>(s)) + ")";
}

inline std::string enum_name(msg::ParamOp op) {
  switch (op) {
    case msg::PARAM_GET: return "PARAM_GET";
    case msg::PARAM_SET: return "PARAM_SET";
  }
  return "UNKNOWN(" + std::to_string(static_cast<std::uint32_t>(op)) + ")";
}

}  // namespace swiftlet
