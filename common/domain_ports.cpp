#include "common/domain_ports.hpp"

#include "common/dds_node.hpp"

#include <fstream>

namespace swiftlet {

namespace {

// RTPS 2.2 section 9.6.1.1, with the default gains.
constexpr int kPortBase = 7400;
constexpr int kDomainGain = 250;
constexpr int kUserUnicastOffset = 11;  // d3: the highest of the four offsets
constexpr int kParticipantGain = 2;

}  // namespace

PortRange domain_ports(int domain) {
  const int first = kPortBase + kDomainGain * domain;
  return {first, first + kUserUnicastOffset + kParticipantGain * kMaxParticipantId};
}

std::optional<PortRange> ephemeral_ports() {
  std::ifstream f("/proc/sys/net/ipv4/ip_local_port_range");
  PortRange r;
  if (!(f >> r.first >> r.last) || r.first > r.last) return std::nullopt;
  return r;
}

int highest_clear_domain(const PortRange& ephemeral) {
  int d = -1;
  while (d < 232 && domain_ports(d + 1).last < ephemeral.first) ++d;
  return d;
}

std::string domain_port_warning(int domain) {
  const auto eph = ephemeral_ports();
  if (!eph) return {};
  const PortRange p = domain_ports(domain);
  if (p.last < eph->first || p.first > eph->last) return {};
  const int clear = highest_clear_domain(*eph);
  return "domain " + std::to_string(domain) + " uses UDP ports " + std::to_string(p.first) + "-" +
         std::to_string(p.last) + ", inside the ephemeral range " + std::to_string(eph->first) + "-" +
         std::to_string(eph->last) +
         " (/proc/sys/net/ipv4/ip_local_port_range): a socket any process opens may take its discovery port and "
         "stop discovery; " +
         (clear >= 0 ? "domains 0-" + std::to_string(clear) + " are clear of it" : "no domain is clear of it");
}

}  // namespace swiftlet
