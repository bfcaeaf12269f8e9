// The MCAP writer's framing, byte by byte where the specification fixes it, and the reader of
// `swiftlet import` on what the writer wrote; the structure as a whole is read by @mcap/core in
// test_mcap.sh.

#include "tools/mcap/idl_texts.hpp"
#include "tools/mcap/mcap_reader.hpp"
#include "tools/mcap/mcap_writer.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <iterator>
#include <sstream>

namespace swiftlet::mcap {
namespace {

std::uint64_t u64_at(const std::string& s, std::size_t at) {
  std::uint64_t x = 0;
  for (int i = 7; i >= 0; --i) x = (x << 8) | static_cast<unsigned char>(s[at + i]);
  return x;
}
std::uint32_t u32_at(const std::string& s, std::size_t at) {
  return static_cast<std::uint32_t>(u64_at(s.substr(at, 4) + std::string(4, '\0'), 0));
}
std::uint32_t crc_of(const std::string& s, std::size_t from, std::size_t to) {
  return crc32({reinterpret_cast<const unsigned char*>(s.data()) + from, to - from});
}

std::string write(std::uint64_t chunk_size = 1u << 20) {
  std::ostringstream out;
  Writer w(out, {"", "test", chunk_size});
  const auto s = w.add_schema("swiftlet::msg::GroundTruth", "omgidl", "struct GroundTruth { double x; };");
  const auto c = w.add_channel(s, "sim/truth", "cdr", {{"qos_profile", "sensor"}});
  const unsigned char data[] = {0, 1, 0, 0, 1, 2, 3, 4, 5, 6, 7, 8};
  for (std::uint64_t t = 0; t < 100; ++t) w.add_message(c, static_cast<std::uint32_t>(t), 1000 * t, 1000 * t, data);
  const unsigned char json[] = {'{', '}'};
  w.add_attachment(99000, 0, "metrics.json", "application/json", json);
  w.add_metadata("run", {{"mode", "lockstep"}});
  w.finish();
  return out.str();
}

TEST(McapWriter, Crc32IsTheIeeeCrc) {
  const std::string check = "123456789";
  EXPECT_EQ(crc32({reinterpret_cast<const unsigned char*>(check.data()), check.size()}), 0xCBF43926u);
  // Continued over two parts, as for the footer.
  EXPECT_EQ(crc32({reinterpret_cast<const unsigned char*>(check.data()) + 4, 5},
                  crc32({reinterpret_cast<const unsigned char*>(check.data()), 4})),
            0xCBF43926u);
}

TEST(McapWriter, MagicHeaderFooterAndCrcs) {
  const std::string f = write();
  const std::string magic("\x89MCAP0\r\n", 8);
  ASSERT_GT(f.size(), 16u + 29u);
  EXPECT_EQ(f.substr(0, 8), magic);
  EXPECT_EQ(f.substr(f.size() - 8), magic);
  EXPECT_EQ(f[8], '\x01');  // Header
  const std::size_t footer = f.size() - 8 - 29;
  ASSERT_EQ(f[footer], '\x02');
  EXPECT_EQ(u64_at(f, footer + 1), 20u);
  const std::uint64_t summary_start = u64_at(f, footer + 9);
  const std::uint64_t summary_offset_start = u64_at(f, footer + 17);
  ASSERT_GT(summary_start, 0u);
  ASSERT_GT(summary_offset_start, summary_start);
  EXPECT_EQ(u32_at(f, footer + 25), crc_of(f, summary_start, footer + 25));
  // Data End right before the summary, its CRC over everything before it.
  const std::size_t data_end = summary_start - 13;
  ASSERT_EQ(f[data_end], '\x0f');
  EXPECT_EQ(u32_at(f, data_end + 9), crc_of(f, 0, data_end));
  // The summary offsets are records of opcode 0x0E up to the footer.
  for (std::size_t at = summary_offset_start; at < footer; at += 9 + u64_at(f, at + 1)) EXPECT_EQ(f[at], '\x0e');
}

TEST(McapWriter, SmallChunksAreIndexedEach) {
  const std::string one = write();
  const std::string many = write(256);
  EXPECT_GT(many.size(), one.size());  // more chunks, more indexes
  // The Statistics record's chunk count: find it through its summary offset.
  auto chunks_of = [](const std::string& f) {
    const std::size_t footer = f.size() - 8 - 29;
    for (std::size_t at = u64_at(f, footer + 17); at < footer; at += 9 + 17) {
      if (f[at + 9] == '\x0b') {
        const std::size_t st = u64_at(f, at + 10);
        return u32_at(f, st + 9 + 8 + 2 + 4 + 4 + 4);
      }
    }
    return 0u;
  };
  EXPECT_EQ(chunks_of(one), 1u);
  EXPECT_GT(chunks_of(many), 10u);
}

TEST(McapWriter, SameCallsSameBytes) { EXPECT_EQ(write(), write()); }

TEST(IdlTexts, EveryTopicTypeHasItsSchema) {
  for (const char* t : {"swiftlet::msg::GroundTruth", "swiftlet::msg::Health", "swiftlet::msg::StepDone",
                        "swiftlet::msg::ParamReply"}) {
    const auto s = schema_text_of(t);
    ASSERT_TRUE(s) << t;
    EXPECT_NE(s->find("module swiftlet"), std::string::npos) << t;
  }
  EXPECT_FALSE(schema_text_of("swiftlet::msg::NoSuchType"));
}

}  // namespace
}  // namespace swiftlet::mcap

namespace swiftlet::mcap {
namespace {

// The reader of `swiftlet import` gives back what the writer wrote, across several chunks.
TEST(McapReader, ReadsWhatTheWriterWrote) {
  const std::string path = ::testing::TempDir() + "/swiftlet_mcap_reader.mcap";
  {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    Writer w(out, {"", "test", 300});
    const auto s = w.add_schema("swiftlet::msg::ImuSample", "omgidl", "IDL");
    const auto c = w.add_channel(s, "sensors/imu", "cdr", {{"qos_profile", "sensor"}, {"writers", "plant"}});
    for (std::uint32_t i = 0; i < 50; ++i) {
      const unsigned char data[] = {0, 1, 0, 0, static_cast<unsigned char>(i)};
      w.add_message(c, i, 10u * i, 10u * i + 1, data);
    }
    const unsigned char json[] = {'{', '}'};
    w.add_attachment(500, 0, "metrics.json", "application/json", json);
    w.add_metadata("run", {{"mode", "lockstep"}});
    w.finish();
  }
  std::vector<Message> messages;
  std::vector<Channel> channels;
  std::string attachment, mode;
  read_mcap(path, {[](const Schema& s) { EXPECT_EQ(s.name, "swiftlet::msg::ImuSample"); },
                   [&](const Channel& c) { channels.push_back(c); },
                   [&](const Message& m) { messages.push_back(m); },
                   [&](const Attachment& a) { attachment = a.name + "=" + a.data; },
                   [&](const std::string& name, const std::map<std::string, std::string>& m) {
                     if (name == "run") mode = m.at("mode");
                   }});
  ASSERT_EQ(channels.size(), 1u);
  EXPECT_EQ(channels[0].topic, "sensors/imu");
  EXPECT_EQ(channels[0].metadata.at("writers"), "plant");
  ASSERT_EQ(messages.size(), 50u);
  EXPECT_EQ(messages[49].sequence, 49u);
  EXPECT_EQ(messages[49].log_time, 490u);
  EXPECT_EQ(messages[49].publish_time, 491u);
  EXPECT_EQ(messages[49].data, std::string("\0\1\0\0\x31", 5));
  EXPECT_EQ(attachment, "metrics.json={}");
  EXPECT_EQ(mode, "lockstep");

  // A copy cut short is refused, naming the cause.
  std::ifstream in(path, std::ios::binary);
  const std::string whole(std::istreambuf_iterator<char>(in), {});
  std::ofstream(path, std::ios::binary | std::ios::trunc) << whole.substr(0, whole.size() / 2);
  try {
    read_mcap(path, {});
    FAIL() << "a cut file was read";
  } catch (const ReadError& e) {
    EXPECT_NE(std::string(e.what()).find("cut short"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace swiftlet::mcap
