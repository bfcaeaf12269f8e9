#pragma once
// The topics swiftlet knows, the type of each, and a dispatch from a type name to the generated
// C++ type, so one template serves every topic tool.

#include "common/messages.hpp"

#include <string>
#include <type_traits>
#include <vector>

namespace swiftlet::tools {

template <class... Ts>
struct TypeList {};

/// Every topic type of common/messages.hpp.
using TopicTypes = TypeList<msg::GroundTruth, msg::ImuSample, msg::MocapPose, msg::StateEstimate,
                            msg::AttitudeSetpoint, msg::GuidanceStatus, msg::MotorCommand, msg::Flightplan,
                            msg::Health, msg::Clock, msg::StepDone>;

/// One row of the topics table (docs/architecture.md): the name, the type without its module
/// prefix and the QoS profile its writers and readers use.
struct KnownTopic {
  std::string name;
  std::string type;
  std::string profile;
};

/// The fixed topics of the table; `NAME/health` (any NAME) is a Health topic besides these.
const std::vector<KnownTopic>& known_topics();

/// The row of topic, `NAME/health` included; nullptr when swiftlet does not know the topic.
const KnownTopic* find_topic(const std::string& topic);

/// "sim/truth, sensors/imu, ..., NAME/health": the allowed values for an error message.
std::string known_topic_names();

/// "swiftlet::msg::GroundTruth" -> "GroundTruth"; other names unchanged.
std::string short_type_name(const std::string& type_name);

/// Short name of T, as in the topics table ("GroundTruth").
template <class T>
std::string type_name_of() {
  return short_type_name(TypeSupportOf<T>::name);
}

namespace detail {
template <class F, class T, class... Rest>
bool dispatch(const std::string& type, F& f, TypeList<T, Rest...>) {
  if (type == type_name_of<T>()) {
    f(std::type_identity<T>{});
    return true;
  }
  if constexpr (sizeof...(Rest) > 0) {
    return dispatch(type, f, TypeList<Rest...>{});
  } else {
    return false;
  }
}
}  // namespace detail

/// Calls f(std::type_identity<T>{}) for the type of TopicTypes whose short name is type; false
/// when none is.
template <class F>
bool dispatch_type(const std::string& type, F&& f) {
  return detail::dispatch(type, f, TopicTypes{});
}

}  // namespace swiftlet::tools
