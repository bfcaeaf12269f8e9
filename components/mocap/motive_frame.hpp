#pragma once
// A mocap sample as the NatNet frame a Motive server would send for it: what the mock Motive
// server (mocap_node.cpp, output: natnet) writes, with the inverse of the ingest's conversion
// (components/natnet/optitrack_frame.hpp).

#include "components/mocap/mocap_source.hpp"
#include "components/natnet/natnet_packet.hpp"

#include <cstdint>

namespace swiftlet::mocap {

/// The server's tick clock: nanoseconds of the stamp clock, so that the ingest's latency
/// correction (transmit - mid-exposure ticks) gives back the sample's own time.
inline constexpr std::uint64_t kMotiveClockHz = 1'000'000'000;

/// The frame for sample s: one rigid body with the sample's id and pose in Optitrack axes
/// (tracking-valid bit clear and a zero pose when untracked); timestamp in s since epoch_ns;
/// mid-exposure ticks at the sample time, transmit ticks at transmit_ns.
natnet::Frame motive_frame(const PoseSample& s, std::int64_t epoch_ns, std::int64_t transmit_ns);

}  // namespace swiftlet::mocap
