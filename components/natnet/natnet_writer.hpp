#pragma once
// NatNet packets written the way Motive writes them (NatNet 3.0, 3.1, 4.0, 4.1), for the mock
// Motive server (components/mocap/) and for round-trip tests of the parser (natnet_packet.hpp).

#include "components/natnet/natnet_packet.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace swiftlet::natnet {

/// Little-endian appends to a byte buffer, with room for a u32 filled in later (a byte count).
class Writer {
 public:
  explicit Writer(std::vector<std::uint8_t>& out) : out_(out) {}

  void u8(std::uint8_t v) { out_.push_back(v); }
  void u16(std::uint16_t v);
  void i16(std::int16_t v) { u16(static_cast<std::uint16_t>(v)); }
  void u32(std::uint32_t v);
  void i32(std::int32_t v) { u32(static_cast<std::uint32_t>(v)); }
  void u64(std::uint64_t v);
  void f32(float v);
  void f64(double v);
  void bytes(const std::uint8_t* data, std::size_t n) { out_.insert(out_.end(), data, data + n); }
  /// The string and its NUL.
  void cstring(const std::string& s);
  /// The string in a fixed field of n bytes, NUL-padded (cut to n - 1 characters).
  void fixed_string(const std::string& s, std::size_t n);

  /// Appends a u32 placeholder; returns where it is.
  std::size_t placeholder_u32();
  /// Writes v at a placeholder.
  void patch_u32(std::size_t at, std::uint32_t v);
  std::size_t size() const { return out_.size(); }

 private:
  std::vector<std::uint8_t>& out_;
};

/// A NAT_FRAMEOFDATA datagram of frame in NatNet version v; empty when v is not supported or
/// the frame does not fit the u16 byte count (kMaxPayloadBytes). Assets are written in 4.1
/// only, the precision timestamp likewise; every other field in every version.
std::vector<std::uint8_t> write_frame(const Frame& frame, const Version& v);

/// NAT_CONNECT with the client's sender record.
std::vector<std::uint8_t> write_connect(const ConnectRequest& request);
/// NAT_SERVERINFO with the server's sender record, clock and streaming addresses.
std::vector<std::uint8_t> write_server_info(const ServerInfo& info);
/// NAT_KEEPALIVE, no payload.
std::vector<std::uint8_t> write_keep_alive();

}  // namespace swiftlet::natnet
