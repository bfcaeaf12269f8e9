#include "tools/mcap/mcap_writer.hpp"

#include <array>
#include <stdexcept>

namespace swiftlet::mcap {

namespace {

constexpr unsigned char kMagic[8] = {0x89, 'M', 'C', 'A', 'P', 0x30, '\r', '\n'};

enum Op : std::uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

const std::array<std::uint32_t, 256>& crc_table() {
  static const auto table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t i = 0; i < 256; ++i) {
      std::uint32_t c = i;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[i] = c;
    }
    return t;
  }();
  return table;
}

std::uint32_t crc_of(const std::string& s, std::uint32_t crc = 0) {
  return crc32({reinterpret_cast<const unsigned char*>(s.data()), s.size()}, crc);
}

// Little-endian serialization of the record fields (the specification's "Serialization").
void u8(std::string& b, std::uint8_t x) { b.push_back(static_cast<char>(x)); }
void u16(std::string& b, std::uint16_t x) {
  for (int i = 0; i < 2; ++i) b.push_back(static_cast<char>((x >> (8 * i)) & 0xFF));
}
void u32(std::string& b, std::uint32_t x) {
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((x >> (8 * i)) & 0xFF));
}
void u64(std::string& b, std::uint64_t x) {
  for (int i = 0; i < 8; ++i) b.push_back(static_cast<char>((x >> (8 * i)) & 0xFF));
}
void str(std::string& b, const std::string& s) {
  if (s.size() > 0xFFFFFFFFu) throw std::runtime_error("mcap: string longer than 4 GiB");
  u32(b, static_cast<std::uint32_t>(s.size()));
  b += s;
}
void bytes32(std::string& b, const std::string& s) { str(b, s); }
void string_map(std::string& b, const std::map<std::string, std::string>& m) {
  std::string entries;
  for (const auto& [k, v] : m) {
    str(entries, k);
    str(entries, v);
  }
  bytes32(b, entries);
}
void count_map(std::string& b, const std::map<std::uint16_t, std::uint64_t>& m) {
  std::string entries;
  for (const auto& [k, v] : m) {
    u16(entries, k);
    u64(entries, v);
  }
  bytes32(b, entries);
}

// <opcode><uint64 content length><content>
std::string record(Op op, const std::string& content) {
  std::string r;
  r.reserve(9 + content.size());
  u8(r, op);
  u64(r, content.size());
  r += content;
  return r;
}

std::string as_string(std::span<const unsigned char> data) {
  return {reinterpret_cast<const char*>(data.data()), data.size()};
}

}  // namespace

std::uint32_t crc32(std::span<const unsigned char> data, std::uint32_t crc) {
  const auto& t = crc_table();
  crc = ~crc;
  for (unsigned char ch : data) crc = t[(crc ^ ch) & 0xFF] ^ (crc >> 8);
  return ~crc;
}

Writer::Writer(std::ostream& out, Options options) : out_(out), options_(std::move(options)) {
  emit(std::string(reinterpret_cast<const char*>(kMagic), sizeof kMagic));
  std::string h;
  str(h, options_.profile);
  str(h, options_.library);
  emit(record(kHeader, h));
}

void Writer::emit(const std::string& bytes) {
  out_.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  data_crc_ = crc_of(bytes, data_crc_);
  offset_ += bytes.size();
}

std::uint16_t Writer::add_schema(const std::string& name, const std::string& encoding, const std::string& data) {
  if (schema_records_.size() >= 0xFFFE) throw std::runtime_error("mcap: too many schemas");
  const auto id = static_cast<std::uint16_t>(schema_records_.size() + 1);
  std::string c;
  u16(c, id);
  str(c, name);
  str(c, encoding);
  bytes32(c, data);
  schema_records_.push_back(record(kSchema, c));
  chunk_ += schema_records_.back();  // inside the chunk, before any message that needs it
  return id;
}

std::uint16_t Writer::add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                                  const std::map<std::string, std::string>& metadata) {
  if (channel_records_.size() >= 0xFFFE) throw std::runtime_error("mcap: too many channels");
  const auto id = static_cast<std::uint16_t>(channel_records_.size() + 1);
  std::string c;
  u16(c, id);
  u16(c, schema_id);
  str(c, topic);
  str(c, message_encoding);
  string_map(c, metadata);
  channel_records_.push_back(record(kChannel, c));
  chunk_ += channel_records_.back();
  channel_counts_[id] = 0;
  return id;
}

void Writer::add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time,
                         std::uint64_t publish_time, std::span<const unsigned char> data) {
  if (channel_id == 0 || channel_id > channel_records_.size()) throw std::runtime_error("mcap: message on an unknown channel");
  std::string c;
  c.reserve(22 + data.size());
  u16(c, channel_id);
  u32(c, sequence);
  u64(c, log_time);
  u64(c, publish_time);
  c += as_string(data);
  chunk_messages_[channel_id].emplace_back(log_time, chunk_.size());
  chunk_ += record(kMessage, c);
  if (!chunk_has_messages_) {
    chunk_start_ = chunk_end_ = log_time;
    chunk_has_messages_ = true;
  }
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  if (message_count_ == 0) first_time_ = last_time_ = log_time;
  first_time_ = std::min(first_time_, log_time);
  last_time_ = std::max(last_time_, log_time);
  ++message_count_;
  ++channel_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_size) close_chunk();
}

void Writer::close_chunk() {
  if (chunk_.empty()) return;
  ChunkIndexEntry e{};
  e.start_time = chunk_has_messages_ ? chunk_start_ : 0;
  e.end_time = chunk_has_messages_ ? chunk_end_ : 0;
  e.offset = offset_;
  e.uncompressed_size = chunk_.size();
  std::string c;
  c.reserve(chunk_.size() + 48);
  u64(c, e.start_time);
  u64(c, e.end_time);
  u64(c, chunk_.size());          // uncompressed_size
  u32(c, crc_of(chunk_));         // uncompressed_crc
  str(c, "");                     // compression: none
  u64(c, chunk_.size());          // records, uint64 length-prefixed
  c += chunk_;
  const std::string r = record(kChunk, c);
  e.length = r.size();
  emit(r);
  // One Message Index per channel with messages in the chunk, right after it, by channel id.
  const std::uint64_t index_start = offset_;
  for (const auto& [channel, entries] : chunk_messages_) {
    std::string m;
    u16(m, channel);
    std::string list;
    for (const auto& [t, off] : entries) {
      u64(list, t);
      u64(list, off);
    }
    bytes32(m, list);
    e.index_offsets[channel] = offset_;
    emit(record(kMessageIndex, m));
  }
  e.index_length = offset_ - index_start;
  chunk_index_.push_back(std::move(e));
  chunk_.clear();
  chunk_messages_.clear();
  chunk_has_messages_ = false;
}

void Writer::add_attachment(std::uint64_t log_time, std::uint64_t create_time, const std::string& name,
                            const std::string& media_type, std::span<const unsigned char> data) {
  close_chunk();
  std::string c;
  u64(c, log_time);
  u64(c, create_time);
  str(c, name);
  str(c, media_type);
  u64(c, data.size());
  c += as_string(data);
  u32(c, crc_of(c));  // of the preceding fields
  const std::string r = record(kAttachment, c);
  attachment_index_.push_back({offset_, r.size(), log_time, create_time, data.size(), name, media_type});
  emit(r);
}

void Writer::add_metadata(const std::string& name, const std::map<std::string, std::string>& metadata) {
  close_chunk();
  std::string c;
  str(c, name);
  string_map(c, metadata);
  const std::string r = record(kMetadata, c);
  metadata_index_.push_back({offset_, r.size(), name});
  emit(r);
}

std::vector<std::string> Writer::chunk_index_records() const {
  std::vector<std::string> records;
  for (const auto& e : chunk_index_) {
    std::string c;
    u64(c, e.start_time);
    u64(c, e.end_time);
    u64(c, e.offset);
    u64(c, e.length);
    count_map(c, e.index_offsets);
    u64(c, e.index_length);
    str(c, "");
    u64(c, e.uncompressed_size);  // compressed_size: the same, uncompressed
    u64(c, e.uncompressed_size);
    records.push_back(record(kChunkIndex, c));
  }
  return records;
}

std::vector<std::string> Writer::attachment_index_records() const {
  std::vector<std::string> records;
  for (const auto& e : attachment_index_) {
    std::string c;
    u64(c, e.offset);
    u64(c, e.length);
    u64(c, e.log_time);
    u64(c, e.create_time);
    u64(c, e.data_size);
    str(c, e.name);
    str(c, e.media_type);
    records.push_back(record(kAttachmentIndex, c));
  }
  return records;
}

std::vector<std::string> Writer::metadata_index_records() const {
  std::vector<std::string> records;
  for (const auto& e : metadata_index_) {
    std::string c;
    u64(c, e.offset);
    u64(c, e.length);
    str(c, e.name);
    records.push_back(record(kMetadataIndex, c));
  }
  return records;
}

std::string Writer::statistics_record() const {
  std::string c;
  u64(c, message_count_);
  u16(c, static_cast<std::uint16_t>(schema_records_.size()));
  u32(c, static_cast<std::uint32_t>(channel_records_.size()));
  u32(c, static_cast<std::uint32_t>(attachment_index_.size()));
  u32(c, static_cast<std::uint32_t>(metadata_index_.size()));
  u32(c, static_cast<std::uint32_t>(chunk_index_.size()));
  u64(c, message_count_ ? first_time_ : 0);
  u64(c, message_count_ ? last_time_ : 0);
  count_map(c, channel_counts_);
  return record(kStatistics, c);
}

void Writer::finish() {
  if (finished_) return;
  finished_ = true;
  close_chunk();
  {
    std::string c;
    u32(c, data_crc_);
    emit(record(kDataEnd, c));
  }

  // Summary: groups of one opcode each; the offsets of the groups follow.
  const std::uint64_t summary_start = offset_;
  std::string summary;
  std::vector<std::pair<Op, std::pair<std::uint64_t, std::uint64_t>>> groups;  // opcode, start, length
  auto group = [&](Op op, const std::vector<std::string>& records) {
    if (records.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& r : records) summary += r;
    groups.push_back({op, {start, summary_start + summary.size() - start}});
  };
  group(kSchema, schema_records_);
  group(kChannel, channel_records_);
  group(kChunkIndex, chunk_index_records());
  group(kAttachmentIndex, attachment_index_records());
  group(kMetadataIndex, metadata_index_records());
  group(kStatistics, {statistics_record()});
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [op, range] : groups) {
    std::string c;
    u8(c, op);
    u64(c, range.first);
    u64(c, range.second);
    summary += record(kSummaryOffset, c);
  }
  // Footer: the summary CRC covers the summary, the summary offsets and the footer up to itself.
  std::string footer;
  u8(footer, kFooter);
  u64(footer, 8 + 8 + 4);
  u64(footer, summary_start);
  u64(footer, summary_offset_start);
  u32(footer, crc_of(footer, crc_of(summary)));
  emit(summary);
  emit(footer);
  emit(std::string(reinterpret_cast<const char*>(kMagic), sizeof kMagic));
  out_.flush();
  if (!out_) throw std::runtime_error("mcap: the output stream failed");
}

}  // namespace swiftlet::mcap
