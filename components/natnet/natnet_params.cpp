#include "components/natnet/natnet_params.hpp"

namespace swiftlet::natnet {

bool parse_ipv4(const std::string& text, std::uint8_t out[4]) {
  std::uint8_t bytes[4] = {0, 0, 0, 0};
  std::size_t i = 0;
  for (int part = 0; part < 4; ++part) {
    if (part > 0) {
      if (i >= text.size() || text[i] != '.') return false;
      ++i;
    }
    unsigned value = 0;
    std::size_t digits = 0;
    while (i < text.size() && text[i] >= '0' && text[i] <= '9' && digits < 4) {
      value = value * 10 + unsigned(text[i] - '0');
      ++i;
      ++digits;
    }
    if (digits == 0 || digits > 3 || value > 255) return false;
    bytes[part] = std::uint8_t(value);
  }
  if (i != text.size()) return false;
  if (out) {
    for (int k = 0; k < 4; ++k) out[k] = bytes[k];
  }
  return true;
}

bool is_multicast_ipv4(const std::string& text) {
  std::uint8_t b[4];
  return parse_ipv4(text, b) && b[0] >= 224 && b[0] <= 239;
}

namespace {
std::string address_error(const char* key, const std::string& value) {
  return std::string("key '") + key + "': value '" + value + "' is not an IPv4 address; allowed: a.b.c.d, each 0-255";
}
}  // namespace

std::string NatNetParams::validate() const {
  if (!parse_ipv4(server_address)) return address_error("server_address", server_address);
  if (!parse_ipv4(local_address)) return address_error("local_address", local_address);
  if (!parse_ipv4(multicast_group)) return address_error("multicast_group", multicast_group);
  if (connection == "multicast" && !is_multicast_ipv4(multicast_group)) {
    return "key 'multicast_group': value '" + multicast_group +
           "' is not a multicast address; allowed: 224.0.0.0 to 239.255.255.255";
  }
  if (command_port == data_port) {
    return "key 'data_port': value " + std::to_string(data_port) + " is the command port too; allowed: another port";
  }
  return {};
}

std::string NatNetServerParams::validate() const {
  if (!parse_ipv4(destination)) return address_error("destination", destination);
  if (!parse_ipv4(local_address)) return address_error("local_address", local_address);
  // On one host the frames would come back to the server's own command socket.
  if (command_port == data_port) {
    return "key 'data_port': value " + std::to_string(data_port) + " is the command port too; allowed: another port";
  }
  return {};
}

}  // namespace swiftlet::natnet
