// The NatNet parser against golden packets assembled byte by byte from the layout (3.1 and
// 4.1, two rigid bodies), writer -> parser round trips in every version, each reason a packet
// is refused, and the seeded fuzz loop.

#include "components/natnet/natnet_packet.hpp"
#include "components/natnet/natnet_writer.hpp"
#include "tests/natnet/golden_bytes.hpp"
#include "tests/natnet/natnet_fuzz.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>
#include <random>

namespace swiftlet::natnet {
namespace {

constexpr Version k31{3, 1};
constexpr Version k41{4, 1};

ParseResult parse(const golden::Bytes& p, const Version& v, Frame& f) { return parse_frame(p.b.data(), p.size(), v, f); }

void expect_golden_fields(const Frame& f, bool v41) {
  EXPECT_EQ(f.frame_number, 4711);
  ASSERT_EQ(f.marker_sets.size(), 1u);
  EXPECT_EQ(f.marker_sets[0].name, "uav");
  ASSERT_EQ(f.marker_sets[0].markers.size(), 2u);
  EXPECT_FLOAT_EQ(f.marker_sets[0].markers[0].x, 0.1f);
  EXPECT_FLOAT_EQ(f.marker_sets[0].markers[0].y, 0.2f);
  EXPECT_FLOAT_EQ(f.marker_sets[0].markers[0].z, 0.3f);
  EXPECT_FLOAT_EQ(f.marker_sets[0].markers[1].z, -0.3f);
  ASSERT_EQ(f.other_markers.size(), 1u);
  EXPECT_FLOAT_EQ(f.other_markers[0].x, 5.0f);
  EXPECT_FLOAT_EQ(f.other_markers[0].y, 6.0f);
  EXPECT_FLOAT_EQ(f.other_markers[0].z, 7.0f);

  ASSERT_EQ(f.rigid_bodies.size(), 2u);
  const RigidBody& a = f.rigid_bodies[0];
  EXPECT_EQ(a.id, 1);
  EXPECT_FLOAT_EQ(a.x, 1.5f);
  EXPECT_FLOAT_EQ(a.y, 0.75f);
  EXPECT_FLOAT_EQ(a.z, -2.25f);
  EXPECT_FLOAT_EQ(a.qx, 0.0f);
  EXPECT_FLOAT_EQ(a.qy, 0.70710677f);
  EXPECT_FLOAT_EQ(a.qz, 0.0f);
  EXPECT_FLOAT_EQ(a.qw, 0.70710677f);
  EXPECT_FLOAT_EQ(a.mean_error, 0.0005f);
  EXPECT_EQ(a.params, 1);
  EXPECT_TRUE(a.tracking_valid());
  const RigidBody& b = f.rigid_bodies[1];
  EXPECT_EQ(b.id, 7);
  EXPECT_FLOAT_EQ(b.qw, 1.0f);
  EXPECT_FALSE(b.tracking_valid());

  ASSERT_EQ(f.skeletons.size(), 1u);
  EXPECT_EQ(f.skeletons[0].id, 3);
  ASSERT_EQ(f.skeletons[0].bones.size(), 1u);
  EXPECT_EQ(f.skeletons[0].bones[0].id, 65537);
  EXPECT_FLOAT_EQ(f.skeletons[0].bones[0].z, 1.5f);
  EXPECT_TRUE(f.skeletons[0].bones[0].tracking_valid());
  EXPECT_TRUE(f.assets.empty());

  ASSERT_EQ(f.labeled_markers.size(), 1u);
  const LabeledMarker& m = f.labeled_markers[0];
  EXPECT_EQ(m.id, 0x00010002);
  EXPECT_FLOAT_EQ(m.x, 1.0f);
  EXPECT_FLOAT_EQ(m.y, 2.0f);
  EXPECT_FLOAT_EQ(m.z, 3.0f);
  EXPECT_FLOAT_EQ(m.size, 0.014f);
  EXPECT_EQ(m.params, 0x08);
  EXPECT_FLOAT_EQ(m.residual, 0.0002f);

  ASSERT_EQ(f.force_plates.size(), 1u);
  EXPECT_EQ(f.force_plates[0].id, 11);
  ASSERT_EQ(f.force_plates[0].channels.size(), 1u);
  ASSERT_EQ(f.force_plates[0].channels[0].size(), 2u);
  EXPECT_FLOAT_EQ(f.force_plates[0].channels[0][1], 9.75f);
  ASSERT_EQ(f.devices.size(), 1u);
  EXPECT_EQ(f.devices[0].id, 12);
  ASSERT_EQ(f.devices[0].channels.size(), 2u);
  EXPECT_FLOAT_EQ(f.devices[0].channels[0][0], -1.0f);
  EXPECT_FLOAT_EQ(f.devices[0].channels[1][0], 2.0f);

  EXPECT_EQ(f.suffix.timecode, 0x01020304u);
  EXPECT_EQ(f.suffix.timecode_sub, 5u);
  EXPECT_DOUBLE_EQ(f.suffix.timestamp_s, 12.345);
  EXPECT_EQ(f.suffix.mid_exposure_ticks, 1000000001u);
  EXPECT_EQ(f.suffix.data_received_ticks, 1000000002u);
  EXPECT_EQ(f.suffix.transmit_ticks, 1000000003u);
  EXPECT_EQ(f.suffix.precision_s, v41 ? 1700000000u : 0u);
  EXPECT_EQ(f.suffix.precision_fraction, v41 ? 0x80000000u : 0u);
  EXPECT_EQ(f.suffix.params, 0x02);
  EXPECT_EQ(f.suffix.end_of_data, 0);
}

TEST(NatNetGolden, Frame31FieldByField) {
  const golden::Bytes p = golden::frame_packet(false);
  Frame f;
  ASSERT_EQ(parse(p, k31, f), ParseResult::Ok);
  expect_golden_fields(f, false);
  Frame f30;
  EXPECT_EQ(parse(p, Version{3, 0}, f30), ParseResult::Ok);  // 3.0 and 3.1 frames share a layout
}

TEST(NatNetGolden, Frame41FieldByField) {
  const golden::Bytes p = golden::frame_packet(true);
  Frame f;
  ASSERT_EQ(parse(p, k41, f), ParseResult::Ok);
  expect_golden_fields(f, true);
}

TEST(NatNetGolden, RigidBodiesOnlySkipsTheOtherSections) {
  for (bool v41 : {false, true}) {
    const golden::Bytes p = golden::frame_packet(v41);
    Frame f;
    ASSERT_EQ(parse_frame(p.b.data(), p.size(), v41 ? k41 : k31, f, ParseOptions{true}), ParseResult::Ok);
    EXPECT_TRUE(f.marker_sets.empty());
    EXPECT_TRUE(f.skeletons.empty());
    EXPECT_TRUE(f.labeled_markers.empty());
    ASSERT_EQ(f.rigid_bodies.size(), 2u);
    EXPECT_FLOAT_EQ(f.rigid_bodies[0].z, -2.25f);
    EXPECT_DOUBLE_EQ(f.suffix.timestamp_s, 12.345);
  }
}

TEST(NatNetGolden, OurWriterMakesTheGoldenBytes) {
  for (bool v41 : {false, true}) {
    const golden::Bytes p = golden::frame_packet(v41);
    Frame f;
    ASSERT_EQ(parse(p, v41 ? k41 : k31, f), ParseResult::Ok);
    EXPECT_EQ(write_frame(f, v41 ? k41 : k31), p.b) << (v41 ? "4.1" : "3.1");
  }
}

TEST(NatNetGolden, ServerInfoAndConnectByteByByte) {
  golden::Bytes s;
  s.u16(1).u16(279);
  const std::string name = "Motive";
  s.b.insert(s.b.end(), name.begin(), name.end());
  s.b.resize(4 + 256, 0);
  s.b.insert(s.b.end(), {3, 1, 0, 0});   // application version
  s.b.insert(s.b.end(), {4, 1, 0, 0});   // NatNet version
  s.u64(10000000).u16(1511);             // clock Hz, data port
  s.b.push_back(1);                      // multicast
  s.b.insert(s.b.end(), {239, 255, 42, 99});
  ASSERT_EQ(s.size(), 4u + kServerInfoBytes);
  ServerInfo info;
  ASSERT_EQ(parse_server_info(s.b.data(), s.size(), info), ParseResult::Ok);
  EXPECT_EQ(info.server.name, "Motive");
  EXPECT_EQ(info.server.app_version[0], 3);
  EXPECT_EQ(info.server.natnet, (Version{4, 1}));
  EXPECT_EQ(info.clock_hz, 10000000u);
  EXPECT_EQ(info.data_port, 1511);
  EXPECT_TRUE(info.multicast);
  EXPECT_EQ(info.multicast_group[3], 99);
  EXPECT_EQ(write_server_info(info), s.b);

  golden::Bytes ping;
  ping.u16(0).u16(5).str("Ping");
  ConnectRequest c;
  ASSERT_EQ(parse_connect(ping.b.data(), ping.size(), c), ParseResult::Ok);
  EXPECT_EQ(c.client.name, "Ping");
  EXPECT_EQ(c.client.natnet.major, 0);
  c.client.natnet = Version{4, 1};
  const auto full = write_connect(c);
  ConnectRequest back;
  ASSERT_EQ(parse_connect(full.data(), full.size(), back), ParseResult::Ok);
  EXPECT_EQ(back.client.natnet, (Version{4, 1}));
  EXPECT_EQ(parse_connect(s.b.data(), s.size(), back), ParseResult::WrongMessageId);
}

// A frame with something in every section, to round-trip.
Frame rich_frame() {
  Frame f;
  f.frame_number = -5;
  f.marker_sets = {MarkerSet{"a", {Marker{1, 2, 3}}}, MarkerSet{"all", {}}};
  f.other_markers = {Marker{4, 5, 6}, Marker{7, 8, 9}};
  for (int i = 0; i < 3; ++i) {
    RigidBody b;
    b.id = 10 + i;
    b.x = 0.5f * float(i);
    b.y = -1.25f;
    b.z = 3.0f;
    b.qx = 0.5f;
    b.qy = 0.5f;
    b.qz = 0.5f;
    b.qw = 0.5f;
    b.mean_error = 0.001f;
    b.params = std::int16_t(i % 2);
    f.rigid_bodies.push_back(b);
  }
  f.skeletons = {Skeleton{1, {f.rigid_bodies[0], f.rigid_bodies[1]}}, Skeleton{2, {}}};
  f.assets = {Asset{5, {f.rigid_bodies[2]}, {LabeledMarker{1, 1, 2, 3, 0.01f, 4, 0.002f}}}};
  f.labeled_markers = {LabeledMarker{2, 4, 5, 6, 0.02f, 0x10, 0.003f}};
  f.force_plates = {AnalogDevice{1, {{1.0f, 2.0f, 3.0f}, {}}}};
  f.devices = {AnalogDevice{2, {{4.0f}}}, AnalogDevice{3, {}}};
  f.suffix = FrameSuffix{1, 2, 3.5, 4, 5, 6, 7, 8, 3, 0};
  return f;
}

TEST(NatNetRoundTrip, EveryVersionEveryField) {
  for (const Version v : {Version{3, 0}, Version{3, 1}, Version{4, 0}, Version{4, 1}}) {
    SCOPED_TRACE(to_string(v));
    const Frame in = rich_frame();
    const auto bytes = write_frame(in, v);
    ASSERT_FALSE(bytes.empty());
    Frame out;
    ASSERT_EQ(parse_frame(bytes.data(), bytes.size(), v, out), ParseResult::Ok);
    // What the version carries comes back bit for bit: writing it again gives the same bytes.
    EXPECT_EQ(write_frame(out, v), bytes);
    EXPECT_EQ(out.frame_number, in.frame_number);
    ASSERT_EQ(out.marker_sets.size(), 2u);
    EXPECT_EQ(out.marker_sets[1].name, "all");
    ASSERT_EQ(out.rigid_bodies.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
      EXPECT_EQ(out.rigid_bodies[i].id, in.rigid_bodies[i].id);
      EXPECT_EQ(out.rigid_bodies[i].x, in.rigid_bodies[i].x);
      EXPECT_EQ(out.rigid_bodies[i].qw, in.rigid_bodies[i].qw);
      EXPECT_EQ(out.rigid_bodies[i].tracking_valid(), in.rigid_bodies[i].tracking_valid());
    }
    EXPECT_EQ(out.skeletons.size(), 2u);
    EXPECT_EQ(out.skeletons[0].bones.size(), 2u);
    EXPECT_EQ(out.labeled_markers.size(), 1u);
    EXPECT_EQ(out.force_plates[0].channels[0].size(), 3u);
    EXPECT_EQ(out.devices.size(), 2u);
    EXPECT_EQ(out.suffix.transmit_ticks, 6u);
    EXPECT_EQ(out.suffix.params, 3);
    // Assets and the precision timestamp exist from 4.1 on.
    EXPECT_EQ(out.assets.size(), v.has_byte_counts() ? 1u : 0u);
    EXPECT_EQ(out.suffix.precision_s, v.has_byte_counts() ? 7u : 0u);
    if (v.has_byte_counts()) {
      EXPECT_EQ(out.assets[0].rigid_bodies[0].id, 12);
      EXPECT_EQ(out.assets[0].markers[0].residual, 0.002f);
    }
  }
}

TEST(NatNetRoundTrip, UnsupportedVersionOrOversizeFrameWritesNothing) {
  EXPECT_TRUE(write_frame(rich_frame(), Version{2, 9}).empty());
  Frame huge;
  huge.other_markers.resize(6000);  // 72 kB of markers, past the u16 byte count
  EXPECT_TRUE(write_frame(huge, k41).empty());
}

TEST(NatNetBadInput, TruncatedAtEveryByteOffset) {
  for (bool v41 : {false, true}) {
    const golden::Bytes p = golden::frame_packet(v41);
    for (std::size_t n = 0; n < p.size(); ++n) {
      Frame f;
      // The header still claims the whole packet.
      EXPECT_EQ(parse_frame(p.b.data(), n, v41 ? k41 : k31, f), ParseResult::Truncated) << n;
      // A header that agrees with the cut: the body itself ends early.
      if (n >= 4) {
        golden::Bytes cut;
        cut.b.assign(p.b.begin(), p.b.begin() + std::ptrdiff_t(n));
        cut.set_u16(2, std::uint16_t(n - 4));
        const ParseResult r = parse(cut, v41 ? k41 : k31, f);
        EXPECT_NE(r, ParseResult::Ok) << n;
        if (!v41) {
          EXPECT_EQ(r, ParseResult::Truncated) << n;
        }
      }
    }
  }
}

TEST(NatNetBadInput, WrongMessageId) {
  golden::Bytes p = golden::frame_packet(true);
  p.set_u16(0, kServerInfo);
  Frame f;
  EXPECT_EQ(parse(p, k41, f), ParseResult::WrongMessageId);
  p.set_u16(0, 0xffff);
  EXPECT_EQ(parse(p, k41, f), ParseResult::WrongMessageId);
  EXPECT_EQ(message_id(p.b.data(), 1), -1);
}

TEST(NatNetBadInput, ByteCountOverrunAndMismatch) {
  golden::Offsets o;
  golden::Bytes p = golden::frame_packet(true, &o);
  Frame f;
  golden::Bytes over = p;
  over.set_u32(o.rigid_body_bytes, 60000);
  EXPECT_EQ(parse(over, k41, f), ParseResult::ByteCountOverrun);
  over.set_u32(o.rigid_body_bytes, 0xffffffffu);
  EXPECT_EQ(parse(over, k41, f), ParseResult::ByteCountOverrun);
  golden::Bytes short_count = p;
  short_count.set_u32(o.rigid_body_bytes, 37);  // one byte short of the first body
  EXPECT_EQ(parse(short_count, k41, f), ParseResult::ByteCountMismatch);
  golden::Bytes fewer = p;
  fewer.set_u32(o.rigid_body_count, 1);  // one body declared, two bodies' bytes
  EXPECT_EQ(parse(fewer, k41, f), ParseResult::ByteCountMismatch);
}

TEST(NatNetBadInput, NonFinitePositionQuaternionOrTimestamp) {
  for (bool v41 : {false, true}) {
    golden::Offsets o;
    golden::Bytes p = golden::frame_packet(v41, &o);
    Frame f;
    golden::Bytes nan_x = p;
    nan_x.set_f32(o.first_body_x, std::numeric_limits<float>::quiet_NaN());
    EXPECT_EQ(parse(nan_x, v41 ? k41 : k31, f), ParseResult::NonFinite);
    golden::Bytes inf_qw = p;
    inf_qw.set_f32(o.first_body_x + 24, std::numeric_limits<float>::infinity());
    EXPECT_EQ(parse(inf_qw, v41 ? k41 : k31, f), ParseResult::NonFinite);
  }
  Frame nan_time = rich_frame();
  nan_time.suffix.timestamp_s = std::nan("");
  const auto bytes = write_frame(nan_time, k41);
  Frame f;
  EXPECT_EQ(parse_frame(bytes.data(), bytes.size(), k41, f), ParseResult::NonFinite);
}

TEST(NatNetBadInput, UnknownVersion) {
  const golden::Bytes p = golden::frame_packet(true);
  Frame f;
  for (const Version v : {Version{2, 9}, Version{4, 2}, Version{5, 0}, Version{0, 0}}) {
    EXPECT_EQ(parse(p, v, f), ParseResult::UnknownVersion) << to_string(v);
  }
  Version parsed;
  EXPECT_FALSE(parse_version("4.2", parsed));
  EXPECT_FALSE(parse_version("", parsed));
  ASSERT_TRUE(parse_version("3.1", parsed));
  EXPECT_EQ(parsed, k31);
}

TEST(NatNetBadInput, NegativeCountLongStringTrailingAndExtraBytes) {
  golden::Offsets o;
  const golden::Bytes p = golden::frame_packet(false, &o);
  Frame f;
  golden::Bytes neg = p;
  neg.set_u32(o.rigid_body_count, 0xffffffffu);
  EXPECT_EQ(parse(neg, k31, f), ParseResult::BadCount);

  golden::Bytes longname;
  longname.u16(7).u16(0).i32(1).i32(1);
  longname.b.insert(longname.b.end(), 300, 'a');  // no terminator within 256 bytes
  longname.b.resize(longname.size() + 100, 0);
  longname.set_u16(2, std::uint16_t(longname.size() - 4));
  EXPECT_EQ(parse(longname, k31, f), ParseResult::BadString);

  golden::Bytes longer = p;
  longer.b.push_back(0);  // the datagram is longer than its header says
  EXPECT_EQ(parse(longer, k31, f), ParseResult::LengthMismatch);
  longer.set_u16(2, std::uint16_t(longer.size() - 4));  // now the payload has a byte after the end
  EXPECT_EQ(parse(longer, k31, f), ParseResult::TrailingBytes);
}

TEST(NatNetBadInput, EveryReasonHasAName) {
  for (ParseResult r : {ParseResult::Ok, ParseResult::Truncated, ParseResult::LengthMismatch, ParseResult::WrongMessageId,
                        ParseResult::ByteCountOverrun, ParseResult::ByteCountMismatch, ParseResult::BadCount,
                        ParseResult::BadString, ParseResult::UnknownVersion, ParseResult::NonFinite,
                        ParseResult::TrailingBytes}) {
    EXPECT_STRNE(to_string(r), "unknown");
  }
  EXPECT_STREQ(to_string(ParseResult::Truncated), "truncated");
}

TEST(NatNetReader, FailsOnceAndStaysFailed) {
  const std::uint8_t bytes[] = {1, 2, 3};
  Reader r(bytes, sizeof bytes);
  std::uint16_t a = 0;
  std::uint32_t b = 0;
  EXPECT_TRUE(r.u16(a));
  EXPECT_EQ(a, 0x0201);
  EXPECT_FALSE(r.u32(b));
  EXPECT_TRUE(r.failed());
  std::uint8_t c = 0;
  EXPECT_FALSE(r.u8(c));  // one byte was left, but the reader has failed
  EXPECT_EQ(r.remaining(), 0u);
  EXPECT_EQ(r.failure(), ParseResult::Truncated);
}

// Random and mutated packets: no crash, no out-of-bounds read (the sanitized executable of the
// same loop is ctest natnet.fuzz_asan_ubsan), and every Ok frame writes back to its bytes.
TEST(NatNetFuzz, RandomAndMutatedPacketsNeverCrash) {
  const std::uint64_t cases = fuzz::case_count(200000);
  const auto t0 = std::chrono::steady_clock::now();
  const fuzz::Totals t = fuzz::run(cases, 20261218);
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(t.cases, cases);
  EXPECT_EQ(t.rewrite_mismatch, 0u);
  EXPECT_EQ(t.bad_poses, 0u);
  EXPECT_GT(t.poses, 0u);
  EXPECT_GT(t.ok, 0u);       // the mutations leave some packets valid ...
  EXPECT_GT(t.refused, 0u);  // ... and break most
  std::cout << t.cases << " cases in " << s << " s: " << t.ok << " ok, " << t.refused << " refused, " << t.poses
            << " poses\n";
}

}  // namespace
}  // namespace swiftlet::natnet
