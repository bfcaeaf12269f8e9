#pragma once
// Byte-by-byte assembly of NatNet packets for the tests, from the layout in docs/natnet.md and
// independent of components/natnet/natnet_writer.*: the golden packets check the parser against
// the format, not against our own writer.

#include <cstdint>
#include <cstring>
#include <string>
#include <vector>

namespace swiftlet::natnet::golden {

struct Bytes {
  std::vector<std::uint8_t> b;

  Bytes& le(std::uint64_t v, int n) {
    for (int i = 0; i < n; ++i) b.push_back(std::uint8_t((v >> (8 * i)) & 0xff));
    return *this;
  }
  Bytes& u16(std::uint16_t v) { return le(v, 2); }
  Bytes& i16(std::int16_t v) { return le(std::uint16_t(v), 2); }
  Bytes& u32(std::uint32_t v) { return le(v, 4); }
  Bytes& i32(std::int32_t v) { return le(std::uint32_t(v), 4); }
  Bytes& u64(std::uint64_t v) { return le(v, 8); }
  Bytes& f32(float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    return le(u, 4);
  }
  Bytes& f64(double d) {
    std::uint64_t u;
    std::memcpy(&u, &d, 8);
    return le(u, 8);
  }
  Bytes& str(const std::string& s) {
    b.insert(b.end(), s.begin(), s.end());
    b.push_back(0);
    return *this;
  }
  std::size_t size() const { return b.size(); }
  void set_u16(std::size_t at, std::uint16_t v) {
    b[at] = std::uint8_t(v & 0xff);
    b[at + 1] = std::uint8_t(v >> 8);
  }
  void set_u32(std::size_t at, std::uint32_t v) {
    for (int i = 0; i < 4; ++i) b[at + std::size_t(i)] = std::uint8_t((v >> (8 * i)) & 0xff);
  }
  void set_f32(std::size_t at, float f) {
    std::uint32_t u;
    std::memcpy(&u, &f, 4);
    set_u32(at, u);
  }
};

/// Where the golden packet keeps the fields a test corrupts.
struct Offsets {
  std::size_t rigid_body_count = 0;       // the rigid-body section's i32 count
  std::size_t rigid_body_bytes = 0;       // 4.1: its u32 byte count (0 before 4.1)
  std::size_t first_body_x = 0;           // first rigid body's x
  std::size_t marker_set_count = 0;
};

/// The golden NAT_FRAMEOFDATA of the tests: frame 4711, one marker set "uav" with two markers,
/// one legacy marker, two rigid bodies (id 1 tracked, id 7 not), one skeleton with one bone,
/// (4.1: no asset), one labelled marker, one force plate with one channel of two samples, one
/// device with two channels of one sample, and the suffix. minor41: the 4.1 layout, else 3.1.
inline Bytes frame_packet(bool v41, Offsets* where = nullptr) {
  Offsets o;
  Bytes p;
  p.u16(7).u16(0);  // message id, payload byte count (set at the end)
  p.i32(4711);      // frame number
  auto section = [&](std::int32_t count, auto items) {
    p.i32(count);
    std::size_t at = 0;
    if (v41) {
      at = p.size();
      p.u32(0);
    }
    const std::size_t start = p.size();
    items();
    if (v41) p.set_u32(at, std::uint32_t(p.size() - start));
    return at;
  };
  // Marker sets.
  o.marker_set_count = p.size();
  section(1, [&] {
    p.str("uav").i32(2);
    p.f32(0.1f).f32(0.2f).f32(0.3f);
    p.f32(-0.1f).f32(-0.2f).f32(-0.3f);
  });
  // Legacy unlabelled markers.
  section(1, [&] { p.f32(5.0f).f32(6.0f).f32(7.0f); });
  // Rigid bodies: id, x y z, qx qy qz qw, mean error, params.
  o.rigid_body_count = p.size();
  o.rigid_body_bytes = section(2, [&] {
    o.first_body_x = p.size() + 4;
    p.i32(1).f32(1.5f).f32(0.75f).f32(-2.25f).f32(0.0f).f32(0.70710677f).f32(0.0f).f32(0.70710677f).f32(0.0005f).i16(1);
    p.i32(7).f32(0.0f).f32(0.0f).f32(0.0f).f32(0.0f).f32(0.0f).f32(0.0f).f32(1.0f).f32(0.0f).i16(0);
  });
  // Skeletons: id, bone count, bones as rigid bodies.
  section(1, [&] {
    p.i32(3).i32(1);
    p.i32(65537).f32(0.5f).f32(1.0f).f32(1.5f).f32(0.0f).f32(0.0f).f32(0.0f).f32(1.0f).f32(0.001f).i16(1);
  });
  if (v41) section(0, [] {});  // assets
  // Labelled markers: id, x y z, size, params, residual.
  section(1, [&] { p.i32(0x00010002).f32(1.0f).f32(2.0f).f32(3.0f).f32(0.014f).i16(0x08).f32(0.0002f); });
  // Force plates: id, channel count, per channel: sample count, samples.
  section(1, [&] { p.i32(11).i32(1).i32(2).f32(9.5f).f32(9.75f); });
  // Devices, the same layout.
  section(1, [&] { p.i32(12).i32(2).i32(1).f32(-1.0f).i32(1).f32(2.0f); });
  // Suffix.
  p.u32(0x01020304).u32(5);                 // timecode, timecode sub-frame
  p.f64(12.345);                            // timestamp, s
  p.u64(1000000001).u64(1000000002).u64(1000000003);  // mid-exposure, received, transmit ticks
  if (v41) p.u32(1700000000).u32(0x80000000);         // precision timestamp s, fraction
  p.i16(0x02);                              // params: tracked models changed
  p.i32(0);                                 // end of data
  p.set_u16(2, std::uint16_t(p.size() - 4));
  if (where) *where = o;
  return p;
}

}  // namespace swiftlet::natnet::golden
