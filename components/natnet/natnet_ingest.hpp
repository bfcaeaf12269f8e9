#pragma once
// The NatNet ingest as an algorithm: datagrams in, a NED pose of the chosen rigid body or the
// reason it was dropped out. No sockets, no DDS (the node, natnet_node.cpp, does both), so the
// unit tests drive it with written packets and made-up receive times.

#include "components/natnet/natnet_packet.hpp"
#include "components/natnet/natnet_params.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swiftlet::natnet {

/// One pose of the configured rigid body, in NED.
struct IngestPose {
  std::int64_t stamp_ns = 0;                                // ns, sample time (receive clock)
  std::int64_t receive_ns = 0;                              // ns, when the datagram was read
  std::int64_t sent_ns = 0;                                 // ns, when the server sent it (server_clock: system); 0 unknown
  std::uint32_t rigid_body_id = 0;                          // -, Motive's Streaming ID
  std::int32_t frame_number = 0;                            // -, Motive's frame number
  Eigen::Vector3d p_WB{Eigen::Vector3d::Zero()};            // m, NED
  Eigen::Quaterniond q_WB{Eigen::Quaterniond::Identity()};  // body FRD -> world NED
};

/// What became of one datagram: a pose, or the drop reason counted in Health (empty: neither,
/// a server info that was taken in).
struct IngestResult {
  std::optional<IngestPose> pose;
  std::string drop;  // a ParseResult name, or one of the reasons in natnet_ingest.cpp
};

class NatNetIngest {
 public:
  /// params must pass swiftlet::params::check.
  explicit NatNetIngest(const NatNetParams& params);

  /// A datagram from the data port (or, in unicast, the command port), read at receive_ns on
  /// the clock samples are stamped with.
  IngestResult on_datagram(const std::uint8_t* data, std::size_t size, std::int64_t receive_ns);
  IngestResult on_datagram(const std::vector<std::uint8_t>& d, std::int64_t receive_ns) {
    return on_datagram(d.data(), d.size(), receive_ns);
  }

  /// The NatNet version frames are parsed with: the configured one, else the server's once its
  /// server info came; nullopt until then.
  std::optional<Version> version() const { return version_; }
  /// The server's info, once it answered.
  const std::optional<ServerInfo>& server() const { return server_; }

 private:
  IngestResult on_frame(const std::uint8_t* data, std::size_t size, std::int64_t receive_ns);
  std::int64_t sample_time_ns(const FrameSuffix& s, std::int64_t receive_ns);
  std::optional<std::int64_t> system_clock_ns(std::uint64_t ticks, std::int64_t receive_ns) const;

  NatNetParams params_;
  std::optional<Version> version_;
  std::optional<ServerInfo> server_;
  Frame frame_;
  bool have_last_ = false;
  double last_timestamp_s_ = 0.0;
  bool have_offset_ = false;
  std::int64_t offset_ns_ = 0;  // receive clock - Motive timestamp, smallest seen
};

}  // namespace swiftlet::natnet
