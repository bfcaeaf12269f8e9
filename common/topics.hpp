#pragma once
// The topic registry: every topic's name, type, QoS profile and who writes and reads it, once.
// Nodes create their readers and writers from these entries (Node::publisher, Node::subscriber),
// the recorder records them, `swiftlet topic` lists and echoes them and the exporters name their
// profiles from here; docs/architecture.md (Topics) is the same table for people. No DDS here.

#include "common/messages.hpp"

#include <string>
#include <string_view>
#include <tuple>

namespace swiftlet {

/// One topic of the system; T is its generated type.
template <class T>
struct Topic {
  using type = T;
  const char* name;
  const char* profile;         // QoS profile of its writers (deploy/dds/swiftlet_qos.xml)
  const char* reader_profile;  // of its readers; the writers' one but for guidance/status
  const char* writers;         // the processes that write it (docs/architecture.md, Process graph)
  const char* readers;         // the processes that read it
  // Who may write and who may read it under DDS-Security (common/topic_access.hpp turns these
  // into each process's permissions): process kinds, space-separated, from kProcessKinds; "*" is
  // every process of a run (not the operator). Nothing else grants access to a topic.
  const char* may_write;
  const char* may_read;
  /// Recorded by the recorder (the lockstep protocol's own topics are not).
  bool recorded = true;

  operator std::string() const { return name; }
  bool operator==(std::string_view other) const { return other == name; }
};

namespace topics {
inline constexpr Topic<msg::GroundTruth> kTruth{"sim/truth", "sensor", "sensor", "plant",
                                                "mocap, recorder, launcher, attitude (attitude_source: truth)", "plant", "mocap attitude recorder launcher operator"};
inline constexpr Topic<msg::ImuSample> kImu{"sensors/imu", "sensor", "sensor", "plant", "estimator, attitude, recorder", "plant", "estimator attitude recorder operator"};
inline constexpr Topic<msg::MocapPose> kMocapPose{"mocap/pose", "sensor", "sensor", "mocap (output: dds) or natnet",
                                                "estimator, recorder", "mocap natnet", "estimator recorder operator"};
inline constexpr Topic<msg::StateEstimate> kState{"estimator/state", "estimate", "estimate",
                                                  "estimator (and a standby)", "guidance, attitude, recorder", "estimator", "guidance attitude recorder operator"};
inline constexpr Topic<msg::AttitudeSetpoint> kAttitudeSetpoint{
    "guidance/attitude_setpoint", "command", "command", "guidance (and a standby, or swiftlet demo --steps)",
    "attitude, recorder", "guidance", "attitude recorder operator"};
inline constexpr Topic<msg::GuidanceStatus> kGuidanceStatus{"guidance/status", "status", "sensor", "guidance",
                                                            "recorder, launcher, a peer guidance", "guidance", "guidance recorder launcher operator"};
inline constexpr Topic<msg::MotorCommand> kMotorCommand{"attitude/motor_command", "command", "command", "attitude",
                                                        "plant, recorder", "attitude", "plant recorder operator"};
inline constexpr Topic<msg::Flightplan> kFlightplan{"mission/flightplan", "state", "state", "launcher (or an operator)",
                                                    "guidance, recorder", "launcher operator", "guidance recorder operator"};
inline constexpr Topic<msg::ParamRequest> kParamRequest{
    "param/request", "service", "service", "swiftlet param, swiftlet ctl, launcher (set faults)",
    "every process (its own name), launcher (ctl), recorder", "launcher operator", "* operator"};
inline constexpr Topic<msg::ParamReply> kParamReply{"param/reply", "service", "service", "every process, launcher",
                                                    "the asking tool, recorder", "*", "launcher recorder operator"};
inline constexpr Topic<msg::Clock> kClock{"sim/clock", "lockstep", "lockstep", "plant (clock master)",
                                          "every follower", "plant", "*", false};
inline constexpr Topic<msg::StepDone> kStepDone{"sim/step_done", "lockstep", "lockstep", "every follower",
                                                "plant, launcher", "*", "plant launcher", false};
/// Every process's Health, on "NAME/health" (health(NAME)); the recorder records those of the
/// components it is told (health_of).
inline constexpr Topic<msg::Health> kHealth{"NAME/health", "health", "health", "every process",
                                            "launcher, recorder", "*", "launcher recorder operator"};

/// The topic of component's Health.
inline std::string health(const std::string& component) { return component + "/health"; }

/// Every entry, in the order of docs/architecture.md (Topics) but Health last.
inline constexpr auto kAll = std::make_tuple(kTruth, kImu, kMocapPose, kState, kAttitudeSetpoint, kGuidanceStatus,
                                             kMotorCommand, kFlightplan, kParamRequest, kParamReply, kClock,
                                             kStepDone, kHealth);

/// Calls f(entry) for every entry of kAll.
template <class F>
void for_each(F&& f) {
  std::apply([&](const auto&... t) { (f(t), ...); }, kAll);
}
}  // namespace topics

}  // namespace swiftlet
