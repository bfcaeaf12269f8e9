#include "components/natnet/natnet_writer.hpp"

#include <algorithm>
#include <cstring>

namespace swiftlet::natnet {

void Writer::u16(std::uint16_t v) {
  for (int i = 0; i < 2; ++i) out_.push_back(std::uint8_t(v >> (8 * i)));
}

void Writer::u32(std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_.push_back(std::uint8_t(v >> (8 * i)));
}

void Writer::u64(std::uint64_t v) {
  for (int i = 0; i < 8; ++i) out_.push_back(std::uint8_t(v >> (8 * i)));
}

void Writer::f32(float v) {
  std::uint32_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  u32(u);
}

void Writer::f64(double v) {
  std::uint64_t u = 0;
  std::memcpy(&u, &v, sizeof u);
  u64(u);
}

void Writer::cstring(const std::string& s) {
  out_.insert(out_.end(), s.begin(), s.end());
  out_.push_back(0);
}

void Writer::fixed_string(const std::string& s, std::size_t n) {
  if (n == 0) return;
  const std::size_t len = std::min(s.size(), n - 1);
  out_.insert(out_.end(), s.begin(), s.begin() + static_cast<std::ptrdiff_t>(len));
  out_.insert(out_.end(), n - len, std::uint8_t{0});
}

std::size_t Writer::placeholder_u32() {
  const std::size_t at = out_.size();
  u32(0);
  return at;
}

void Writer::patch_u32(std::size_t at, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) out_[at + std::size_t(i)] = std::uint8_t(v >> (8 * i));
}

namespace {

void put(Writer& w, const Marker& m) {
  w.f32(m.x);
  w.f32(m.y);
  w.f32(m.z);
}

void put(Writer& w, const RigidBody& b) {
  w.i32(b.id);
  w.f32(b.x);
  w.f32(b.y);
  w.f32(b.z);
  w.f32(b.qx);
  w.f32(b.qy);
  w.f32(b.qz);
  w.f32(b.qw);
  w.f32(b.mean_error);
  w.i16(b.params);
}

void put(Writer& w, const LabeledMarker& m) {
  w.i32(m.id);
  w.f32(m.x);
  w.f32(m.y);
  w.f32(m.z);
  w.f32(m.size);
  w.i16(m.params);
  w.f32(m.residual);
}

void put(Writer& w, const MarkerSet& s) {
  w.cstring(s.name);
  w.i32(static_cast<std::int32_t>(s.markers.size()));
  for (const Marker& m : s.markers) put(w, m);
}

void put(Writer& w, const Skeleton& s) {
  w.i32(s.id);
  w.i32(static_cast<std::int32_t>(s.bones.size()));
  for (const RigidBody& b : s.bones) put(w, b);
}

void put(Writer& w, const Asset& a) {
  w.i32(a.id);
  w.i32(static_cast<std::int32_t>(a.rigid_bodies.size()));
  for (const RigidBody& b : a.rigid_bodies) put(w, b);
  w.i32(static_cast<std::int32_t>(a.markers.size()));
  for (const LabeledMarker& m : a.markers) put(w, m);
}

void put(Writer& w, const AnalogDevice& d) {
  w.i32(d.id);
  w.i32(static_cast<std::int32_t>(d.channels.size()));
  for (const auto& channel : d.channels) {
    w.i32(static_cast<std::int32_t>(channel.size()));
    for (float f : channel) w.f32(f);
  }
}

// Item count, the byte count of the items in 4.1, the items.
template <class T>
void put_section(Writer& w, const Version& v, const std::vector<T>& items) {
  w.i32(static_cast<std::int32_t>(items.size()));
  std::size_t at = 0;
  if (v.has_byte_counts()) at = w.placeholder_u32();
  const std::size_t start = w.size();
  for (const T& item : items) put(w, item);
  if (v.has_byte_counts()) w.patch_u32(at, static_cast<std::uint32_t>(w.size() - start));
}

std::vector<std::uint8_t> finish(std::vector<std::uint8_t> out) {
  const std::size_t payload = out.size() - kHeaderBytes;
  if (payload > kMaxPayloadBytes) return {};
  out[2] = std::uint8_t(payload & 0xff);
  out[3] = std::uint8_t(payload >> 8);
  return out;
}

void start(Writer& w, MessageId id) {
  w.u16(id);
  w.u16(0);  // the payload byte count, set by finish()
}

void put_sender(Writer& w, const Sender& s) {
  w.fixed_string(s.name, kNameBytes);
  w.bytes(s.app_version.data(), 4);
  const std::uint8_t natnet[4] = {s.natnet.major, s.natnet.minor, s.natnet.build, s.natnet.revision};
  w.bytes(natnet, 4);
}

}  // namespace

std::vector<std::uint8_t> write_frame(const Frame& frame, const Version& v) {
  if (!is_supported(v)) return {};
  std::vector<std::uint8_t> out;
  out.reserve(256);
  Writer w(out);
  start(w, kFrameOfData);
  w.i32(frame.frame_number);
  put_section(w, v, frame.marker_sets);
  put_section(w, v, frame.other_markers);
  put_section(w, v, frame.rigid_bodies);
  put_section(w, v, frame.skeletons);
  if (v.has_byte_counts()) put_section(w, v, frame.assets);
  put_section(w, v, frame.labeled_markers);
  put_section(w, v, frame.force_plates);
  put_section(w, v, frame.devices);
  const FrameSuffix& s = frame.suffix;
  w.u32(s.timecode);
  w.u32(s.timecode_sub);
  w.f64(s.timestamp_s);
  w.u64(s.mid_exposure_ticks);
  w.u64(s.data_received_ticks);
  w.u64(s.transmit_ticks);
  if (v.has_byte_counts()) {
    w.u32(s.precision_s);
    w.u32(s.precision_fraction);
  }
  w.i16(s.params);
  w.i32(s.end_of_data);
  return finish(std::move(out));
}

std::vector<std::uint8_t> write_connect(const ConnectRequest& request) {
  std::vector<std::uint8_t> out;
  Writer w(out);
  start(w, kConnect);
  put_sender(w, request.client);
  return finish(std::move(out));
}

std::vector<std::uint8_t> write_server_info(const ServerInfo& info) {
  std::vector<std::uint8_t> out;
  Writer w(out);
  start(w, kServerInfo);
  put_sender(w, info.server);
  w.u64(info.clock_hz);
  w.u16(info.data_port);
  w.u8(info.multicast ? 1 : 0);
  w.bytes(info.multicast_group.data(), 4);
  return finish(std::move(out));
}

std::vector<std::uint8_t> write_keep_alive() {
  std::vector<std::uint8_t> out;
  Writer w(out);
  start(w, kKeepAlive);
  return finish(std::move(out));
}

}  // namespace swiftlet::natnet
