#include "components/natnet/natnet_packet.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace swiftlet::natnet {

bool is_supported(const Version& v) { return (v.major == 3 || v.major == 4) && v.minor <= 1; }

std::string to_string(const Version& v) { return std::to_string(v.major) + "." + std::to_string(v.minor); }

bool parse_version(const std::string& text, Version& out) {
  for (const char* known : {"3.0", "3.1", "4.0", "4.1"}) {
    if (text == known || text == std::string(known) + ".0.0") {
      out = Version{std::uint8_t(known[0] - '0'), std::uint8_t(known[2] - '0'), 0, 0};
      return true;
    }
  }
  return false;
}

const char* to_string(ParseResult r) {
  switch (r) {
    case ParseResult::Ok:
      return "ok";
    case ParseResult::Truncated:
      return "truncated";
    case ParseResult::LengthMismatch:
      return "length-mismatch";
    case ParseResult::WrongMessageId:
      return "wrong-message-id";
    case ParseResult::ByteCountOverrun:
      return "byte-count-overrun";
    case ParseResult::ByteCountMismatch:
      return "byte-count-mismatch";
    case ParseResult::BadCount:
      return "bad-count";
    case ParseResult::BadString:
      return "bad-string";
    case ParseResult::UnknownVersion:
      return "unknown-version";
    case ParseResult::NonFinite:
      return "non-finite";
    case ParseResult::TrailingBytes:
      return "trailing-bytes";
  }
  return "unknown";
}

// ---------------------------------------------------------------------------------------------
// Reader

bool Reader::take(std::size_t n, const std::uint8_t*& at) {
  if (failed_ || n > size_ - pos_) {
    if (!failed_) failure_ = ParseResult::Truncated;
    failed_ = true;
    return false;
  }
  at = data_ + pos_;
  pos_ += n;
  return true;
}

// Assembled byte by byte, so that the result does not depend on the host's byte order.
namespace {
template <class U>
U load_le(const std::uint8_t* p) {
  U v = 0;
  for (std::size_t i = 0; i < sizeof(U); ++i) v = U(v | (U(p[i]) << (8 * i)));
  return v;
}
}  // namespace

bool Reader::u8(std::uint8_t& v) {
  const std::uint8_t* p = nullptr;
  if (!take(1, p)) return false;
  v = *p;
  return true;
}

bool Reader::u16(std::uint16_t& v) {
  const std::uint8_t* p = nullptr;
  if (!take(2, p)) return false;
  v = load_le<std::uint16_t>(p);
  return true;
}

bool Reader::i16(std::int16_t& v) {
  std::uint16_t u = 0;
  if (!u16(u)) return false;
  v = static_cast<std::int16_t>(u);
  return true;
}

bool Reader::u32(std::uint32_t& v) {
  const std::uint8_t* p = nullptr;
  if (!take(4, p)) return false;
  v = load_le<std::uint32_t>(p);
  return true;
}

bool Reader::i32(std::int32_t& v) {
  std::uint32_t u = 0;
  if (!u32(u)) return false;
  v = static_cast<std::int32_t>(u);
  return true;
}

bool Reader::u64(std::uint64_t& v) {
  const std::uint8_t* p = nullptr;
  if (!take(8, p)) return false;
  v = load_le<std::uint64_t>(p);
  return true;
}

bool Reader::f32(float& v) {
  std::uint32_t u = 0;
  if (!u32(u)) return false;
  std::memcpy(&v, &u, sizeof v);
  return true;
}

bool Reader::f64(double& v) {
  std::uint64_t u = 0;
  if (!u64(u)) return false;
  std::memcpy(&v, &u, sizeof v);
  return true;
}

bool Reader::bytes(std::uint8_t* out, std::size_t n) {
  const std::uint8_t* p = nullptr;
  if (!take(n, p)) return false;
  if (n > 0) std::memcpy(out, p, n);
  return true;
}

bool Reader::cstring(std::string& v, std::size_t max_bytes) {
  if (failed_) return false;
  const std::size_t window = std::min(max_bytes, size_ - pos_);
  const void* nul = window > 0 ? std::memchr(data_ + pos_, 0, window) : nullptr;
  if (nul == nullptr) {
    failure_ = window < max_bytes ? ParseResult::Truncated : ParseResult::BadString;
    failed_ = true;
    return false;
  }
  const std::size_t len = static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - (data_ + pos_));
  v.assign(reinterpret_cast<const char*>(data_ + pos_), len);
  pos_ += len + 1;
  return true;
}

bool Reader::skip(std::size_t n) {
  const std::uint8_t* p = nullptr;
  return take(n, p);
}

Reader Reader::sub(std::size_t n) {
  const std::uint8_t* p = nullptr;
  if (!take(n, p)) {
    Reader r(nullptr, 0);
    r.failed_ = true;
    r.failure_ = ParseResult::Truncated;
    return r;
  }
  return Reader(p, n);
}

// ---------------------------------------------------------------------------------------------
// Frame of data

namespace {

bool finite(float v) { return std::isfinite(v); }

bool read_marker(Reader& r, Marker& m) { return r.f32(m.x) && r.f32(m.y) && r.f32(m.z); }

// 3.0 and later: id, position, quaternion, mean error, params (38 bytes; the 2.x per-body
// marker lists were dropped in 3.0).
bool read_rigid_body(Reader& r, RigidBody& b) {
  return r.i32(b.id) && r.f32(b.x) && r.f32(b.y) && r.f32(b.z) && r.f32(b.qx) && r.f32(b.qy) && r.f32(b.qz) &&
         r.f32(b.qw) && r.f32(b.mean_error) && r.i16(b.params);
}

// 3.0 and later: id, position, size, params, residual (26 bytes).
bool read_labeled_marker(Reader& r, LabeledMarker& m) {
  return r.i32(m.id) && r.f32(m.x) && r.f32(m.y) && r.f32(m.z) && r.f32(m.size) && r.i16(m.params) &&
         r.f32(m.residual);
}

// A count that is not negative; BadCount otherwise (the reader stays usable for the error).
bool read_count(Reader& r, std::int32_t& n, ParseResult& why) {
  if (!r.i32(n)) {
    why = r.failure();
    return false;
  }
  if (n < 0) {
    why = ParseResult::BadCount;
    return false;
  }
  return true;
}

// Items are appended one by one as they are read, never reserved from a count: a count of
// 2^31 in a 60-byte packet costs one failed read, not an allocation.
template <class T, class ReadOne>
ParseResult read_items(Reader& r, std::int32_t n, std::vector<T>* out, ReadOne read_one) {
  for (std::int32_t i = 0; i < n; ++i) {
    T item{};
    const ParseResult e = read_one(r, item);
    if (e != ParseResult::Ok) return e;
    if (out) out->push_back(std::move(item));
  }
  return ParseResult::Ok;
}

ParseResult failed(const Reader& r) { return r.failure() == ParseResult::Ok ? ParseResult::Truncated : r.failure(); }

ParseResult read_marker_set(Reader& r, MarkerSet& s) {
  if (!r.cstring(s.name, kMaxStringBytes)) return failed(r);
  std::int32_t n = 0;
  ParseResult why = ParseResult::Ok;
  if (!read_count(r, n, why)) return why;
  return read_items(r, n, &s.markers, [](Reader& rr, Marker& m) { return read_marker(rr, m) ? ParseResult::Ok : failed(rr); });
}

ParseResult read_body(Reader& r, RigidBody& b) { return read_rigid_body(r, b) ? ParseResult::Ok : failed(r); }

ParseResult read_labeled(Reader& r, LabeledMarker& m) { return read_labeled_marker(r, m) ? ParseResult::Ok : failed(r); }

ParseResult read_skeleton(Reader& r, Skeleton& s) {
  if (!r.i32(s.id)) return failed(r);
  std::int32_t n = 0;
  ParseResult why = ParseResult::Ok;
  if (!read_count(r, n, why)) return why;
  return read_items(r, n, &s.bones, read_body);
}

ParseResult read_asset(Reader& r, Asset& a) {
  if (!r.i32(a.id)) return failed(r);
  std::int32_t n = 0;
  ParseResult why = ParseResult::Ok;
  if (!read_count(r, n, why)) return why;
  if (const ParseResult e = read_items(r, n, &a.rigid_bodies, read_body); e != ParseResult::Ok) return e;
  if (!read_count(r, n, why)) return why;
  return read_items(r, n, &a.markers, read_labeled);
}

ParseResult read_analog(Reader& r, AnalogDevice& d) {
  if (!r.i32(d.id)) return failed(r);
  std::int32_t n_channels = 0;
  ParseResult why = ParseResult::Ok;
  if (!read_count(r, n_channels, why)) return why;
  return read_items(r, n_channels, &d.channels, [](Reader& rr, std::vector<float>& samples) {
    std::int32_t n = 0;
    ParseResult w = ParseResult::Ok;
    if (!read_count(rr, n, w)) return w;
    return read_items(rr, n, &samples, [](Reader& r3, float& f) { return r3.f32(f) ? ParseResult::Ok : failed(r3); });
  });
}

// One section: its item count, in 4.1 its byte count, then its items. In 4.1 the items are
// read from a reader over exactly the byte count, so that they can neither run past it nor
// stop short of it unnoticed; skip_items jumps over them by the byte count alone.
template <class T, class ReadOne>
ParseResult read_section(Reader& r, const Version& v, std::vector<T>* out, bool skip_items, ReadOne read_one) {
  std::int32_t n = 0;
  ParseResult why = ParseResult::Ok;
  if (!read_count(r, n, why)) return why;
  if (!v.has_byte_counts()) return read_items(r, n, out, read_one);
  std::uint32_t n_bytes = 0;
  if (!r.u32(n_bytes)) return failed(r);
  if (n_bytes > r.remaining()) return ParseResult::ByteCountOverrun;
  Reader items = r.sub(n_bytes);
  if (skip_items) return ParseResult::Ok;
  const ParseResult e = read_items(items, n, out, read_one);
  if (e == ParseResult::Truncated) return ParseResult::ByteCountMismatch;
  if (e != ParseResult::Ok) return e;
  return items.remaining() == 0 ? ParseResult::Ok : ParseResult::ByteCountMismatch;
}

ParseResult read_suffix(Reader& r, const Version& v, FrameSuffix& s) {
  if (!(r.u32(s.timecode) && r.u32(s.timecode_sub) && r.f64(s.timestamp_s) && r.u64(s.mid_exposure_ticks) &&
        r.u64(s.data_received_ticks) && r.u64(s.transmit_ticks))) {
    return failed(r);
  }
  if (v.has_byte_counts() && !(r.u32(s.precision_s) && r.u32(s.precision_fraction))) return failed(r);
  if (!(r.i16(s.params) && r.i32(s.end_of_data))) return failed(r);
  return ParseResult::Ok;
}

// The header of a datagram: its id must be `id` and its byte count must match the datagram.
ParseResult read_header(const std::uint8_t* data, std::size_t size, std::uint16_t id, Reader& payload) {
  Reader r(data, size);
  std::uint16_t got_id = 0;
  std::uint16_t n = 0;
  if (!(r.u16(got_id) && r.u16(n))) return ParseResult::Truncated;
  if (got_id != id) return ParseResult::WrongMessageId;
  if (r.remaining() < n) return ParseResult::Truncated;
  if (r.remaining() > n) return ParseResult::LengthMismatch;
  payload = r.sub(n);
  return ParseResult::Ok;
}

}  // namespace

int message_id(const std::uint8_t* data, std::size_t size) {
  Reader r(data, size);
  std::uint16_t id = 0;
  return r.u16(id) ? int(id) : -1;
}

ParseResult parse_frame(const std::uint8_t* data, std::size_t size, const Version& v, Frame& out,
                        const ParseOptions& options) {
  out = Frame{};
  if (!is_supported(v)) return ParseResult::UnknownVersion;
  Reader r(nullptr, 0);
  if (const ParseResult e = read_header(data, size, kFrameOfData, r); e != ParseResult::Ok) return e;
  if (!r.i32(out.frame_number)) return failed(r);

  const bool skip = options.rigid_bodies_only;
  auto keep = [skip](auto& section) { return skip ? nullptr : &section; };
  ParseResult e = read_section(r, v, keep(out.marker_sets), skip, read_marker_set);
  if (e == ParseResult::Ok) {
    e = read_section(r, v, keep(out.other_markers), skip,
                     [](Reader& rr, Marker& m) { return read_marker(rr, m) ? ParseResult::Ok : failed(rr); });
  }
  if (e == ParseResult::Ok) e = read_section(r, v, &out.rigid_bodies, false, read_body);
  if (e == ParseResult::Ok) e = read_section(r, v, keep(out.skeletons), skip, read_skeleton);
  if (e == ParseResult::Ok && v.has_byte_counts()) e = read_section(r, v, keep(out.assets), skip, read_asset);
  if (e == ParseResult::Ok) e = read_section(r, v, keep(out.labeled_markers), skip, read_labeled);
  if (e == ParseResult::Ok) e = read_section(r, v, keep(out.force_plates), skip, read_analog);
  if (e == ParseResult::Ok) e = read_section(r, v, keep(out.devices), skip, read_analog);
  if (e == ParseResult::Ok) e = read_suffix(r, v, out.suffix);
  if (e != ParseResult::Ok) return e;
  if (r.remaining() != 0) return ParseResult::TrailingBytes;

  for (const RigidBody& b : out.rigid_bodies) {
    if (!(finite(b.x) && finite(b.y) && finite(b.z) && finite(b.qx) && finite(b.qy) && finite(b.qz) && finite(b.qw))) {
      return ParseResult::NonFinite;
    }
  }
  if (!std::isfinite(out.suffix.timestamp_s)) return ParseResult::NonFinite;
  return ParseResult::Ok;
}

// ---------------------------------------------------------------------------------------------
// Connect and server info

namespace {

// The fixed 256-byte name field: a string terminated inside it.
ParseResult read_sender(Reader& r, Sender& s) {
  std::array<std::uint8_t, kNameBytes> name{};
  if (!r.bytes(name.data(), name.size())) return failed(r);
  const void* nul = std::memchr(name.data(), 0, name.size());
  if (nul == nullptr) return ParseResult::BadString;
  s.name.assign(reinterpret_cast<const char*>(name.data()),
                static_cast<std::size_t>(static_cast<const std::uint8_t*>(nul) - name.data()));
  std::array<std::uint8_t, 4> natnet{};
  if (!(r.bytes(s.app_version.data(), 4) && r.bytes(natnet.data(), 4))) return failed(r);
  s.natnet = Version{natnet[0], natnet[1], natnet[2], natnet[3]};
  return ParseResult::Ok;
}

}  // namespace

ParseResult parse_connect(const std::uint8_t* data, std::size_t size, ConnectRequest& out) {
  out = ConnectRequest{};
  Reader r(nullptr, 0);
  if (const ParseResult e = read_header(data, size, kConnect, r); e != ParseResult::Ok) return e;
  if (r.remaining() >= kSenderBytes) return read_sender(r, out.client);
  // A short payload ("Ping" and a NUL, or nothing) is a connect without a version.
  const std::size_t n = r.remaining();
  std::string text(n, '\0');
  if (n > 0) r.bytes(reinterpret_cast<std::uint8_t*>(text.data()), n);
  out.client.name = text.substr(0, text.find('\0'));
  return ParseResult::Ok;
}

ParseResult parse_server_info(const std::uint8_t* data, std::size_t size, ServerInfo& out) {
  out = ServerInfo{};
  Reader r(nullptr, 0);
  if (const ParseResult e = read_header(data, size, kServerInfo, r); e != ParseResult::Ok) return e;
  if (const ParseResult e = read_sender(r, out.server); e != ParseResult::Ok) return e;
  // Servers before NatNet 3.0 end here; later ones add the clock and the streaming addresses.
  if (r.remaining() == 0) return ParseResult::Ok;
  std::uint8_t multicast = 0;
  if (!(r.u64(out.clock_hz) && r.u16(out.data_port) && r.u8(multicast) && r.bytes(out.multicast_group.data(), 4))) {
    return failed(r);
  }
  out.multicast = multicast != 0;
  return r.remaining() == 0 ? ParseResult::Ok : ParseResult::TrailingBytes;
}

}  // namespace swiftlet::natnet
