#pragma once
// The UDP sockets of the NatNet path (POSIX, IPv4, non-blocking): the ingest's data and command
// sockets and the mock server's. Kept apart from the parser, which never touches a socket.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace swiftlet::natnet {

struct Endpoint {
  std::uint32_t address = 0;  // IPv4, host byte order
  std::uint16_t port = 0;
};
/// "a.b.c.d:port"
std::string to_string(const Endpoint& e);
/// The endpoint of a dotted-quad address and a port; nullopt when address is not IPv4.
std::optional<Endpoint> endpoint(const std::string& address, std::uint32_t port);

/// A non-blocking IPv4 UDP socket. Errors at opening throw std::runtime_error naming the call.
class UdpSocket {
 public:
  /// Bound to local (port 0: any free port); reuse lets several receivers share a multicast port.
  UdpSocket(const Endpoint& local, bool reuse);
  ~UdpSocket();
  UdpSocket(const UdpSocket&) = delete;
  UdpSocket& operator=(const UdpSocket&) = delete;

  /// Joins a multicast group on the interface of address iface (0: the default one).
  void join_multicast(std::uint32_t group, std::uint32_t iface);
  /// Outgoing multicast: hop limit and the interface to send on (0: the default one).
  void set_multicast_send(std::uint32_t ttl, std::uint32_t iface);
  /// The receive buffer (bytes); the kernel may cap it.
  void set_receive_buffer(int bytes);

  /// Sends one datagram; false when the kernel refused it (errno is not kept: a lost datagram is
  /// what UDP promises anyway).
  bool send_to(const Endpoint& to, const std::vector<std::uint8_t>& bytes);
  /// One waiting datagram into buf (resized to it); false when none waits.
  bool receive(std::vector<std::uint8_t>& buf, Endpoint& from);

  /// Datagrams the kernel dropped on this socket because its buffer was full (SO_RXQ_OVFL):
  /// what a flood costs. The kernel reports the count with the next datagram it queues after
  /// the drops, so it shows once one more datagram has been received.
  std::uint32_t kernel_drops() const { return kernel_drops_; }

  Endpoint local() const;
  int fd() const { return fd_; }

 private:
  int fd_ = -1;
  std::uint32_t kernel_drops_ = 0;
};

}  // namespace swiftlet::natnet
