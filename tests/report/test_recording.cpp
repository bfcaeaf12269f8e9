// The recording file: samples keep their writer's source time, and recordings from before
// source_ns existed still open (their samples read 0).
#include "synthetic.hpp"

#include <gtest/gtest.h>

#include <sqlite3.h>

namespace swiftlet::report {
namespace {

std::vector<recorder::RawSample> read_all(const std::string& path, const std::string& topic) {
  recorder::Recording rec(path, recorder::Recording::Mode::ReadOnly);
  std::vector<recorder::RawSample> out;
  rec.for_each(topic, [&](const recorder::RawSample& r) { out.push_back(r); });
  return out;
}

TEST(Recording, KeepsTheSourceTimeOfEachSample) {
  const std::string path = test::fresh_dir("recording_source") + "/recording.sqlite";
  {
    recorder::Recording rec(path, recorder::Recording::Mode::ReadWrite);
    rec.add_topic("x/health", "swiftlet::msg::Health");
    rec.append({recorder::RawSample{"x/health", 0, 10, 20, {1, 2}, 1'700'000'000'000'000'123},
                recorder::RawSample{"x/health", 1, 11, 21, {3}, 0}});
  }
  const auto samples = read_all(path, "x/health");
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0].source_ns, 1'700'000'000'000'000'123);
  EXPECT_EQ(samples[0].recv_ns, 20);
  EXPECT_EQ(samples[0].data, (std::vector<unsigned char>{1, 2}));
  EXPECT_EQ(samples[1].source_ns, 0);
}

TEST(Recording, OpensARecordingWithoutSourceTimes) {
  const std::string path = test::fresh_dir("recording_old_schema") + "/recording.sqlite";
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(path.c_str(), &db), SQLITE_OK);
  const char* old_schema =
      "CREATE TABLE topics(name TEXT PRIMARY KEY, type TEXT NOT NULL);"
      "CREATE TABLE samples(id INTEGER PRIMARY KEY, topic TEXT NOT NULL, seq INTEGER NOT NULL, "
      "stamp_ns INTEGER NOT NULL, recv_ns INTEGER NOT NULL, data BLOB NOT NULL);"
      "INSERT INTO samples(topic, seq, stamp_ns, recv_ns, data) VALUES('x/health', 0, 5, 6, x'07');";
  ASSERT_EQ(sqlite3_exec(db, old_schema, nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);

  auto samples = read_all(path, "x/health");  // read-only: nothing is changed
  ASSERT_EQ(samples.size(), 1u);
  EXPECT_EQ(samples[0].source_ns, 0);
  EXPECT_EQ(samples[0].stamp_ns, 5);

  {
    recorder::Recording rec(path, recorder::Recording::Mode::ReadWrite);  // gains the column
    rec.append({recorder::RawSample{"x/health", 1, 8, 9, {8}, 42}});
  }
  samples = read_all(path, "x/health");
  ASSERT_EQ(samples.size(), 2u);
  EXPECT_EQ(samples[0].source_ns, 0);
  EXPECT_EQ(samples[1].source_ns, 42);
}

}  // namespace
}  // namespace swiftlet::report
