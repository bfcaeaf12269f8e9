// The NatNet path as processes on loopback: the mocap as a mock Motive server (output: natnet)
// -> UDP -> the NatNet ingest -> mocap/pose, in unicast and then through the multicast group.
// The test publishes sim/truth itself (a still pose), so that every pose can be checked against
// it. DDS domain 225 and UDP ports 6510 (command) and 6511 (data), below every test domain's DDS
// ports (tests/README.md); the two runs take turns on them.
#include "common/dds_node.hpp"
#include "common/eigen_msg.hpp"
#include "common/process.hpp"
#include "common/time.hpp"
#include "components/natnet/natnet_writer.hpp"

#include <gtest/gtest.h>

#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace {

using namespace swiftlet;
using namespace std::chrono_literals;

constexpr int kDomain = 225;
constexpr int kCommandPort = 6510;
constexpr int kDataPort = 6511;

std::string bin(const std::string& name) { return std::string(SWIFTLET_BIN_DIR) + "/" + name; }

std::string temp_file(const std::string& name) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "swiftlet_test_natnet_link";
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

std::string read_file(const std::string& path) {
  std::ifstream f(path);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

template <class Pred>
bool wait_for(Pred pred, std::chrono::milliseconds timeout) {
  const auto end = std::chrono::steady_clock::now() + timeout;
  while (std::chrono::steady_clock::now() < end) {
    if (pred()) return true;
    std::this_thread::sleep_for(10ms);
  }
  return pred();
}

// Datagrams to the ingest's data port from a socket of the test's own.
void send_udp(const std::vector<std::uint8_t>& bytes) {
  const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(fd, 0);
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(kDataPort);
  a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ::sendto(fd, bytes.data(), bytes.size(), 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
  ::close(fd);
}

std::uint64_t drops(const msg::Health& h, const std::string& input, const std::string& reason = "") {
  std::uint64_t n = 0;
  for (const auto& d : h.drops()) {
    if (d.topic() == input && (reason.empty() || d.reason() == reason)) n += d.count();
  }
  return n;
}

// One mock server and one ingest; multicast: through 239.255.42.99 on the loopback interface.
void run_link(bool multicast) {
  SCOPED_TRACE(multicast ? "multicast" : "unicast");
  const std::map<std::string, std::string> env{{"SWIFTLET_LOG_DIR", ::testing::TempDir()}};
  const std::string tag = multicast ? "multicast" : "unicast";
  ChildProcess ingest({bin("swiftlet_natnet"), "--domain", std::to_string(kDomain), "--health-rate", "10", "--set",
                       "natnet.connection=" + tag, "--set", "natnet.server_address=127.0.0.1", "--set",
                       "natnet.local_address=127.0.0.1", "--set", "natnet.command_port=" + std::to_string(kCommandPort),
                       "--set", "natnet.data_port=" + std::to_string(kDataPort), "--set", "natnet.rigid_body_id=3",
                       "--set", "natnet.connect_retry_s=0.2"},
                      env, temp_file("natnet_" + tag + ".out"));
  ChildProcess mocap({bin("swiftlet_mocap"), "--domain", std::to_string(kDomain), "--health-rate", "10", "--set",
                      "output=natnet", "--set",
                      std::string("natnet.destination=") + (multicast ? "239.255.42.99" : "127.0.0.1"), "--set",
                      "natnet.local_address=127.0.0.1", "--set", "natnet.command_port=" + std::to_string(kCommandPort),
                      "--set", "natnet.data_port=" + std::to_string(kDataPort), "--set", "mocap.rigid_body_id=3",
                      "--set", "mocap.position_noise_m=0.002", "--set", "mocap.heading_noise_rad=0.004"},
                     env, temp_file("mocap_" + tag + ".out"));
  auto log_of = [&](const char* who) { return read_file(temp_file(std::string(who) + "_" + tag + ".out")); };

  Node node(NodeOptions{"test", kDomain, ""});
  auto truth_pub = node.publisher<msg::GroundTruth>(topics::kTruth, "sensor");
  auto pose = node.subscriber<msg::MocapPose>(topics::kMocapPose, "sensor", 4096);
  auto health = node.subscriber<msg::Health>("natnet/health", "health");

  // The truth: still, 1.2 m up, yawed 0.6 rad; stamped on the system clock as a plant's.
  const Eigen::Vector3d p_WB(1.0, -2.0, -1.2);
  const Eigen::Quaterniond q_WB(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitZ()));
  std::atomic<bool> running{true};
  std::thread plant([&] {
    while (running) {
      msg::GroundTruth g;
      g.stamp_ns(static_cast<std::uint64_t>(system_ns()));
      g.p_WB(to_array(p_WB));
      g.q_WB(to_array(q_WB));
      truth_pub->publish(g);
      std::this_thread::sleep_for(4ms);
    }
  });
  struct Join {
    std::atomic<bool>& running;
    std::thread& t;
    ~Join() {
      running = false;
      t.join();
    }
  } join{running, plant};

  ASSERT_TRUE(wait_for([&] { return pose->received() >= 100; }, 30s))
      << "poses received: " << pose->received() << "\n--- natnet:\n" << log_of("natnet") << "\n--- mocap:\n"
      << log_of("mocap");

  // Every pose is the truth within the noise (2 mm, 4 mrad std: 10 sigma), tracked, of body 3,
  // and stamped no later than it arrived.
  std::size_t checked = 0;
  pose->drain([&](const msg::MocapPose& m) {
    EXPECT_EQ(m.rigid_body_id(), 3u);
    EXPECT_TRUE(m.tracked());
    EXPECT_LT((to_eigen(m.p_WB()) - p_WB).norm(), 0.035) << to_eigen(m.p_WB()).transpose();
    EXPECT_LT(to_quat(m.q_WB()).angularDistance(q_WB), 0.04);
    EXPECT_EQ(m.origin_ns(), m.stamp_ns());
    EXPECT_LE(static_cast<std::int64_t>(m.stamp_ns()), system_ns());
    ++checked;
  });
  EXPECT_GE(checked, 100u);

  // Garbage on the data port: random bytes, a cut frame header, a wrong message id.
  std::mt19937_64 rng(19);
  for (int i = 0; i < 200; ++i) {
    std::vector<std::uint8_t> junk(1 + rng() % 300);
    for (auto& b : junk) b = std::uint8_t(rng());
    if (i % 2 == 0) junk[0] = 7, junk[1] = 0;  // looks like a frame
    send_udp(junk);
  }
  send_udp({7, 0, 100, 0, 1, 2});
  send_udp({42, 0, 0, 0});
  // Well-formed frames of the server's version (4.1) with a NaN position, and with the rigid
  // bodies' byte count pointing past the packet.
  natnet::Frame bad;
  bad.rigid_bodies.resize(1);
  bad.rigid_bodies[0].id = 3;
  bad.rigid_bodies[0].params = natnet::kTrackingValid;
  bad.rigid_bodies[0].x = std::nanf("");
  send_udp(natnet::write_frame(bad, natnet::Version{4, 1}));
  bad.rigid_bodies[0].x = 0.0f;
  std::vector<std::uint8_t> overrun = natnet::write_frame(bad, natnet::Version{4, 1});
  overrun[4 + 4 + 8 + 8 + 4 + 1] = 0x7f;  // frame number, two empty sections, the body count: its byte count
  send_udp(overrun);
  ASSERT_TRUE(wait_for([&] {
    const auto h = health->latest();
    return h && drops(*h, "natnet/data") >= 150 && drops(*h, "natnet/data", "non-finite") > 0 &&
           drops(*h, "natnet/data", "byte-count-overrun") > 0;
  }, 20s)) << "garbage not counted; last health: " << (health->latest() ? health->latest()->detail() : "none");
  const auto h = health->latest();
  EXPECT_GE(drops(*h, "natnet/data", "truncated"), 1u);
  EXPECT_GE(drops(*h, "natnet/data", "unexpected-message"), 1u);
  EXPECT_EQ(drops(*h, "natnet/data", "non-finite"), 1u);
  EXPECT_EQ(drops(*h, "natnet/data", "byte-count-overrun"), 1u);
  for (const auto& d : h->drops()) std::cout << "dropped " << d.topic() << " " << d.reason() << ": " << d.count() << "\n";

  // A flood: 20000 datagrams as fast as one socket sends them. Each is either read and dropped
  // or dropped by the kernel for a full buffer (counted as overflow); none is lost uncounted.
  const std::uint64_t dropped_before = drops(*h, "natnet/data");
  {
    const int fd = ::socket(AF_INET, SOCK_DGRAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(kDataPort);
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const std::uint8_t junk[8] = {42, 0, 4, 0, 1, 2, 3, 4};
    for (int i = 0; i < 20000; ++i) ::sendto(fd, junk, sizeof junk, 0, reinterpret_cast<const sockaddr*>(&a), sizeof a);
    ::close(fd);
  }
  EXPECT_TRUE(wait_for([&] { return drops(*health->latest(), "natnet/data") >= dropped_before + 20000; }, 20s))
      << drops(*health->latest(), "natnet/data") - dropped_before;
  std::cout << "flood: " << drops(*health->latest(), "natnet/data", "overflow") << " of 20000 dropped by the kernel\n";

  // The ingest lives on and still publishes.
  const std::uint64_t before = pose->received();
  EXPECT_TRUE(wait_for([&] { return pose->received() >= before + 50; }, 20s));
  EXPECT_FALSE(ingest.poll().has_value()) << log_of("natnet");
  EXPECT_EQ(health->latest()->state(), msg::HEALTH_OK) << health->latest()->detail();

  const ExitStatus si = ingest.terminate(10s);
  const ExitStatus sm = mocap.terminate(10s);
  EXPECT_TRUE(si.exited && si.code == 0) << si.describe();
  EXPECT_TRUE(sm.exited && sm.code == 0) << sm.describe();
}

TEST(NatNetLink, MockMotiveServerToIngestToMocapPose) {
  run_link(false);
  run_link(true);
}

TEST(NatNetLink, NatNetPathRefusesLockstep) {
  for (const std::vector<std::string>& argv :
       {std::vector<std::string>{bin("swiftlet_natnet"), "--lockstep"},
        std::vector<std::string>{bin("swiftlet_mocap"), "--lockstep", "--set", "output=natnet"}}) {
    std::vector<std::string> a = argv;
    a.insert(a.end(), {"--domain", std::to_string(kDomain), "--lockstep-timeout", "1"});
    const std::string out = temp_file("lockstep.out");
    ChildProcess p(a, {{"SWIFTLET_LOG_DIR", ::testing::TempDir()}}, out);
    ASSERT_TRUE(wait_for([&] { return p.poll().has_value(); }, 30s)) << argv[0];
    EXPECT_EQ(p.poll()->code, 2) << read_file(out);
    EXPECT_NE(read_file(out).find("lockstep"), std::string::npos) << read_file(out);
  }
}

}  // namespace
