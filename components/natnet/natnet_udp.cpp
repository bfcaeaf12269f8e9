#include "components/natnet/natnet_udp.hpp"

#include "components/natnet/natnet_params.hpp"

#include <arpa/inet.h>
#include <fcntl.h>
#include <netinet/in.h>
#include <sys/uio.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace swiftlet::natnet {

namespace {

sockaddr_in to_sockaddr(const Endpoint& e) {
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_addr.s_addr = htonl(e.address);
  a.sin_port = htons(e.port);
  return a;
}

[[noreturn]] void fail(const std::string& what) {
  throw std::runtime_error("natnet socket: " + what + ": " + std::strerror(errno));
}

}  // namespace

std::string to_string(const Endpoint& e) {
  return std::to_string((e.address >> 24) & 0xff) + "." + std::to_string((e.address >> 16) & 0xff) + "." +
         std::to_string((e.address >> 8) & 0xff) + "." + std::to_string(e.address & 0xff) + ":" +
         std::to_string(e.port);
}

std::optional<Endpoint> endpoint(const std::string& address, std::uint32_t port) {
  std::uint8_t b[4];
  if (!parse_ipv4(address, b) || port > 65535) return std::nullopt;
  return Endpoint{(std::uint32_t(b[0]) << 24) | (std::uint32_t(b[1]) << 16) | (std::uint32_t(b[2]) << 8) | b[3],
                  static_cast<std::uint16_t>(port)};
}

UdpSocket::UdpSocket(const Endpoint& local, bool reuse) {
  fd_ = ::socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK | SOCK_CLOEXEC, 0);
  if (fd_ < 0) fail("socket");
  if (reuse) {
    const int one = 1;
    if (::setsockopt(fd_, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one) != 0) {
      ::close(fd_);
      fail("SO_REUSEADDR");
    }
  }
  // The kernel's count of datagrams lost to a full buffer comes with each receive; without
  // it (an old kernel) a flood is still survived, only not counted.
  const int on = 1;
  (void)::setsockopt(fd_, SOL_SOCKET, SO_RXQ_OVFL, &on, sizeof on);
  const sockaddr_in a = to_sockaddr(local);
  if (::bind(fd_, reinterpret_cast<const sockaddr*>(&a), sizeof a) != 0) {
    const std::string where = "bind " + to_string(local);
    const int err = errno;
    ::close(fd_);
    errno = err;
    fail(where);
  }
}

UdpSocket::~UdpSocket() {
  if (fd_ >= 0) ::close(fd_);
}

void UdpSocket::join_multicast(std::uint32_t group, std::uint32_t iface) {
  ip_mreq m{};
  m.imr_multiaddr.s_addr = htonl(group);
  m.imr_interface.s_addr = htonl(iface);
  if (::setsockopt(fd_, IPPROTO_IP, IP_ADD_MEMBERSHIP, &m, sizeof m) != 0) fail("IP_ADD_MEMBERSHIP");
}

void UdpSocket::set_multicast_send(std::uint32_t ttl, std::uint32_t iface) {
  const unsigned char hops = static_cast<unsigned char>(ttl);
  if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_TTL, &hops, sizeof hops) != 0) fail("IP_MULTICAST_TTL");
  in_addr a{};
  a.s_addr = htonl(iface);
  if (::setsockopt(fd_, IPPROTO_IP, IP_MULTICAST_IF, &a, sizeof a) != 0) fail("IP_MULTICAST_IF");
}

void UdpSocket::set_receive_buffer(int bytes) {
  if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &bytes, sizeof bytes) != 0) fail("SO_RCVBUF");
}

bool UdpSocket::send_to(const Endpoint& to, const std::vector<std::uint8_t>& bytes) {
  const sockaddr_in a = to_sockaddr(to);
  const ssize_t n = ::sendto(fd_, bytes.data(), bytes.size(), MSG_DONTWAIT, reinterpret_cast<const sockaddr*>(&a),
                             sizeof a);
  return n == static_cast<ssize_t>(bytes.size());
}

bool UdpSocket::receive(std::vector<std::uint8_t>& buf, Endpoint& from) {
  // The largest UDP payload: a datagram is never cut short by the buffer.
  buf.resize(65536);
  sockaddr_in a{};
  iovec iov{buf.data(), buf.size()};
  alignas(cmsghdr) char control[CMSG_SPACE(sizeof(std::uint32_t))];
  msghdr m{};
  m.msg_name = &a;
  m.msg_namelen = sizeof a;
  m.msg_iov = &iov;
  m.msg_iovlen = 1;
  m.msg_control = control;
  m.msg_controllen = sizeof control;
  const ssize_t n = ::recvmsg(fd_, &m, MSG_DONTWAIT);
  if (n < 0) {
    buf.clear();
    return false;
  }
  for (cmsghdr* c = CMSG_FIRSTHDR(&m); c != nullptr; c = CMSG_NXTHDR(&m, c)) {
    if (c->cmsg_level == SOL_SOCKET && c->cmsg_type == SO_RXQ_OVFL) std::memcpy(&kernel_drops_, CMSG_DATA(c), sizeof kernel_drops_);
  }
  buf.resize(static_cast<std::size_t>(n));
  from = Endpoint{ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
  return true;
}

Endpoint UdpSocket::local() const {
  sockaddr_in a{};
  socklen_t len = sizeof a;
  ::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len);
  return Endpoint{ntohl(a.sin_addr.s_addr), ntohs(a.sin_port)};
}

}  // namespace swiftlet::natnet
