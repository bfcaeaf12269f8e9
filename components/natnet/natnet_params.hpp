#pragma once
// Parameters of the NatNet path: the ingest's (NatNetParams: where Motive streams and which
// rigid body to take) and the mock Motive server's (NatNetServerParams, components/mocap/).
// docs/natnet.md says how they map onto Motive's streaming settings.

#include <cstdint>
#include <string>

namespace swiftlet::natnet {

/// Motive's default multicast group and ports.
inline constexpr const char* kDefaultMulticastGroup = "239.255.42.99";
inline constexpr std::uint32_t kDefaultCommandPort = 1510;
inline constexpr std::uint32_t kDefaultDataPort = 1511;

/// True for a dotted-quad IPv4 address ("192.168.1.10"); the four bytes go to out when given.
bool parse_ipv4(const std::string& text, std::uint8_t out[4] = nullptr);
/// True for an IPv4 address in 224.0.0.0/4.
bool is_multicast_ipv4(const std::string& text);

struct NatNetParams {
  std::string connection = "multicast";            // "multicast" (Motive's default) or "unicast"
  std::string server_address = "127.0.0.1";        // Motive's host: the command port's address
  std::string multicast_group = kDefaultMulticastGroup;  // group the frames come to (multicast)
  std::string local_address = "0.0.0.0";           // interface to receive on (0.0.0.0: any)
  std::uint32_t command_port = kDefaultCommandPort;  // -, Motive's command port (connect, keep-alive)
  std::uint32_t data_port = kDefaultDataPort;        // -, the port frames come to
  std::uint32_t rigid_body_id = 1;                 // -, Motive's Streaming ID of the vehicle
  std::string version = "from-server";             // NatNet version of the frames, or "from-server"
  double connect_retry_s = 1.0;                    // s, connect resent until the server answers
  double keep_alive_s = 1.0;                       // s, unicast keep-alive period
  // "own": the server's tick clock is its own (Motive's); "system": its ticks count this host's
  // system clock (swiftlet's mock server on this machine, or a server synchronised to it), so
  // the sample time is the mid-exposure tick itself and the network hop can be measured.
  std::string server_clock = "own";

  template <class V>
  void visit(V& v) {
    v.choice("connection", connection, {"multicast", "unicast"},
             "how Motive streams frames: to a multicast group, or unicast to this host");
    v.text("server_address", server_address, "IPv4 address of the Motive host (its command port)");
    v.text("multicast_group", multicast_group, "IPv4 multicast group of the frames (connection: multicast)");
    v.text("local_address", local_address, "IPv4 address of the interface to receive on; 0.0.0.0: any");
    v.number("command_port", command_port, std::uint32_t{1}, std::uint32_t{65535}, "-, Motive's command port");
    v.number("data_port", data_port, std::uint32_t{1}, std::uint32_t{65535}, "-, UDP port the frames come to");
    v.number("rigid_body_id", rigid_body_id, std::uint32_t{0}, std::uint32_t{1} << 30,
             "-, Streaming ID of the vehicle's rigid body in Motive");
    v.choice("version", version, {"from-server", "3.0", "3.1", "4.0", "4.1"},
             "NatNet version of the frames; from-server: ask the server (connect handshake)");
    v.number("connect_retry_s", connect_retry_s, 0.05, 60.0, "s, period of connect requests until the server answers");
    v.number("keep_alive_s", keep_alive_s, 0.05, 60.0, "s, period of keep-alive messages in unicast");
    v.choice("server_clock", server_clock, {"own", "system"},
             "the server's tick clock: own (Motive's), or system (this host's system clock, e.g. the mock server)");
  }

  /// Cross-field checks (addresses): "" when valid.
  std::string validate() const;
};

/// The mock Motive server: where it sends frames and which version it speaks.
struct NatNetServerParams {
  std::string destination = "127.0.0.1";   // IPv4 address frames go to (unicast host or group)
  std::uint32_t data_port = kDefaultDataPort;        // -, port frames go to
  std::uint32_t command_port = kDefaultCommandPort;  // -, port the server answers connects on
  std::string local_address = "0.0.0.0";   // IPv4 address the command port binds to
  std::string version = "4.1";             // NatNet version of the frames and the server info
  std::uint32_t multicast_ttl = 1;         // -, hops of multicast frames

  bool operator==(const NatNetServerParams&) const = default;

  template <class V>
  void visit(V& v) {
    v.text("destination", destination, "IPv4 address the frames are sent to (a host, or a multicast group)");
    v.number("data_port", data_port, std::uint32_t{1}, std::uint32_t{65535}, "-, UDP port the frames are sent to");
    v.number("command_port", command_port, std::uint32_t{1}, std::uint32_t{65535},
             "-, UDP port that answers connect requests");
    v.text("local_address", local_address, "IPv4 address the command port binds to; 0.0.0.0: any");
    v.choice("version", version, {"3.0", "3.1", "4.0", "4.1"}, "NatNet version the server speaks");
    v.number("multicast_ttl", multicast_ttl, std::uint32_t{0}, std::uint32_t{255}, "-, hops of multicast frames");
  }

  std::string validate() const;
};

}  // namespace swiftlet::natnet
