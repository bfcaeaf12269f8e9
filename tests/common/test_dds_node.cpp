// In-process DDS round trips. Each test uses its own domain id (tests/README.md lists them) so
// ctest can run them in parallel.
#include "common/dds_node.hpp"
#include "common/time.hpp"
#include "tests/common/wait_for.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <mutex>
#include <thread>

namespace {

using namespace swiftlet;
using namespace std::chrono_literals;

using swiftlet::test::wait_for;

TEST(DdsNode, PublishesAndReceivesWithSequenceNumbers) {
  Node a(NodeOptions{"a", 21, ""});
  Node b(NodeOptions{"b", 21, ""});
  // Reliable, so a loaded machine cannot drop one of the five (sensor is best effort).
  auto pub = a.publisher<msg::ImuSample>(topics::kImu, "service");
  auto sub = b.subscriber<msg::ImuSample>(topics::kImu, "service");
  ASSERT_TRUE(wait_for([&] { return sub->matched_publishers() == 1 && pub->matched_subscribers() == 1; }));
  for (int i = 0; i < 5; ++i) {
    msg::ImuSample s;
    s.stamp_ns(1000u + static_cast<unsigned>(i));
    s.w_WB_B({0.1 * i, 0.0, 0.0});
    ASSERT_TRUE(pub->publish(s));
  }
  ASSERT_TRUE(wait_for([&] { return sub->received() == 5; }));
  std::vector<std::uint64_t> seqs;
  sub->drain([&](const msg::ImuSample& s) { seqs.push_back(s.seq()); });
  EXPECT_EQ(seqs, (std::vector<std::uint64_t>{0, 1, 2, 3, 4}));
  EXPECT_EQ(sub->latest()->stamp_ns(), 1004u);
  EXPECT_EQ(pub->published(), 5u);
}

TEST(DdsNode, SourcedCallbackGetsTheWritersWriteTime) {
  Node a(NodeOptions{"a", 21, ""});
  Node b(NodeOptions{"b", 21, ""});
  auto pub = a.publisher<msg::Health>("y/health", "service");
  auto sub = b.subscriber<msg::Health>("y/health", "service");
  std::mutex m;
  std::vector<std::pair<std::int64_t, std::int64_t>> seen;  // source_ns, time seen
  sub->on_sample_sourced([&](const msg::Health&, std::int64_t source_ns) {
    std::lock_guard lock(m);
    seen.emplace_back(source_ns, system_ns());
  });
  ASSERT_TRUE(wait_for([&] { return sub->matched_publishers() == 1 && pub->matched_subscribers() == 1; }));
  const std::int64_t before = system_ns();
  msg::Health h;
  ASSERT_TRUE(pub->publish(h));
  ASSERT_TRUE(wait_for([&] { return sub->received() == 1; }));
  std::lock_guard lock(m);
  ASSERT_EQ(seen.size(), 1u);
  // A millisecond either side: the DDS clock may round; what matters is the system clock.
  EXPECT_GE(seen[0].first, before - 1'000'000);
  EXPECT_LE(seen[0].first, seen[0].second + 1'000'000);
}

// The names the launcher checks a secured start with (tools/launch/secured_start.hpp); a node
// that leaves is dropped from its peers' lists.
TEST(DdsNode, KnowsItsPeersByName) {
  Node a(NodeOptions{"peer-a", 23, ""});
  auto has = [](const Node& n, const std::string& name) {
    const auto p = n.peers();
    return std::find(p.begin(), p.end(), name) != p.end();
  };
  {
    Node b(NodeOptions{"peer-b", 23, ""});
    ASSERT_TRUE(wait_for([&] { return has(a, "peer-b") && has(b, "peer-a"); }));
    EXPECT_FALSE(has(a, "peer-a"));  // not itself
  }
  EXPECT_TRUE(wait_for([&] { return !has(a, "peer-b"); }));
}

TEST(DdsNode, QueueOverflowIsCounted) {
  Node a(NodeOptions{"a", 22, ""});
  auto pub = a.publisher<msg::Health>("x/health", "service");
  auto sub = a.subscriber<msg::Health>("x/health", "service", 2);
  ASSERT_TRUE(wait_for([&] { return sub->matched_publishers() == 1 && pub->matched_subscribers() == 1; }));
  for (int i = 0; i < 6; ++i) {
    msg::Health h;
    pub->publish(h);
  }
  ASSERT_TRUE(wait_for([&] { return sub->received() == 6; }));
  EXPECT_EQ(sub->drain([](const msg::Health&) {}), 2u);
  EXPECT_EQ(a.drops().count("x/health", "queue-overflow"), 4u);
}

TEST(DdsNode, BadProfileAndDomainAreClearErrors) {
  Node a(NodeOptions{"a", 23, ""});
  try {
    a.publisher<msg::ImuSample>(topics::kImu, "sensr");
    FAIL();
  } catch (const DdsError& e) {
    EXPECT_NE(std::string(e.what()).find("no data_writer profile 'sensr'"), std::string::npos) << e.what();
  }
  EXPECT_THROW(Node(NodeOptions{"b", 400, ""}), DdsError);
  EXPECT_THROW(a.subscriber<msg::Health>(topics::kImu, "sensor"), DdsError);  // topic type clash
}

}  // namespace
