// The lockstep tick board (common/tick_board.hpp) without DDS: what a master and its followers
// post and take, slots by name, wake-ups, and the errors that name the segment.
#include "common/tick_board.hpp"

#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>
#include <thread>

#include <gtest/gtest.h>

namespace {

using namespace swiftlet;

std::string board_name(const std::string& what) {
  return "swiftlet_test_" + what + "_" + std::to_string(getpid());
}

msg::Clock tick(std::uint64_t stamp_ns) {
  msg::Clock c;
  c.stamp_ns(stamp_ns);
  c.seq(stamp_ns / 1000);
  c.written_before_ns(123456789);
  msg::TopicCount n;
  n.topic("sensors/imu");
  n.published(stamp_ns / 1000);
  c.counts().push_back(n);
  c.admitted().push_back("estimator");
  return c;
}

msg::StepDone done(const std::string& who, std::uint64_t stamp_ns) {
  msg::StepDone d;
  d.participant(who);
  d.stamp_ns(stamp_ns);
  msg::TopicCount n;
  n.topic("estimator/state");
  n.published(7);
  d.counts().push_back(n);
  return d;
}

TEST(TickBoard, EachFollowerTakesAPostedTickOnce) {
  const auto master = TickBoard::create(board_name("clock"));
  const auto follower = TickBoard::open(master->name());
  std::uint64_t seen = 0;
  msg::Clock got;
  EXPECT_FALSE(follower->take_clock(seen, got));  // nothing posted yet
  const std::uint32_t before = follower->clocks();
  master->post_clock(tick(2000));
  EXPECT_EQ(follower->clocks(), before + 1);
  ASSERT_TRUE(follower->take_clock(seen, got));
  EXPECT_EQ(got, tick(2000));
  EXPECT_FALSE(follower->take_clock(seen, got));
  master->post_clock(tick(4000));
  ASSERT_TRUE(follower->take_clock(seen, got));
  EXPECT_EQ(got.stamp_ns(), 4000u);
  // Another follower's reads are its own.
  std::uint64_t other_seen = 0;
  EXPECT_TRUE(TickBoard::open(master->name())->take_clock(other_seen, got));
}

TEST(TickBoard, TheMasterTakesEachSlotsNewestStepDoneOnce) {
  const auto master = TickBoard::create(board_name("done"));
  const auto a = TickBoard::open(master->name());
  const int slot_a = a->claim("attitude");
  const int slot_b = a->claim("guidance");
  EXPECT_NE(slot_a, slot_b);
  EXPECT_EQ(a->claim("attitude"), slot_a);  // a restarted participant gets its slot back

  const std::uint32_t acks = master->acks();
  a->post_done(slot_a, done("attitude", 0));  // a hello acknowledges nothing
  EXPECT_EQ(master->acks(), acks);
  EXPECT_EQ(master->acked_stamp("attitude"), 0u);
  a->post_done(slot_a, done("attitude", 2000));
  a->post_done(slot_b, done("guidance", 2000));
  EXPECT_EQ(master->acks(), acks + 2);
  EXPECT_EQ(master->acked_stamp("attitude"), 2000u);
  EXPECT_EQ(master->acked_stamp("nobody"), 0u);

  std::vector<msg::StepDone> taken;
  master->take_done([&](const msg::StepDone& d) { taken.push_back(d); });
  ASSERT_EQ(taken.size(), 2u);
  EXPECT_EQ(taken[0], done("attitude", 2000));  // the newest: the hello before it is gone
  EXPECT_EQ(taken[1], done("guidance", 2000));
  taken.clear();
  master->take_done([&](const msg::StepDone& d) { taken.push_back(d); });
  EXPECT_TRUE(taken.empty());
}

TEST(TickBoard, TheExpectedLastAckWakesTheMaster) {
  const auto master = TickBoard::create(board_name("wake"));
  const auto follower = TickBoard::open(master->name());
  const int slots[] = {follower->claim("a"), follower->claim("b")};
  const std::uint32_t start = master->acks();
  master->expect_acks(start + 2);
  std::thread acks([&] {
    follower->post_done(slots[0], done("a", 1000));
    follower->post_done(slots[1], done("b", 1000));
  });
  const auto t0 = std::chrono::steady_clock::now();
  for (std::uint32_t seen = master->acks(); seen != start + 2; seen = master->acks()) {
    master->wait_acks(seen, std::chrono::seconds(30));
  }
  acks.join();
  EXPECT_EQ(master->acks(), start + 2);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));  // woken, not timed out
}

TEST(TickBoard, WakeAllEndsAFollowersWait) {
  const auto master = TickBoard::create(board_name("stop"));
  const auto follower = TickBoard::open(master->name());
  const auto t0 = std::chrono::steady_clock::now();
  std::thread waiter([&] { follower->wait_clock(follower->clocks(), std::chrono::seconds(30)); });
  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // let it wait (either way, it must end)
  master->wake_all();
  waiter.join();
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(20));
}

TEST(TickBoard, ErrorsNameTheSegmentAndTheOption) {
  const std::string name = board_name("missing");
  try {
    TickBoard::open(name);
    FAIL() << "opened a board no one made";
  } catch (const TickBoardError& e) {
    EXPECT_NE(std::string(e.what()).find("/dev/shm/" + name), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--lockstep-board"), std::string::npos) << e.what();
  }
  // A file of another size is no board.
  { std::ofstream("/dev/shm/" + name) << "not a board"; }
  EXPECT_THROW(TickBoard::open(name), TickBoardError);
  std::filesystem::remove("/dev/shm/" + name);
}

TEST(TickBoard, TheCreatorRemovesIt) {
  const std::string name = board_name("removed");
  {
    const auto master = TickBoard::create(name);
    EXPECT_TRUE(std::filesystem::exists("/dev/shm/" + name));
  }
  EXPECT_FALSE(std::filesystem::exists("/dev/shm/" + name));
  EXPECT_THROW(TickBoard::open(name), TickBoardError);
}

TEST(TickBoard, SlotsRunOutWithTheParticipantNamed) {
  const auto board = TickBoard::create(board_name("full"));
  for (int i = 0; i < TickBoard::kSlots; ++i) board->claim("p" + std::to_string(i));
  try {
    board->claim("one-too-many");
    FAIL() << "a slot past the last";
  } catch (const TickBoardError& e) {
    EXPECT_NE(std::string(e.what()).find("'one-too-many'"), std::string::npos) << e.what();
  }
}

}  // namespace
