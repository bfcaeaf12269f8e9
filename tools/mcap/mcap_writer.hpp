#pragma once
// A writer of MCAP files (the open container format of foxglove/mcap, major version 0), written
// from its specification: magic, Header, a data section of chunks, each followed by its Message
// Index records, Attachments and Metadata between chunks, Data End, a summary section (Schemas,
// Channels, Chunk Indexes, Attachment Indexes, Metadata Indexes, Statistics; grouped by opcode),
// Summary Offsets, Footer, magic. Every CRC the format has is filled in: each chunk's records, each
// attachment, the data section and the summary.
// No DDS participant: it reads and writes files only.
//
// Chunks are not compressed (the chunk's compression field is empty): the readers then seek and
// read straight from the file, with no decompression step. Messages should be added in
// non-decreasing log_time so that each channel's message index is in time order and chunks do
// not overlap in time; the writer does not reorder them.
//
// Output is a function of the calls only (no clock, no addresses), so the same calls give the
// same bytes.

#include <cstdint>
#include <map>
#include <ostream>
#include <span>
#include <string>
#include <vector>

namespace swiftlet::mcap {

/// CRC-32 (IEEE 802.3, reflected, as zlib computes it) of data, continuing from crc.
std::uint32_t crc32(std::span<const unsigned char> data, std::uint32_t crc = 0);

class Writer {
 public:
  struct Options {
    std::string profile;              // Header.profile: "" (no well-known profile)
    std::string library;              // Header.library: the writer's name and version
    std::uint64_t chunk_size = 1u << 20;  // bytes of records after which a chunk is closed
  };

  /// Writes the magic and the Header. The stream must be binary and stay open until finish().
  Writer(std::ostream& out, Options options);
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  /// A Schema record; ids count from 1 in the order of the calls.
  std::uint16_t add_schema(const std::string& name, const std::string& encoding, const std::string& data);
  /// A Channel record; ids count from 1 in the order of the calls.
  std::uint16_t add_channel(std::uint16_t schema_id, const std::string& topic, const std::string& message_encoding,
                            const std::map<std::string, std::string>& metadata);
  /// A Message record in the current chunk.
  void add_message(std::uint16_t channel_id, std::uint32_t sequence, std::uint64_t log_time, std::uint64_t publish_time,
                   std::span<const unsigned char> data);
  /// An Attachment record (outside chunks: the open chunk is closed first).
  void add_attachment(std::uint64_t log_time, std::uint64_t create_time, const std::string& name,
                      const std::string& media_type, std::span<const unsigned char> data);
  /// A Metadata record (outside chunks, likewise).
  void add_metadata(const std::string& name, const std::map<std::string, std::string>& metadata);
  /// Closes the last chunk and writes Data End, the summary, the summary offsets, the Footer and
  /// the closing magic. Throws std::runtime_error when the stream failed at any point.
  void finish();

  std::uint64_t message_count() const { return message_count_; }
  std::uint64_t bytes_written() const { return offset_; }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start_time, end_time, offset, length, uncompressed_size;
    std::map<std::uint16_t, std::uint64_t> index_offsets;
    std::uint64_t index_length;
  };
  struct AttachmentIndexEntry {
    std::uint64_t offset, length, log_time, create_time, data_size;
    std::string name, media_type;
  };
  struct MetadataIndexEntry {
    std::uint64_t offset, length;
    std::string name;
  };

  void emit(const std::string& bytes);  // to the stream, counted into the data section CRC
  void close_chunk();
  // The summary's records of each kind, serialized.
  std::vector<std::string> chunk_index_records() const;
  std::vector<std::string> attachment_index_records() const;
  std::vector<std::string> metadata_index_records() const;
  std::string statistics_record() const;

  std::ostream& out_;
  Options options_;
  std::uint64_t offset_ = 0;            // bytes written so far
  std::uint32_t data_crc_ = 0;          // CRC of every byte written before Data End
  bool finished_ = false;

  std::vector<std::string> schema_records_;   // serialized, for the summary
  std::vector<std::string> channel_records_;
  std::vector<ChunkIndexEntry> chunk_index_;
  std::vector<AttachmentIndexEntry> attachment_index_;
  std::vector<MetadataIndexEntry> metadata_index_;

  // The open chunk.
  std::string chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  bool chunk_has_messages_ = false;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_messages_;  // log_time, offset

  // Statistics.
  std::uint64_t message_count_ = 0;
  std::uint64_t first_time_ = 0, last_time_ = 0;
  std::map<std::uint16_t, std::uint64_t> channel_counts_;
};

}  // namespace swiftlet::mcap
