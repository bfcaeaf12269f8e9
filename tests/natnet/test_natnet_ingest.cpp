// The ingest algorithm (no sockets): the version handshake, the rigid body it picks, NED, the
// sample time, and each reason a datagram is dropped.
#include "components/natnet/natnet_ingest.hpp"
#include "components/natnet/natnet_writer.hpp"
#include "components/natnet/optitrack_frame.hpp"

#include <gtest/gtest.h>

namespace swiftlet::natnet {
namespace {

constexpr std::int64_t kS = 1'000'000'000;

std::vector<std::uint8_t> server_info(Version v, std::uint64_t clock_hz) {
  ServerInfo s;
  s.server.name = "Motive";
  s.server.natnet = v;
  s.clock_hz = clock_hz;
  s.data_port = 1511;
  return write_server_info(s);
}

RigidBody body(std::int32_t id, const Eigen::Vector3d& p_O, const Eigen::Quaterniond& q_OR, bool tracked = true) {
  RigidBody b;
  b.id = id;
  b.x = float(p_O.x());
  b.y = float(p_O.y());
  b.z = float(p_O.z());
  b.qx = float(q_OR.x());
  b.qy = float(q_OR.y());
  b.qz = float(q_OR.z());
  b.qw = float(q_OR.w());
  b.params = tracked ? kTrackingValid : 0;
  return b;
}

Frame frame(double t_s, std::vector<RigidBody> bodies) {
  Frame f;
  f.frame_number = int(t_s * 120);
  f.rigid_bodies = std::move(bodies);
  f.suffix.timestamp_s = t_s;
  return f;
}

NatNetParams params(std::uint32_t id = 1, const char* version = "from-server") {
  NatNetParams p;
  p.rigid_body_id = id;
  p.version = version;
  return p;
}

TEST(NatNetIngest, WaitsForTheServerVersionThenPicksItsRigidBodyInNed) {
  NatNetIngest ingest(params(2));
  const Eigen::Vector3d p_W(2.0, 3.0, -1.5);  // 1.5 m up
  const Eigen::Quaterniond q_W(Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitZ()));
  const Frame f = frame(1.0, {body(1, Eigen::Vector3d(9, 9, 9), Eigen::Quaterniond::Identity()),
                              body(2, ned_to_optitrack(p_W), ned_to_optitrack(q_W))});
  const auto bytes = write_frame(f, Version{4, 1});
  EXPECT_EQ(ingest.on_datagram(bytes, 5 * kS).drop, "no-version");
  const IngestResult info = ingest.on_datagram(server_info(Version{4, 1}, 0), 5 * kS);
  EXPECT_TRUE(info.drop.empty());
  EXPECT_FALSE(info.pose);
  ASSERT_TRUE(ingest.version());
  EXPECT_EQ(*ingest.version(), (Version{4, 1}));
  const IngestResult r = ingest.on_datagram(bytes, 5 * kS);
  ASSERT_TRUE(r.pose) << r.drop;
  EXPECT_EQ(r.pose->rigid_body_id, 2u);
  EXPECT_TRUE(r.pose->p_WB.isApprox(p_W, 1e-6));
  EXPECT_NEAR(r.pose->q_WB.angularDistance(q_W), 0.0, 1e-6);
}

TEST(NatNetIngest, ConfiguredVersionWinsOverTheServers) {
  NatNetIngest ingest(params(1, "3.1"));
  ASSERT_TRUE(ingest.version());
  ingest.on_datagram(server_info(Version{4, 1}, 0), 0);
  EXPECT_EQ(*ingest.version(), (Version{3, 1}));
  const auto bytes = write_frame(frame(1.0, {body(1, Eigen::Vector3d(1, 1, 1), Eigen::Quaterniond::Identity())}),
                                 Version{3, 1});
  EXPECT_TRUE(ingest.on_datagram(bytes, kS).pose);
}

TEST(NatNetIngest, SampleTimeTakesMotivesLatencyOff) {
  NatNetIngest ingest(params());
  ingest.on_datagram(server_info(Version{4, 1}, 1'000'000), 0);  // 1 MHz ticks
  Frame f = frame(1.0, {body(1, Eigen::Vector3d(0, 1, 0), Eigen::Quaterniond::Identity())});
  f.suffix.mid_exposure_ticks = 1'000'000;
  f.suffix.transmit_ticks = 1'004'000;  // 4 ms in Motive
  const IngestResult r = ingest.on_datagram(write_frame(f, Version{4, 1}), 10 * kS);
  ASSERT_TRUE(r.pose);
  EXPECT_EQ(r.pose->stamp_ns, 10 * kS - 4'000'000);
  EXPECT_EQ(r.pose->receive_ns, 10 * kS);
}

TEST(NatNetIngest, OnTheSystemClockTheSampleTimeIsTheExposureAndTheSendIsKept) {
  NatNetParams p = params();
  p.server_clock = "system";
  NatNetIngest ingest(p);
  ingest.on_datagram(server_info(Version{4, 1}, 1'000'000'000), 0);  // ns ticks, as the mock's
  // Ticks of 2026 in ns since 1970 need 61 bits: a double would round them by 256 ns.
  const std::int64_t exposed_ns = 1'797'000'000'123'456'789;
  Frame f = frame(1.0, {body(1, Eigen::Vector3d(0, 1, 0), Eigen::Quaterniond::Identity())});
  f.suffix.mid_exposure_ticks = std::uint64_t(exposed_ns);
  f.suffix.transmit_ticks = std::uint64_t(exposed_ns + 4'000'001);  // 4 ms in the server
  const IngestResult r = ingest.on_datagram(write_frame(f, Version{4, 1}), exposed_ns + 4'250'003);
  ASSERT_TRUE(r.pose) << r.drop;
  EXPECT_EQ(r.pose->stamp_ns, exposed_ns);
  EXPECT_EQ(r.pose->sent_ns, exposed_ns + 4'000'001);

  // Ticks that put the send after the receive, or a second before it, are not this host's
  // clock: the own-clock stamp, and no send time.
  f.suffix.timestamp_s = 2.0;
  f.suffix.transmit_ticks = std::uint64_t(exposed_ns + 10 * kS);
  f.suffix.mid_exposure_ticks = std::uint64_t(exposed_ns + 10 * kS - 4'000'000);
  const IngestResult ahead = ingest.on_datagram(write_frame(f, Version{4, 1}), exposed_ns + 5 * kS);
  ASSERT_TRUE(ahead.pose) << ahead.drop;
  EXPECT_EQ(ahead.pose->sent_ns, 0);
  EXPECT_EQ(ahead.pose->stamp_ns, exposed_ns + 5 * kS - 4'000'000);

  // With the server's own clock (the default) the same frame has no send time either.
  NatNetIngest own(params());
  own.on_datagram(server_info(Version{4, 1}, 1'000'000'000), 0);
  f.suffix.transmit_ticks = std::uint64_t(exposed_ns + 4'000'001);
  f.suffix.mid_exposure_ticks = std::uint64_t(exposed_ns);
  const IngestResult o = own.on_datagram(write_frame(f, Version{4, 1}), exposed_ns + 4'250'003);
  ASSERT_TRUE(o.pose) << o.drop;
  EXPECT_EQ(o.pose->sent_ns, 0);
  EXPECT_EQ(o.pose->stamp_ns, exposed_ns + 250'002);
}

TEST(NatNetIngest, WithoutAClockTheTimestampIsAnchoredByTheLeastDelayedFrame) {
  NatNetIngest ingest(params());
  ingest.on_datagram(server_info(Version{4, 0}, 0), 0);
  auto at = [&](double t_s, std::int64_t receive_ns) {
    const auto bytes = write_frame(frame(t_s, {body(1, Eigen::Vector3d(0, 1, 0), Eigen::Quaterniond::Identity())}),
                                   Version{4, 0});
    const IngestResult r = ingest.on_datagram(bytes, receive_ns);
    EXPECT_TRUE(r.pose) << r.drop;
    return r.pose ? r.pose->stamp_ns : 0;
  };
  EXPECT_EQ(at(1.0, 100 * kS + 9'000'000), 100 * kS + 9'000'000);  // first: offset 99 s + 9 ms
  EXPECT_EQ(at(1.5, 100 * kS + 500'000'000 + 3'000'000), 100 * kS + 500'000'000 + 3'000'000);  // less delay
  EXPECT_EQ(at(2.0, 101 * kS + 20'000'000), 101 * kS + 3'000'000);  // late: keeps the 3 ms offset
}

TEST(NatNetIngest, DropsUntrackedMissingStaleAndBadFrames) {
  NatNetIngest ingest(params(1));
  ingest.on_datagram(server_info(Version{4, 1}, 0), 0);
  const Eigen::Vector3d p(0, 1, 0);
  const Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  auto drop = [&](const Frame& f) { return ingest.on_datagram(write_frame(f, Version{4, 1}), 50 * kS).drop; };
  EXPECT_EQ(drop(frame(1.0, {body(1, p, q, false)})), "untracked");
  EXPECT_EQ(drop(frame(1.1, {body(3, p, q)})), "no-rigid-body");
  EXPECT_EQ(drop(frame(1.2, {body(1, p, q)})), "");
  EXPECT_EQ(drop(frame(1.2, {body(1, p, q)})), "stale");  // repeated
  EXPECT_EQ(drop(frame(1.15, {body(1, p, q)})), "stale");  // reordered
  EXPECT_EQ(drop(frame(0.01, {body(1, p, q)})), "");        // Motive restarted: starts over
  RigidBody skewed = body(1, p, q);
  skewed.qw = 0.5f;
  EXPECT_EQ(drop(frame(2.0, {skewed})), "bad-quaternion");
  EXPECT_EQ(drop(frame(1e12, {body(1, p, q)})), "bad-timestamp");

  std::vector<std::uint8_t> garbage = {7, 0, 200, 0, 1, 2, 3};
  EXPECT_EQ(ingest.on_datagram(garbage, 0).drop, "truncated");
  garbage = {5, 0, 0, 0};
  EXPECT_EQ(ingest.on_datagram(garbage, 0).drop, "unexpected-message");
  garbage = {8, 0, 3, 0, 'h', 'i', 0};  // a message string from Motive: taken, not counted
  EXPECT_EQ(ingest.on_datagram(garbage, 0).drop, "");
  garbage = {1};
  EXPECT_EQ(ingest.on_datagram(garbage, 0).drop, "truncated");
  EXPECT_EQ(ingest.on_datagram(server_info(Version{2, 9}, 0), 0).drop, "unknown-version");
  EXPECT_EQ(*ingest.version(), (Version{4, 1}));  // a bad server info changes nothing
}

}  // namespace
}  // namespace swiftlet::natnet
