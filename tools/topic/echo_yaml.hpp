#pragma once
#include "common/msg_names.hpp"
// Readable YAML of every topic type: each field by its IDL name, fixed arrays as flow lists,
// enums by their IDL enumerator name, sequences of structs as block lists.

#include "common/messages.hpp"

#include <string>

namespace swiftlet::tools {

/// The sample as a YAML mapping, one field a line, ending in a newline (no document marker).
std::string to_yaml(const msg::GroundTruth& s);
std::string to_yaml(const msg::ImuSample& s);
std::string to_yaml(const msg::MocapPose& s);
std::string to_yaml(const msg::StateEstimate& s);
std::string to_yaml(const msg::AttitudeSetpoint& s);
std::string to_yaml(const msg::GuidanceStatus& s);
std::string to_yaml(const msg::MotorCommand& s);
std::string to_yaml(const msg::Flightplan& s);
std::string to_yaml(const msg::Health& s);
std::string to_yaml(const msg::Clock& s);
std::string to_yaml(const msg::StepDone& s);

/// IDL enumerator name ("GUIDANCE_BRAKE"); "UNKNOWN(<n>)" for a value outside the enum.

/// A double as YAML: shortest text that reads back to the same value; .nan, .inf, -.inf.
std::string yaml_number(double v);
/// A string as a double-quoted YAML scalar, escaping quotes, backslashes and control bytes.
std::string yaml_string(const std::string& s);

}  // namespace swiftlet::tools
