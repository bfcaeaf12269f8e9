#pragma once
// The generated topic types, and the map from a type to its Fast DDS type support. The topics
// themselves are in common/topics.hpp.
// Nodes and tools only: an algorithm library must not include it; the nodes convert.

#include "AttitudeSetpointPubSubTypes.h"
#include "ClockPubSubTypes.h"
#include "FlightplanPubSubTypes.h"
#include "GroundTruthPubSubTypes.h"
#include "GuidanceStatusPubSubTypes.h"
#include "HealthPubSubTypes.h"
#include "ImuSamplePubSubTypes.h"
#include "MocapPosePubSubTypes.h"
#include "MotorCommandPubSubTypes.h"
#include "ParamPubSubTypes.h"
#include "StateEstimatePubSubTypes.h"

namespace swiftlet {

namespace msg = ::swiftlet::msg;

/// TypeSupportOf<T>::type is the generated PubSubType of topic type T.
template <class T>
struct TypeSupportOf;

/// fastddsgen 2.x calls a struct with an enum member unbounded, although an enum has a fixed size
/// on the wire and the generated maximum serialized size is exact. Fast DDS then delivers the
/// type through a transport instead of data sharing, and between processes of one host that was
/// UDP loopback (guidance/status at 512 Hz: a sendto per reader and sample). These types are
/// bounded: every string and sequence in them has a bound.
template <class Generated>
struct EnumBoundedPubSubType : Generated {
  bool is_bounded() const override { return true; }
};

#define SWIFTLET_TYPE_SUPPORT_AS(T, Support)                  \
  template <>                                                 \
  struct TypeSupportOf<msg::T> {                              \
    using type = Support;                                     \
    static constexpr const char* name = "swiftlet::msg::" #T; \
  };
#define SWIFTLET_TYPE_SUPPORT(T) SWIFTLET_TYPE_SUPPORT_AS(T, msg::T##PubSubType)
SWIFTLET_TYPE_SUPPORT(GroundTruth)
SWIFTLET_TYPE_SUPPORT(ImuSample)
SWIFTLET_TYPE_SUPPORT(MocapPose)
SWIFTLET_TYPE_SUPPORT(StateEstimate)
SWIFTLET_TYPE_SUPPORT(AttitudeSetpoint)
SWIFTLET_TYPE_SUPPORT_AS(GuidanceStatus, EnumBoundedPubSubType<msg::GuidanceStatusPubSubType>)
SWIFTLET_TYPE_SUPPORT(MotorCommand)
SWIFTLET_TYPE_SUPPORT(Flightplan)
SWIFTLET_TYPE_SUPPORT_AS(Health, EnumBoundedPubSubType<msg::HealthPubSubType>)
SWIFTLET_TYPE_SUPPORT(Clock)
SWIFTLET_TYPE_SUPPORT(StepDone)
SWIFTLET_TYPE_SUPPORT(ParamRequest)
SWIFTLET_TYPE_SUPPORT(ParamReply)
#undef SWIFTLET_TYPE_SUPPORT
#undef SWIFTLET_TYPE_SUPPORT_AS

}  // namespace swiftlet
