#pragma once
// A reader of MCAP files, for `swiftlet import`: a linear pass over the data section, written
// from the specification like the writer. Unchunked messages and uncompressed chunks are read
// (what swiftlet writes, and what many writers write); a compressed chunk is an error that names
// its compression. Chunk and attachment CRCs are checked where they are set.
// No DDS participant: it reads and writes files only.

#include <cstdint>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <vector>

namespace swiftlet::mcap {

class ReadError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Schema {
  std::uint16_t id = 0;
  std::string name, encoding, data;
};
struct Channel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};
struct Message {
  std::uint16_t channel_id = 0;
  std::uint32_t sequence = 0;
  std::uint64_t log_time = 0, publish_time = 0;
  std::string data;
};
struct Attachment {
  std::uint64_t log_time = 0, create_time = 0;
  std::string name, media_type, data;
};

struct ReadHandlers {
  std::function<void(const Schema&)> schema;
  std::function<void(const Channel&)> channel;
  std::function<void(const Message&)> message;
  std::function<void(const Attachment&)> attachment;
  std::function<void(const std::string& name, const std::map<std::string, std::string>&)> metadata;
};

/// Reads the file at path, calling the handlers in file order; throws ReadError naming what is
/// wrong (and where) when the file is not an MCAP file this reader can read.
void read_mcap(const std::string& path, const ReadHandlers& handlers);

}  // namespace swiftlet::mcap
