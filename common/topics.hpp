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
  /// Recorded by the recorder (the lockstep protocol's own topics are not).
  bool recorded = true;

  operator std::string() const { return name; }
  bool operator==(std::string_view other) const { return other == name; }
};

namespace topics {
inline constexpr Topic<msg::GroundTruth> kTruth{"sim/truth", "sensor", "sensor", "plant",
                                                "mocap, recorder, launcher, attitude (attitude_source: truth)"};
inline constexpr Topic<msg::ImuSample> kImu{"sensors/imu", "sensor", "sensor", "plant", "estimator, attitude, recorder"};
inline constexpr Topic<msg::MocapPose> kMocapPose{"mocap/pose", "sensor", "sensor", "mocap (output: dds) or natnet",
                                                "estimator, recorder"};
inline constexpr Topic<msg::StateEstimate> kState{"estimator/state", "estimate", "estimate",
                                                  "estimator (and a standby)", "guidance, attitude, recorder"};
inline constexpr Topic<msg::AttitudeSetpoint> kAttitudeSetpoint{
    "guidance/attitude_setpoint", "command", "command", "guidance (and a standby, or swiftlet demo --steps)",
    "attitude, recorder"};
inline constexpr Topic<msg::GuidanceStatus> kGuidanceStatus{"guidance/status", "status", "sensor", "guidance",
                                                            "recorder, launcher, a peer guidance"};
inline constexpr Topic<msg::MotorCommand> kMotorCommand{"attitude/motor_command", "command", "command", "attitude",
                                                        "plant, recorder"};
inline constexpr Topic<msg::Flightplan> kFlightplan{"mission/flightplan", "state", "state", "launcher (or an operator)",
                                                    "guidance, recorder"};
inline constexpr Topic<msg::ParamRequest> kParamRequest{
    "param/request", "service", "service", "swiftlet param, swiftlet ctl, launcher (set faults)",
    "every process (its own name), launcher (ctl), recorder"};
inline constexpr Topic<msg::ParamReply> kParamReply{"param/reply", "service", "service", "every process, launcher",
                                                    "the asking tool, recorder"};
inline constexpr Topic<msg::Clock> kClock{"sim/clock", "lockstep", "lockstep", "plant (clock master)",
                                          "every follower", false};
inline constexpr Topic<msg::StepDone> kStepDone{"sim/step_done", "lockstep", "lockstep", "every follower",
                                                "plant, launcher", false};
/// Every process's Health, on "NAME/health" (health(NAME)); the recorder records those of the
/// components it is told (health_of).
inline constexpr Topic<msg::Health> kHealth{"NAME/health", "health", "health", "every process",
                                            "launcher, recorder"};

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
