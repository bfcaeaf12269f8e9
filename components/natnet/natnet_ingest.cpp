#include "components/natnet/natnet_ingest.hpp"

#include "components/natnet/optitrack_frame.hpp"

#include <cmath>
#include <cstdint>

namespace swiftlet::natnet {

namespace {

// Drop reasons besides the parser's (docs/natnet.md, What is counted).
constexpr const char* kNoVersion = "no-version";          // a frame before the server said its version
constexpr const char* kNoRigidBody = "no-rigid-body";     // the frame lacks the configured rigid body
constexpr const char* kUntracked = "untracked";           // Motive lost the rigid body (tracking-valid bit clear)
constexpr const char* kBadQuaternion = "bad-quaternion";  // orientation far from unit length
constexpr const char* kStale = "stale";                   // timestamp not after the last frame's (repeat, reorder)
constexpr const char* kBadTimestamp = "bad-timestamp";     // a frame timestamp beyond any Motive session
constexpr const char* kUnexpectedMessage = "unexpected-message";  // a message id the ingest does not take

// Motive's own latency (mid-exposure to transmit) above this is not believed: the clock
// frequency or the ticks are wrong, and the frame timestamp is used instead.
constexpr double kMaxServerLatencyS = 1.0;
// A timestamp this far behind the last one is a restarted Motive (or a new take), not a
// reordered datagram: the ingest starts over instead of dropping every frame as stale.
constexpr double kRestartBackstepS = 1.0;
// s, a year: larger frame timestamps are corrupt (and would overflow the ns clock).
constexpr double kMaxTimestampS = 3.2e7;

}  // namespace

NatNetIngest::NatNetIngest(const NatNetParams& params) : params_(params) {
  Version v;
  if (params_.version != "from-server" && parse_version(params_.version, v)) version_ = v;
}

IngestResult NatNetIngest::on_datagram(const std::uint8_t* data, std::size_t size, std::int64_t receive_ns) {
  const int id = message_id(data, size);
  if (id == kFrameOfData) return on_frame(data, size, receive_ns);
  if (id == kServerInfo) {
    ServerInfo info;
    const ParseResult r = parse_server_info(data, size, info);
    if (r != ParseResult::Ok) return {std::nullopt, to_string(r)};
    if (!is_supported(info.server.natnet)) return {std::nullopt, to_string(ParseResult::UnknownVersion)};
    server_ = info;
    if (params_.version == "from-server") version_ = info.server.natnet;
    return {};
  }
  if (id < 0) return {std::nullopt, to_string(ParseResult::Truncated)};
  // What a Motive server may say on the command channel besides the server info: taken in and
  // not counted, as it is no bad input.
  if (id == kResponse || id == kMessageString || id == kUnrecognizedRequest) return {};
  return {std::nullopt, kUnexpectedMessage};
}

IngestResult NatNetIngest::on_frame(const std::uint8_t* data, std::size_t size, std::int64_t receive_ns) {
  if (!version_) return {std::nullopt, kNoVersion};
  const ParseResult r = parse_frame(data, size, *version_, frame_);
  if (r != ParseResult::Ok) return {std::nullopt, to_string(r)};

  const RigidBody* body = nullptr;
  for (const RigidBody& b : frame_.rigid_bodies) {
    if (b.id >= 0 && std::uint32_t(b.id) == params_.rigid_body_id) {
      body = &b;
      break;
    }
  }
  if (body == nullptr) return {std::nullopt, kNoRigidBody};

  const double t_s = frame_.suffix.timestamp_s;
  if (!(std::abs(t_s) < kMaxTimestampS)) return {std::nullopt, kBadTimestamp};
  if (have_last_ && t_s <= last_timestamp_s_) {
    if (t_s > last_timestamp_s_ - kRestartBackstepS) return {std::nullopt, kStale};
    have_offset_ = false;  // a restarted server: its timestamps start again
  }
  have_last_ = true;
  last_timestamp_s_ = t_s;

  if (!body->tracking_valid()) return {std::nullopt, kUntracked};
  const Eigen::Quaterniond q_OR(double(body->qw), double(body->qx), double(body->qy), double(body->qz));
  if (std::abs(q_OR.norm() - 1.0) > 1e-2) return {std::nullopt, kBadQuaternion};

  IngestPose pose;
  pose.receive_ns = receive_ns;
  pose.stamp_ns = sample_time_ns(frame_.suffix, receive_ns);
  if (const auto sent = system_clock_ns(frame_.suffix.transmit_ticks, receive_ns)) {
    if (const auto exposed = system_clock_ns(frame_.suffix.mid_exposure_ticks, receive_ns)) {
      pose.stamp_ns = *exposed;
      pose.sent_ns = *sent;
    }
  }
  pose.rigid_body_id = params_.rigid_body_id;
  pose.frame_number = frame_.frame_number;
  pose.p_WB = optitrack_to_ned(Eigen::Vector3d(double(body->x), double(body->y), double(body->z)));
  pose.q_WB = optitrack_to_ned(q_OR.normalized());
  return {pose, {}};
}

// The camera's mid-exposure instant on the receive clock. With the server's tick clock known,
// Motive's own latency (mid-exposure to transmit, in ticks) is taken off the receive time; the
// network hop is not (it cannot be seen without synchronized clocks; on one link it is the
// smallest part). Without it, the frame timestamp (s since Motive started) is put on the
// receive clock by the smallest receive - timestamp difference seen, the frame with the least
// delay.
std::int64_t NatNetIngest::sample_time_ns(const FrameSuffix& s, std::int64_t receive_ns) {
  const std::uint64_t clock_hz = server_ ? server_->clock_hz : 0;
  if (clock_hz > 0 && s.mid_exposure_ticks > 0 && s.transmit_ticks >= s.mid_exposure_ticks) {
    const double latency_s = double(s.transmit_ticks - s.mid_exposure_ticks) / double(clock_hz);
    if (latency_s < kMaxServerLatencyS) return receive_ns - std::int64_t(std::llround(latency_s * 1e9));
  }
  const std::int64_t t_ns = std::int64_t(std::llround(s.timestamp_s * 1e9));
  const std::int64_t offset = receive_ns - t_ns;
  if (!have_offset_ || offset < offset_ns_) offset_ns_ = offset;
  have_offset_ = true;
  return t_ns + offset_ns_;
}

// With natnet.server_clock: system, a tick count as ns of this host's system clock, when it is
// plausible: not after the receive time and less than kMaxServerLatencyS before it.
std::optional<std::int64_t> NatNetIngest::system_clock_ns(std::uint64_t ticks, std::int64_t receive_ns) const {
  const std::uint64_t clock_hz = server_ ? server_->clock_hz : 0;
  // Above 10 GHz the remainder's product below could overflow; no server ticks that fast.
  if (params_.server_clock != "system" || clock_hz == 0 || clock_hz > 10'000'000'000ULL || ticks == 0) {
    return std::nullopt;
  }
  // In integers: ns since 1970 need 61 bits, more than a double carries.
  const std::uint64_t t_ns = ticks / clock_hz * 1'000'000'000ULL + ticks % clock_hz * 1'000'000'000ULL / clock_hz;
  if (t_ns > std::uint64_t(INT64_MAX)) return std::nullopt;
  const double age_s = double(receive_ns - std::int64_t(t_ns)) * 1e-9;
  if (!(age_s >= 0.0 && age_s < kMaxServerLatencyS)) return std::nullopt;
  return std::int64_t(t_ns);
}

}  // namespace swiftlet::natnet
