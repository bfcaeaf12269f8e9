#include "tools/mcap/mcap_reader.hpp"

#include "tools/mcap/mcap_writer.hpp"

#include <cstring>
#include <fstream>
#include <iterator>

namespace swiftlet::mcap {

namespace {

constexpr char kMagic[8] = {'\x89', 'M', 'C', 'A', 'P', '0', '\r', '\n'};

// Little-endian fields of one record's content; every read is bounds-checked.
class Cursor {
 public:
  Cursor(const std::string& data, std::size_t begin, std::size_t end, std::string what)
      : d_(data), at_(begin), end_(end), what_(std::move(what)) {}
  std::uint64_t uint(int bytes) {
    need(static_cast<std::size_t>(bytes));
    std::uint64_t x = 0;
    for (int i = bytes - 1; i >= 0; --i) x = (x << 8) | static_cast<unsigned char>(d_[at_ + static_cast<std::size_t>(i)]);
    at_ += static_cast<std::size_t>(bytes);
    return x;
  }
  std::string bytes(std::size_t n) {
    need(n);
    std::string s = d_.substr(at_, n);
    at_ += n;
    return s;
  }
  std::string str() { return bytes(static_cast<std::size_t>(uint(4))); }
  std::map<std::string, std::string> string_map() {
    const std::size_t n = static_cast<std::size_t>(uint(4));
    need(n);
    Cursor m(d_, at_, at_ + n, what_);
    at_ += n;
    std::map<std::string, std::string> out;
    while (!m.done()) {
      std::string k = m.str();
      out[k] = m.str();
    }
    return out;
  }
  std::string rest() { return bytes(end_ - at_); }
  bool done() const { return at_ >= end_; }
  std::size_t at() const { return at_; }

 private:
  void need(std::size_t n) const {
    if (n > end_ - at_) throw ReadError(what_ + ": a record ends early (offset " + std::to_string(at_) + ")");
  }
  const std::string& d_;
  std::size_t at_, end_;
  std::string what_;
};

std::uint32_t crc_of(const std::string& s, std::size_t from, std::size_t n) {
  return crc32({reinterpret_cast<const unsigned char*>(s.data()) + from, n});
}

Schema read_schema(Cursor& r) {
  Schema s;
  s.id = static_cast<std::uint16_t>(r.uint(2));
  s.name = r.str();
  s.encoding = r.str();
  s.data = r.str();
  return s;
}

Channel read_channel(Cursor& r) {
  Channel ch;
  ch.id = static_cast<std::uint16_t>(r.uint(2));
  ch.schema_id = static_cast<std::uint16_t>(r.uint(2));
  ch.topic = r.str();
  ch.message_encoding = r.str();
  ch.metadata = r.string_map();
  return ch;
}

Message read_message(Cursor& r) {
  Message m;
  m.channel_id = static_cast<std::uint16_t>(r.uint(2));
  m.sequence = static_cast<std::uint32_t>(r.uint(4));
  m.log_time = r.uint(8);
  m.publish_time = r.uint(8);
  m.data = r.rest();
  return m;
}

// The attachment whose record's content starts at start of d, its CRC checked.
Attachment read_attachment(Cursor& r, const std::string& d, std::size_t start, const std::string& what) {
  Attachment a;
  a.log_time = r.uint(8);
  a.create_time = r.uint(8);
  a.name = r.str();
  a.media_type = r.str();
  a.data = r.bytes(static_cast<std::size_t>(r.uint(8)));
  const std::size_t crc_at = r.at();
  const auto crc = static_cast<std::uint32_t>(r.uint(4));
  if (crc != 0 && crc_of(d, start, crc_at - start) != crc) throw ReadError(what + ": attachment " + a.name + " fails its CRC");
  return a;
}

bool read_records(const std::string& d, std::size_t begin, std::size_t end, const ReadHandlers& h, const std::string& what,
                  bool in_chunk);

// The records of the chunk whose record's content starts at start of d, after its sizes and
// CRC are checked.
void read_chunk(Cursor& r, const std::string& d, std::size_t start, const ReadHandlers& h, const std::string& what) {
  r.uint(8);
  r.uint(8);
  const auto uncompressed_size = r.uint(8);
  const auto crc = static_cast<std::uint32_t>(r.uint(4));
  const std::string compression = r.str();
  const auto n = static_cast<std::size_t>(r.uint(8));
  const std::size_t records = r.at();
  r.bytes(n);
  if (!compression.empty()) {
    throw ReadError(what + ": the chunk at offset " + std::to_string(start - 9) + " is compressed with " + compression +
                    ", which this reader does not decompress (write the file with uncompressed chunks, e.g. `mcap "
                    "convert --compression none`)");
  }
  if (uncompressed_size != n) throw ReadError(what + ": a chunk's sizes disagree");
  if (crc != 0 && crc_of(d, records, n) != crc) throw ReadError(what + ": the chunk at offset " + std::to_string(start - 9) + " fails its CRC");
  read_records(d, records, records + n, h, what, true);
}

// Reads the records in [begin, end) of d; returns false at Data End or Footer.
bool read_records(const std::string& d, std::size_t begin, std::size_t end, const ReadHandlers& h, const std::string& what,
                  bool in_chunk) {
  Cursor c(d, begin, end, what);
  while (!c.done()) {
    const auto op = static_cast<std::uint8_t>(c.uint(1));
    const auto len = c.uint(8);
    const std::size_t start = c.at();
    if (len > end - start) throw ReadError(what + ": the record of opcode " + std::to_string(op) + " at offset " + std::to_string(start - 9) + " runs past the end");
    Cursor r(d, start, start + static_cast<std::size_t>(len), what);
    c.bytes(static_cast<std::size_t>(len));
    switch (op) {
      case 0x03: {
        const Schema s = read_schema(r);
        if (h.schema) h.schema(s);
        break;
      }
      case 0x04: {
        const Channel ch = read_channel(r);
        if (h.channel) h.channel(ch);
        break;
      }
      case 0x05: {
        const Message m = read_message(r);
        if (h.message) h.message(m);
        break;
      }
      case 0x06:
        if (in_chunk) throw ReadError(what + ": a chunk inside a chunk");
        read_chunk(r, d, start, h, what);
        break;
      case 0x09: {
        if (in_chunk) throw ReadError(what + ": an attachment inside a chunk");
        const Attachment a = read_attachment(r, d, start, what);
        if (h.attachment) h.attachment(a);
        break;
      }
      case 0x0C: {
        const std::string name = r.str();
        const auto m = r.string_map();
        if (h.metadata) h.metadata(name, m);
        break;
      }
      case 0x0F:
      case 0x02:
        if (in_chunk) throw ReadError(what + ": a Data End or Footer inside a chunk");
        return false;
      default:
        break;  // Header, Message Index and records of later versions: nothing to import
    }
  }
  return true;
}

}  // namespace

void read_mcap(const std::string& path, const ReadHandlers& handlers) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ReadError(path + ": cannot open");
  const std::string d(std::istreambuf_iterator<char>(in), {});
  if (d.size() < 8 || std::memcmp(d.data(), kMagic, 8) != 0) throw ReadError(path + ": not an MCAP file (no MCAP magic at the start)");
  if (d.size() < 16 || std::memcmp(d.data() + d.size() - 8, kMagic, 8) != 0) {
    throw ReadError(path + ": the file is cut short (no MCAP magic at the end)");
  }
  if (read_records(d, 8, d.size() - 8, handlers, path, false)) throw ReadError(path + ": no Data End or Footer record");
}

}  // namespace swiftlet::mcap
