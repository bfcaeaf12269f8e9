#include "tools/keys/security_documents.hpp"

#include "common/topics.hpp"

#include <sstream>

namespace swiftlet::keys {

namespace {

const char* kind(PipelineProtection p) { return p == PipelineProtection::Encrypt ? "ENCRYPT" : "SIGN"; }

void domains(std::ostringstream& x, const char* indent) {
  x << indent << "<domains><id_range><min>" << kMinDomain << "</min><max>" << kMaxDomain
    << "</max></id_range></domains>\n";
}

void topic_rule(std::ostringstream& x, const std::string& expression, const char* data_protection) {
  x << "        <topic_rule>\n"
    << "          <topic_expression>" << expression << "</topic_expression>\n"
    << "          <enable_discovery_protection>true</enable_discovery_protection>\n"
    << "          <enable_liveliness_protection>true</enable_liveliness_protection>\n"
    << "          <enable_read_access_control>true</enable_read_access_control>\n"
    << "          <enable_write_access_control>true</enable_write_access_control>\n"
    << "          <metadata_protection_kind>SIGN</metadata_protection_kind>\n"
    << "          <data_protection_kind>" << data_protection << "</data_protection_kind>\n"
    << "        </topic_rule>\n";
}

void topic_list(std::ostringstream& x, const char* element, const std::vector<std::string>& names) {
  if (names.empty()) return;
  x << "        <" << element << ">\n          <topics>\n";
  for (const auto& n : names) x << "            <topic>" << n << "</topic>\n";
  x << "          </topics>\n        </" << element << ">\n";
}

}  // namespace

std::string governance_xml(PipelineProtection pipeline) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_governance.xsd\">\n"
    << "  <domain_access_rules>\n    <domain_rule>\n";
  domains(x, "      ");
  x << "      <allow_unauthenticated_participants>false</allow_unauthenticated_participants>\n"
    << "      <enable_join_access_control>true</enable_join_access_control>\n"
    << "      <discovery_protection_kind>ENCRYPT</discovery_protection_kind>\n"
    << "      <liveliness_protection_kind>ENCRYPT</liveliness_protection_kind>\n"
    << "      <rtps_protection_kind>NONE</rtps_protection_kind>\n"
    << "      <topic_access_rules>\n";
  // The first rule whose expression matches a topic applies: the 512 Hz pipeline topics first.
  for (const char* t : {topics::kTruth.name, topics::kImu.name, topics::kState.name, topics::kAttitudeSetpoint.name,
                        topics::kGuidanceStatus.name, topics::kMotorCommand.name}) {
    topic_rule(x, t, kind(pipeline));
  }
  topic_rule(x, "*", "ENCRYPT");
  x << "      </topic_access_rules>\n    </domain_rule>\n  </domain_access_rules>\n</dds>\n";
  return x.str();
}

std::string permissions_xml(const std::string& enclave, const TopicAccess& access, const Validity& validity) {
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<dds xmlns:xsi=\"http://www.w3.org/2001/XMLSchema-instance\" "
       "xsi:noNamespaceSchemaLocation=\"http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd\">\n"
    << "  <permissions>\n    <grant name=\"" << enclave << "\">\n"
    << "      <subject_name>CN=" << enclave << "</subject_name>\n"
    << "      <validity>\n        <not_before>" << validity.not_before << "</not_before>\n"
    << "        <not_after>" << validity.not_after << "</not_after>\n      </validity>\n"
    << "      <allow_rule>\n";
  domains(x, "        ");
  topic_list(x, "publish", access.publish);
  topic_list(x, "subscribe", access.subscribe);
  x << "      </allow_rule>\n      <default>DENY</default>\n    </grant>\n  </permissions>\n</dds>\n";
  return x.str();
}

}  // namespace swiftlet::keys
