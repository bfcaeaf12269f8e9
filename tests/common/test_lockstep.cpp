// Lockstep membership in one process: a participant announced mid-run is admitted at the next
// tick, sees exactly the samples published from its first tick on, and leaves after the tick it
// acknowledged; the others never miss a sample; by DDS (domain 24) and by the tick board (domain
// 99; tests/README.md).
#include "common/lockstep.hpp"
#include "common/lockstep_release.hpp"
#include "common/tick_board.hpp"

#include <unistd.h>

#include <deque>
#include <string>

#include <gtest/gtest.h>

#include <memory>
#include <thread>
#include <vector>

namespace {

using namespace swiftlet;

constexpr std::int64_t kTickNs = 1'000'000;  // master loop at 1 kHz
constexpr std::uint64_t kJoinAt = 20, kLeaveAt = 60, kEndAt = 100;  // ticks

std::uint64_t tick_of(std::int64_t t_ns) { return static_cast<std::uint64_t>(t_ns / kTickNs); }

// A follower process's worth of state: node, executor, one reader and one writer.
struct Member {
  std::unique_ptr<Node> node;
  std::unique_ptr<LockstepFollower> exec;
  std::unique_ptr<Subscriber<msg::ImuSample>> from_master;
  std::unique_ptr<Publisher<msg::Health>> out;
  std::vector<std::uint64_t> seqs;          // seq of every master sample released to it
  std::vector<std::uint64_t> first_tick;    // tick of its first loop run
  std::thread thread;

  Member(const std::string& name, bool observe, int domain, std::shared_ptr<TickBoard> board) {
    node = std::make_unique<Node>(NodeOptions{name, domain, ""});
    LockstepOptions o;
    o.observe_acks = observe;
    o.board = std::move(board);
    o.timeout = std::chrono::seconds(20);
    exec = std::make_unique<LockstepFollower>(*node, o);
    node->set_gated(true);
    from_master = node->subscriber<msg::ImuSample>("test/master", "sensor", 1024);
    out = node->publisher<msg::Health>("test/" + name, "health");
  }
  void loop(std::int64_t t) {
    if (first_tick.empty()) first_tick.push_back(tick_of(t));
    from_master->drain([&](const msg::ImuSample& s) { seqs.push_back(s.seq()); });
    msg::Health h;
    h.stamp_ns(static_cast<std::uint64_t>(t));
    out->publish(h);
  }
  void start() {
    exec->add_periodic(node->name(), 1000.0, [this](std::int64_t t) { loop(t); });
    thread = std::thread([this] { exec->spin(); });
  }
  void finish() {
    exec->stop();
    if (thread.joinable()) thread.join();
  }
};

// The carrier of Clock and StepDone: DDS, or a tick board the test makes (a launcher's job).
struct Carrier {
  const char* name;
  int domain;
  bool board;
};

void PrintTo(const Carrier& c, std::ostream* os) { *os << c.name; }

class Lockstep : public ::testing::TestWithParam<Carrier> {};

TEST_P(Lockstep, ParticipantJoinsAndLeavesAtTickBoundaries) {
  const int domain = GetParam().domain;
  const auto board =
      GetParam().board ? TickBoard::create("swiftlet_test_board_" + std::to_string(getpid())) : nullptr;
  // Every participant maps the board on its own, as a process would.
  const auto open_board = [&] { return board ? TickBoard::open(board->name()) : nullptr; };
  Node master_node(NodeOptions{"plant", domain, ""});
  LockstepOptions mo;
  mo.timeout = std::chrono::seconds(20);
  mo.board = open_board();
  LockstepMaster master(master_node, 1, static_cast<std::int64_t>(kEndAt) * kTickNs, mo);
  master_node.set_gated(true);
  auto master_pub = master_node.publisher<msg::ImuSample>("test/master", "sensor");
  master.add_periodic("plant", 1000.0, [&](std::int64_t t) {
    msg::ImuSample s;
    s.stamp_ns(static_cast<std::uint64_t>(t));
    master_pub->publish(s);
  });

  Member a("a", true, domain, open_board());
  std::unique_ptr<Member> b;
  auto b_reader = a.node->subscriber<msg::Health>("test/b", "health", 1024);
  std::vector<std::uint64_t> b_stamps_seen_by_a;
  std::thread starter;
  a.exec->add_periodic("launcher", 1000.0, [&](std::int64_t t) {
    b_reader->drain([&](const msg::Health& h) { b_stamps_seen_by_a.push_back(h.stamp_ns()); });
    const auto k = tick_of(t);
    if (k == kJoinAt) {
      // As the launcher starts a process or a thread: the loop may run on a DDS listener thread,
      // which must not wait for a new participant's discovery.
      starter = std::thread([&] {
        b = std::make_unique<Member>("b", false, domain, open_board());
        b->start();
      });
      a.exec->announce_join("b");
    }
    if (k == kLeaveAt) {
      a.exec->end_after_tick("b", [&] {
        starter.join();  // long done: b said hello before it was admitted
        b->finish();
      });
    }
  });
  a.start();
  std::thread m([&] { master.spin(); });
  m.join();
  a.finish();
  ASSERT_TRUE(b);

  // The master published seq k-1 at tick k; a sample is released at the tick it was published.
  ASSERT_EQ(a.seqs.size(), kEndAt);
  for (std::uint64_t i = 0; i < a.seqs.size(); ++i) EXPECT_EQ(a.seqs[i], i);
  // b: admitted the tick after its announcement, first sample the one of that tick, no gaps,
  // and its last tick the one after which it left.
  ASSERT_EQ(b->first_tick, std::vector<std::uint64_t>{kJoinAt + 1});
  ASSERT_EQ(b->seqs.size(), kLeaveAt - kJoinAt);
  for (std::uint64_t i = 0; i < b->seqs.size(); ++i) EXPECT_EQ(b->seqs[i], kJoinAt + i);
  // a received every sample b published (one per tick it ran), each a tick later.
  ASSERT_EQ(b_stamps_seen_by_a.size(), kLeaveAt - kJoinAt);
  EXPECT_EQ(b_stamps_seen_by_a.front(), (kJoinAt + 1) * kTickNs);
  EXPECT_EQ(b_stamps_seen_by_a.back(), kLeaveAt * kTickNs);
}

INSTANTIATE_TEST_SUITE_P(Carriers, Lockstep,
                         ::testing::Values(Carrier{"dds", 24, false}, Carrier{"board", 99, true}),
                         [](const auto& p) { return std::string(p.param.name); });

}  // namespace

namespace {

struct Arrived {
  char writer;
  int seq;
  std::int64_t source_ns;
};

std::string order(const std::deque<Arrived>& pending, std::size_t n) {
  std::string s;
  for (std::size_t i = 0; i < n && i < pending.size(); ++i) s += pending[i].writer + std::to_string(pending[i].seq);
  return s;
}

}  // namespace

// The failover flake of 2026-12-18: the restarted guidance's first setpoint of this tick came in
// before the standby's of the tick before, and the attitude loop followed a different writer.
TEST(LockstepRelease, ReleasesWhatWasPublishedFirstWhenANewerSampleOvertook) {
  // a0 and b0 were published before the tick, a1 in it; a1 arrived before b0.
  std::deque<Arrived> pending{{'a', 0, 100}, {'a', 1, 300}, {'b', 0, 200}};
  swiftlet::order_for_release(pending, 2);
  EXPECT_EQ(order(pending, 2), "a0b0");
  EXPECT_EQ(order(pending, 3), "a0b0a1");
}

// The failover flake of 2026-12-23: the restarted guidance's sample of the tick before (counted)
// was still on its way, its writer resending history to a reader it had just matched, when the
// standby's sample of this tick (not counted) came in. Two arrived for a count of two, but only
// one of them was written before the tick was sent.
TEST(LockstepRelease, CountsOnlySamplesWrittenBeforeTheTick) {
  const std::int64_t tick_sent_ns = 250;
  std::deque<Arrived> pending{{'b', 0, 200}, {'b', 1, 300}};
  EXPECT_EQ(swiftlet::written_before(pending, tick_sent_ns), 1u);
  pending.push_back({'a', 0, 100});  // the late one
  EXPECT_EQ(swiftlet::written_before(pending, tick_sent_ns), 2u);
  swiftlet::order_for_release(pending, 2);
  EXPECT_EQ(order(pending, 2), "a0b0");
  EXPECT_EQ(swiftlet::written_before(pending, 0), 3u);  // no bound: every arrived sample
}

TEST(LockstepRelease, KeepsArrivalOrderWhenEverySampleOrNoneGoes) {
  std::deque<Arrived> pending{{'b', 0, 200}, {'a', 0, 100}};
  swiftlet::order_for_release(pending, 2);
  EXPECT_EQ(order(pending, 2), "b0a0");
  swiftlet::order_for_release(pending, 0);
  EXPECT_EQ(order(pending, 2), "b0a0");
}

TEST(LockstepRelease, KeepsEachWritersOrderOnEqualClocks) {
  std::deque<Arrived> pending{{'a', 0, 100}, {'a', 1, 100}, {'b', 0, 50}, {'a', 2, 400}};
  swiftlet::order_for_release(pending, 3);
  EXPECT_EQ(order(pending, 4), "b0a0a1a2");
}
