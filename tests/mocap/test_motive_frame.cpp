// The mock Motive server's frames through the NatNet ingest give back the samples: pose in NED
// to float precision and, with the server's tick clock, the sample time to the nanosecond.
#include "components/mocap/motive_frame.hpp"
#include "components/natnet/natnet_ingest.hpp"
#include "components/natnet/natnet_writer.hpp"

#include <gtest/gtest.h>

#include <random>

namespace swiftlet::mocap {
namespace {

TEST(MotiveFrame, SamplesComeBackThroughTheIngestInEveryVersion) {
  for (const char* version : {"3.0", "3.1", "4.0", "4.1"}) {
    SCOPED_TRACE(version);
    natnet::Version v;
    ASSERT_TRUE(natnet::parse_version(version, v));
    natnet::NatNetParams np;
    np.rigid_body_id = 4;
    natnet::NatNetIngest ingest(np);
    natnet::ServerInfo info;
    info.server.natnet = v;
    info.clock_hz = kMotiveClockHz;
    ingest.on_datagram(natnet::write_server_info(info), 0);

    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-3.0, 3.0);
    const std::int64_t epoch_ns = 1'700'000'000'000'000'000;
    for (int i = 0; i < 200; ++i) {
      PoseSample s;
      s.index = std::uint64_t(i);
      s.stamp_ns = epoch_ns + i * 8'333'333;
      s.rigid_body_id = 4;
      s.p_WB = Eigen::Vector3d(u(rng), u(rng), -std::abs(u(rng)));
      s.q_WB = Eigen::Quaterniond(Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized()));
      const std::int64_t sent_ns = s.stamp_ns + 12'000'000;  // latency + jitter before sending
      const std::int64_t received_ns = sent_ns + 50'000;     // the UDP hop
      const auto bytes = natnet::write_frame(motive_frame(s, epoch_ns, sent_ns), v);
      const natnet::IngestResult r = ingest.on_datagram(bytes, received_ns);
      ASSERT_TRUE(r.pose) << r.drop;
      EXPECT_EQ(r.pose->stamp_ns, s.stamp_ns + 50'000);  // all but the hop is taken off
      EXPECT_EQ(r.pose->rigid_body_id, 4u);
      EXPECT_LT((r.pose->p_WB - s.p_WB).norm(), 1e-6);  // float on the wire
      EXPECT_LT(r.pose->q_WB.angularDistance(s.q_WB), 1e-6);
    }
  }
}

TEST(MotiveFrame, UntrackedSamplesClearTheTrackingBit) {
  PoseSample s;
  s.rigid_body_id = 1;
  s.tracked = false;
  s.p_WB = Eigen::Vector3d::Constant(std::nan(""));
  const natnet::Frame f = motive_frame(s, 0, 0);
  ASSERT_EQ(f.rigid_bodies.size(), 1u);
  EXPECT_FALSE(f.rigid_bodies[0].tracking_valid());
  EXPECT_EQ(f.rigid_bodies[0].x, 0.0f);  // Motive sends no NaN: the bit says it
  natnet::NatNetParams np;
  np.version = "4.1";
  natnet::NatNetIngest ingest(np);
  EXPECT_EQ(ingest.on_datagram(natnet::write_frame(f, natnet::Version{4, 1}), 0).drop, "untracked");
}

}  // namespace
}  // namespace swiftlet::mocap
