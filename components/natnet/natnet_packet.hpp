#pragma once
// NatNet packets as Motive streams them (NatNet 3.0, 3.1, 4.0, 4.1): a bounds-checked
// little-endian reader and the parsers of NAT_FRAMEOFDATA, NAT_CONNECT and NAT_SERVERINFO. No
// sockets and no DDS: the ingest node (natnet_node.cpp) and the mock Motive server
// (components/mocap/) do the I/O. The layout is described field by field in docs/natnet.md.
//
// Every packet: u16 message id, u16 payload byte count, payload. All integers and floats are
// little-endian; a parse never reads outside the bytes it is given, whatever they contain.

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace swiftlet::natnet {

/// Message ids of the NatNet protocol that swiftlet speaks.
enum MessageId : std::uint16_t {
  kConnect = 0,      // client -> server, command port: "tell me who you are"
  kServerInfo = 1,   // server -> client: application and NatNet version, clock, data port
  kResponse = 3,     // server -> client: the answer to a request (the ingest sends none)
  kFrameOfData = 7,  // server -> client, data port: one frame of mocap data
  kMessageString = 8,  // server -> client: a text message
  kKeepAlive = 10,   // client -> server (unicast): keep streaming to me
  kUnrecognizedRequest = 100,  // server -> client: it did not understand what we sent
};

inline constexpr std::size_t kHeaderBytes = 4;        // message id + payload byte count
inline constexpr std::size_t kMaxPayloadBytes = 65535;  // the u16 byte count's range
inline constexpr std::size_t kNameBytes = 256;         // fixed name field of sender records
inline constexpr std::size_t kMaxStringBytes = 256;    // a marker set name with its terminator

/// NatNet protocol version (major.minor; build and revision are carried, not interpreted).
struct Version {
  std::uint8_t major = 0;
  std::uint8_t minor = 0;
  std::uint8_t build = 0;
  std::uint8_t revision = 0;

  /// 4.1 and later put a byte count after each section's item count, and add the asset section
  /// and the precision timestamp.
  bool has_byte_counts() const { return major > 4 || (major == 4 && minor >= 1); }
  bool operator==(const Version& o) const { return major == o.major && minor == o.minor; }
};

/// The versions whose frame layout the parser knows.
bool is_supported(const Version& v);
/// "4.1"
std::string to_string(const Version& v);
/// "3.0", "3.1", "4.0", "4.1" (also "4.1.0.0"); false on anything else.
bool parse_version(const std::string& text, Version& out);

/// Why a packet was refused; Ok when it was parsed. to_string() gives the Health drop reason.
enum class ParseResult {
  Ok,
  Truncated,          // the datagram ends before the header's byte count or a field says
  LengthMismatch,     // the datagram is longer than its header's byte count
  WrongMessageId,     // not the message asked for
  ByteCountOverrun,   // a 4.1 section byte count points past the end of the packet
  ByteCountMismatch,  // a 4.1 section's items do not fill exactly its byte count
  BadCount,           // a negative item count
  BadString,          // a name longer than kMaxStringBytes or without its terminator
  UnknownVersion,     // a NatNet version the parser does not know
  NonFinite,          // NaN or infinity in a rigid body's pose or in the frame timestamp
  TrailingBytes,      // bytes left after the end-of-data tag
};
const char* to_string(ParseResult r);

/// Little-endian reads over [data, data + size). A read past the end fails, reads nothing and
/// leaves the reader failed; every later read fails too, so a parser checks once per record.
class Reader {
 public:
  Reader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool u8(std::uint8_t& v);
  bool u16(std::uint16_t& v);
  bool i16(std::int16_t& v);
  bool u32(std::uint32_t& v);
  bool i32(std::int32_t& v);
  bool u64(std::uint64_t& v);
  bool f32(float& v);
  bool f64(double& v);
  /// n raw bytes.
  bool bytes(std::uint8_t* out, std::size_t n);
  /// A NUL-terminated string of at most max_bytes including the NUL.
  bool cstring(std::string& v, std::size_t max_bytes);
  bool skip(std::size_t n);
  /// A reader over the next n bytes (which this one skips); failed when fewer remain.
  Reader sub(std::size_t n);

  std::size_t remaining() const { return failed_ ? 0 : size_ - pos_; }
  std::size_t position() const { return pos_; }
  bool failed() const { return failed_; }
  /// Why the last failure happened: Truncated, or BadString for an overlong name.
  ParseResult failure() const { return failure_; }

 private:
  bool take(std::size_t n, const std::uint8_t*& at);

  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
  bool failed_ = false;
  ParseResult failure_ = ParseResult::Ok;
};

/// A marker position in Optitrack world axes (m).
struct Marker {
  float x = 0, y = 0, z = 0;
};

struct MarkerSet {
  std::string name;
  std::vector<Marker> markers;
};

/// A rigid body (also a skeleton bone, an asset's rigid body): pose in Optitrack world axes.
struct RigidBody {
  std::int32_t id = 0;
  float x = 0, y = 0, z = 0;              // m
  float qx = 0, qy = 0, qz = 0, qw = 1;   // rigid body -> Optitrack world
  float mean_error = 0;                   // m, mean marker error
  std::int16_t params = 0;                // bit 0x01: tracking valid in this frame

  bool tracking_valid() const { return (params & 0x01) != 0; }
};
inline constexpr std::int16_t kTrackingValid = 0x01;

struct Skeleton {
  std::int32_t id = 0;
  std::vector<RigidBody> bones;
};

/// A labelled marker (also an asset's marker).
struct LabeledMarker {
  std::int32_t id = 0;      // model id (high 16 bits) and marker id (low 16 bits)
  float x = 0, y = 0, z = 0;  // m
  float size = 0;           // m
  std::int16_t params = 0;  // occluded 0x01, point-cloud solved 0x02, model solved 0x04, ...
  float residual = 0;       // m
};

/// A trained markerset asset (4.1 and later).
struct Asset {
  std::int32_t id = 0;
  std::vector<RigidBody> rigid_bodies;
  std::vector<LabeledMarker> markers;
};

/// A force plate or another analog device: per channel, the samples of this frame.
struct AnalogDevice {
  std::int32_t id = 0;
  std::vector<std::vector<float>> channels;
};

struct FrameSuffix {
  std::uint32_t timecode = 0;
  std::uint32_t timecode_sub = 0;
  double timestamp_s = 0.0;                   // s, Motive's frame time since it started
  std::uint64_t mid_exposure_ticks = 0;       // server clock ticks (ServerInfo::clock_hz)
  std::uint64_t data_received_ticks = 0;      // server clock ticks: camera data reached Motive
  std::uint64_t transmit_ticks = 0;           // server clock ticks: the frame was sent
  std::uint32_t precision_s = 0;              // s, 4.1 and later (PTP time; 0 when absent)
  std::uint32_t precision_fraction = 0;       // 1/2^32 s, 4.1 and later
  std::int16_t params = 0;                    // recording 0x01, tracked models changed 0x02
  std::int32_t end_of_data = 0;               // the end-of-data tag (0)
};

struct Frame {
  std::int32_t frame_number = 0;
  std::vector<MarkerSet> marker_sets;
  std::vector<Marker> other_markers;  // legacy unlabelled markers
  std::vector<RigidBody> rigid_bodies;
  std::vector<Skeleton> skeletons;
  std::vector<Asset> assets;  // 4.1 and later
  std::vector<LabeledMarker> labeled_markers;
  std::vector<AnalogDevice> force_plates;
  std::vector<AnalogDevice> devices;
  FrameSuffix suffix;
};

struct ParseOptions {
  /// Keep only the rigid bodies and the suffix. A 4.1 frame's other sections are then skipped by
  /// their byte counts (bounds still checked); a 3.x or 4.0 frame's are walked and discarded.
  bool rigid_bodies_only = false;
};

/// The message id of a packet, or -1 when it is shorter than a header.
int message_id(const std::uint8_t* data, std::size_t size);

/// Parses one NAT_FRAMEOFDATA datagram of NatNet version v into out (cleared first). A result
/// other than Ok leaves out in an unspecified but valid state.
ParseResult parse_frame(const std::uint8_t* data, std::size_t size, const Version& v, Frame& out,
                        const ParseOptions& options = {});

/// The sender record that begins NAT_CONNECT and NAT_SERVERINFO payloads.
struct Sender {
  std::string name;                          // application name, at most 255 characters
  std::array<std::uint8_t, 4> app_version{};  // application version
  Version natnet;                            // NatNet version the sender speaks
};

/// NAT_CONNECT: the client's sender record (a bare "Ping" payload of old clients also parses,
/// with a zero version).
struct ConnectRequest {
  Sender client;
};

/// NAT_SERVERINFO: who the server is and how it streams.
struct ServerInfo {
  Sender server;
  std::uint64_t clock_hz = 0;              // Hz, frequency of the suffix's tick timestamps
  std::uint16_t data_port = 0;             // UDP port frames are sent to
  bool multicast = false;                  // frames go to multicast_group, else unicast
  std::array<std::uint8_t, 4> multicast_group{};
};
inline constexpr std::size_t kSenderBytes = kNameBytes + 8;
inline constexpr std::size_t kServerInfoBytes = kSenderBytes + 8 + 2 + 1 + 4;

ParseResult parse_connect(const std::uint8_t* data, std::size_t size, ConnectRequest& out);
ParseResult parse_server_info(const std::uint8_t* data, std::size_t size, ServerInfo& out);

}  // namespace swiftlet::natnet
