#pragma once
// The UDP ports a DDS domain uses and whether they collide with the kernel's ephemeral range.
// Arithmetic and /proc only: no DDS, no sockets.

#include <optional>
#include <string>

namespace swiftlet {

/// A closed range of UDP ports.
struct PortRange {
  int first = 0;
  int last = 0;
};

/// The UDP ports the RTPS port mapping gives a domain: discovery multicast 7400 + 250 d, then
/// unicast ports for every participant id a swiftlet process may take (kMaxParticipantId).
PortRange domain_ports(int domain);

/// The kernel's ephemeral port range (/proc/sys/net/ipv4/ip_local_port_range), if readable.
std::optional<PortRange> ephemeral_ports();

/// The highest domain whose ports all lie below `ephemeral` (-1 when none does).
int highest_clear_domain(const PortRange& ephemeral);

/// Empty when the domain's ports are clear of the ephemeral range; else a warning naming both
/// ranges and the domains that are clear. Any process's outgoing socket may be bound to an
/// ephemeral port, and one on the domain's discovery port stops every participant's discovery.
std::string domain_port_warning(int domain);

}  // namespace swiftlet
