#include "tools/topic/topic_types.hpp"

namespace swiftlet::tools {

const std::vector<KnownTopic>& known_topics() {
  static const std::vector<KnownTopic> table{
      {topics::kTruth, "GroundTruth", "sensor"},
      {topics::kImu, "ImuSample", "sensor"},
      {topics::kMocapPose, "MocapPose", "sensor"},
      {topics::kState, "StateEstimate", "estimate"},
      {topics::kAttitudeSetpoint, "AttitudeSetpoint", "command"},
      {topics::kGuidanceStatus, "GuidanceStatus", "sensor"},
      {topics::kMotorCommand, "MotorCommand", "command"},
      {topics::kFlightplan, "Flightplan", "state"},
      {topics::kClock, "Clock", "lockstep"},
      {topics::kStepDone, "StepDone", "lockstep"},
  };
  return table;
}

const KnownTopic* find_topic(const std::string& topic) {
  for (const auto& t : known_topics()) {
    if (t.name == topic) return &t;
  }
  static const std::string suffix = "/health";
  if (topic.size() > suffix.size() && topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) == 0) {
    // One row per component would need the component list; every NAME/health shares this one.
    static const KnownTopic health{"NAME/health", "Health", "health"};
    return &health;
  }
  return nullptr;
}

std::string known_topic_names() {
  std::string s;
  for (const auto& t : known_topics()) s += t.name + ", ";
  return s + "NAME/health";
}

std::string short_type_name(const std::string& type_name) {
  static const std::string prefix = "swiftlet::msg::";
  if (type_name.rfind(prefix, 0) == 0) return type_name.substr(prefix.size());
  return type_name;
}

}  // namespace swiftlet::tools
