#pragma once
// `swiftlet topic list`: every topic on a domain from Fast DDS builtin discovery.
// It only listens to discovery: no reader or writer of any swiftlet topic.

#include "common/dds_security.hpp"
#include "tools/topic/qos_profile.hpp"

#include <string>
#include <vector>

namespace swiftlet::tools {

/// One endpoint as discovery announced it.
struct DiscoveredEndpoint {
  std::string topic;
  std::string type;         // as announced ("swiftlet::msg::GroundTruth")
  std::string participant;  // participant name: the component instance name
  bool writer = false;
  QosSignature qos;
};

/// One line of the table.
struct TopicRow {
  std::string topic;
  std::string type;  // short name ("GroundTruth"); types joined by "|" if writers disagree
  std::string qos;   // inferred profile(s) of the writers, readers' added where they differ
  std::vector<std::string> publishers;
  std::vector<std::string> subscribers;
};

/// Groups endpoints by topic (sorted by name) and names their profiles.
std::vector<TopicRow> summarize_topics(const std::vector<DiscoveredEndpoint>& endpoints,
                                       const std::vector<NamedProfile>& profiles);

/// The rows as an aligned table with a header line.
std::string format_topic_table(const std::vector<TopicRow>& rows);

/// Listens on domain for wait_s seconds and returns every user endpoint it discovered, except
/// the tool's own; with credentials, as their enclave (a secured domain shows nothing to an
/// unsecured participant).
std::vector<DiscoveredEndpoint> discover_endpoints(int domain, const std::string& qos_file, double wait_s,
                                                   std::vector<NamedProfile>* profiles,
                                                   const Credentials& credentials = {});

}  // namespace swiftlet::tools
