// The domains whose RTPS ports are clear of the kernel's ephemeral port range.
#include "common/domain_ports.hpp"

#include <gtest/gtest.h>

namespace swiftlet {
namespace {

TEST(DomainPorts, FollowTheRtpsPortMapping) {
  EXPECT_EQ(domain_ports(0).first, 7400);
  EXPECT_EQ(domain_ports(104).first, 33400);  // the discovery port a CI run lost to another socket
  EXPECT_EQ(domain_ports(1).last - domain_ports(1).first, domain_ports(0).last - domain_ports(0).first);
  EXPECT_LT(domain_ports(0).last, domain_ports(1).first);
}

TEST(DomainPorts, HighestClearDomainUnderLinuxDefaults) {
  // Linux's default range; the same bound ROS 2 documents for domain ids.
  EXPECT_EQ(highest_clear_domain({32768, 60999}), 100);
  EXPECT_LT(domain_ports(100).last, 32768);
  EXPECT_GE(domain_ports(101).last, 32768);
  EXPECT_EQ(highest_clear_domain({7000, 60999}), -1);
  EXPECT_EQ(highest_clear_domain({65000, 65535}), 229);
  EXPECT_EQ(highest_clear_domain({65535, 65535}), 232);  // the highest domain id
}

TEST(DomainPorts, WarningNamesBothRangesAndTheClearDomains) {
  const auto eph = ephemeral_ports();
  if (!eph) GTEST_SKIP() << "no /proc/sys/net/ipv4/ip_local_port_range";
  const int clear = highest_clear_domain(*eph);
  if (clear >= 0) {
    EXPECT_EQ(domain_port_warning(clear), "");
  }
  if (clear >= 232) GTEST_SKIP() << "every domain is clear of " << eph->first << "-" << eph->last;
  const std::string w = domain_port_warning(clear + 1);
  EXPECT_NE(w.find("domain " + std::to_string(clear + 1) + " uses UDP ports"), std::string::npos) << w;
  EXPECT_NE(w.find(std::to_string(eph->first) + "-" + std::to_string(eph->last)), std::string::npos) << w;
  if (clear >= 0) {
    EXPECT_NE(w.find("domains 0-" + std::to_string(clear) + " are clear"), std::string::npos) << w;
  }
}

}  // namespace
}  // namespace swiftlet
