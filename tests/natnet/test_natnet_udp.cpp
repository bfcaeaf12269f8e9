// The ingest's sockets on loopback (ports the kernel picks): datagrams whole and non-blocking,
// and the kernel's count of what a full buffer dropped.
#include "components/natnet/natnet_udp.hpp"

#include <gtest/gtest.h>

namespace swiftlet::natnet {
namespace {

TEST(NatNetUdp, DatagramsArriveWholeAndReceiveNeverBlocks) {
  UdpSocket rx(*endpoint("127.0.0.1", 0), false);
  UdpSocket tx(*endpoint("127.0.0.1", 0), false);
  std::vector<std::uint8_t> buf;
  Endpoint from;
  EXPECT_FALSE(rx.receive(buf, from));  // nothing there: returns at once
  const std::vector<std::uint8_t> big(60000, 0xab);
  ASSERT_TRUE(tx.send_to(rx.local(), big));
  ASSERT_TRUE(rx.receive(buf, from));
  EXPECT_EQ(buf, big);
  EXPECT_EQ(from.port, tx.local().port);
  EXPECT_EQ(to_string(*endpoint("239.255.42.99", 1511)), "239.255.42.99:1511");
  EXPECT_FALSE(endpoint("localhost", 1511));
}

TEST(NatNetUdp, AFullBufferIsCountedByTheKernel) {
  UdpSocket rx(*endpoint("127.0.0.1", 0), false);
  rx.set_receive_buffer(4096);  // the kernel's minimum or so: a few datagrams
  UdpSocket tx(*endpoint("127.0.0.1", 0), false);
  const std::vector<std::uint8_t> d(200, 1);
  for (int i = 0; i < 2000; ++i) tx.send_to(rx.local(), d);
  std::vector<std::uint8_t> buf;
  Endpoint from;
  std::size_t got = 0;
  while (rx.receive(buf, from)) ++got;
  EXPECT_GT(got, 0u);
  // The kernel stamps its drop count on the next datagram it queues.
  tx.send_to(rx.local(), d);
  ASSERT_TRUE(rx.receive(buf, from));
  EXPECT_EQ(got + rx.kernel_drops(), 2000u) << got << " received, " << rx.kernel_drops() << " dropped";
}

TEST(NatNetUdp, BindingATakenPortSaysWhich) {
  UdpSocket a(*endpoint("127.0.0.1", 0), false);
  try {
    UdpSocket b(a.local(), false);
    FAIL() << "bound twice";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("bind 127.0.0.1:" + std::to_string(a.local().port)), std::string::npos)
        << e.what();
  }
}

}  // namespace
}  // namespace swiftlet::natnet
