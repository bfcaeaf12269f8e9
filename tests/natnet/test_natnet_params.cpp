// The NatNet parameters: defaults are Motive's, and each bad value names its key, the value and
// what is allowed.
#include "common/params.hpp"
#include "components/natnet/natnet_params.hpp"

#include <gtest/gtest.h>

namespace swiftlet::natnet {
namespace {

std::string error_of(NatNetParams p, const std::string& assignment) {
  try {
    params::apply_assignment(p, assignment);
  } catch (const params::ParamError& e) {
    return e.what();
  }
  return {};
}

TEST(NatNetParams, DefaultsAreMotivesAndValid) {
  const NatNetParams p;
  EXPECT_EQ(p.multicast_group, "239.255.42.99");
  EXPECT_EQ(p.data_port, 1511u);
  EXPECT_EQ(p.command_port, 1510u);
  EXPECT_EQ(p.connection, "multicast");
  EXPECT_EQ(p.version, "from-server");
  EXPECT_EQ(params::check(p), "");
  EXPECT_EQ(params::check(NatNetServerParams{}), "");
}

TEST(NatNetParams, BadValuesNameKeyValueAndAllowed) {
  const std::string port = error_of({}, "data_port=70000");
  EXPECT_NE(port.find("key 'data_port'"), std::string::npos) << port;
  EXPECT_NE(port.find("70000"), std::string::npos) << port;
  EXPECT_NE(port.find("[1, 65535]"), std::string::npos) << port;
  const std::string version = error_of({}, "version=2.9");
  EXPECT_NE(version.find("allowed: from-server, 3.0, 3.1, 4.0, 4.1"), std::string::npos) << version;
  const std::string address = error_of({}, "server_address=motive.local");
  EXPECT_NE(address.find("key 'server_address'"), std::string::npos) << address;
  EXPECT_NE(address.find("'motive.local'"), std::string::npos) << address;
  EXPECT_NE(address.find("allowed: a.b.c.d"), std::string::npos) << address;
  const std::string group = error_of({}, "multicast_group=10.0.0.1");
  EXPECT_NE(group.find("not a multicast address"), std::string::npos) << group;
  EXPECT_EQ(error_of({}, "connection=unicast"), "");
  NatNetParams unicast;
  unicast.connection = "unicast";
  EXPECT_EQ(error_of(unicast, "multicast_group=10.0.0.1"), "");  // unused in unicast
  EXPECT_NE(error_of({}, "data_port=1510").find("command port"), std::string::npos);
  NatNetServerParams server;
  server.data_port = 1510;
  EXPECT_NE(params::check(server).find("key 'data_port': value 1510 is the command port too"), std::string::npos);
  server.data_port = 1511;
  server.destination = "239.255.42";
  EXPECT_NE(params::check(server).find("key 'destination'"), std::string::npos);
}

TEST(NatNetParams, Ipv4) {
  std::uint8_t b[4];
  EXPECT_TRUE(parse_ipv4("239.255.42.99", b));
  EXPECT_EQ(b[0], 239);
  EXPECT_EQ(b[3], 99);
  for (const char* bad : {"", "1.2.3", "1.2.3.4.5", "256.1.1.1", "1..2.3", "a.b.c.d", "1.2.3.4 ", "0001.2.3.4"}) {
    EXPECT_FALSE(parse_ipv4(bad)) << bad;
  }
  EXPECT_TRUE(is_multicast_ipv4("224.0.0.1"));
  EXPECT_FALSE(is_multicast_ipv4("240.0.0.1"));
}

}  // namespace
}  // namespace swiftlet::natnet
