#include "tools/topic/qos_profile.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastrtps/attributes/PublisherAttributes.h>
#include <fastrtps/attributes/SubscriberAttributes.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <stdexcept>

namespace swiftlet::tools {

namespace dds = eprosima::fastdds::dds;
namespace xml = eprosima::fastrtps::xmlparser;

QosSignature signature_of(const dds::ReliabilityQosPolicy& reliability, const dds::DurabilityQosPolicy& durability,
                          const dds::OwnershipQosPolicy& ownership, const dds::DeadlineQosPolicy& deadline) {
  QosSignature q;
  q.reliable = reliability.kind == dds::RELIABLE_RELIABILITY_QOS;
  q.transient_local = durability.kind != dds::VOLATILE_DURABILITY_QOS;
  q.exclusive = ownership.kind == dds::EXCLUSIVE_OWNERSHIP_QOS;
  if (deadline.period != eprosima::fastrtps::c_TimeInfinite) q.deadline_s = deadline.period.to_ns() * 1e-9;
  return q;
}

const std::vector<std::string>& swiftlet_profile_names() {
  static const std::vector<std::string> names{"sensor",           "estimate",        "command",
                                              "state",            "health",          "lockstep",
                                              "sensor_lockstep",  "estimate_lockstep", "command_lockstep",
                                              "health_lockstep"};
  return names;
}

std::vector<NamedProfile> load_named_profiles(const std::string& qos_file) {
  {
    // Profiles are process-wide; loading the same file twice makes Fast DDS log duplicates.
    static std::mutex mutex;
    static std::string loaded;
    std::lock_guard lock(mutex);
    if (loaded != qos_file) {
      if (!std::ifstream(qos_file).good()) throw std::runtime_error(qos_file + ": cannot open the QoS profiles file");
      if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(qos_file) != ReturnCode_t::RETCODE_OK) {
        throw std::runtime_error(qos_file + ": Fast DDS rejected the QoS profiles file");
      }
      loaded = qos_file;
    }
  }
  std::vector<NamedProfile> out;
  for (const auto& name : swiftlet_profile_names()) {
    eprosima::fastrtps::PublisherAttributes w;
    eprosima::fastrtps::SubscriberAttributes r;
    if (xml::XMLProfileManager::fillPublisherAttributes(name, w, false) != xml::XMLP_ret::XML_OK) continue;
    if (xml::XMLProfileManager::fillSubscriberAttributes(name, r, false) != xml::XMLP_ret::XML_OK) continue;
    out.push_back({name, signature_of(w.qos.m_reliability, w.qos.m_durability, w.qos.m_ownership, w.qos.m_deadline),
                   signature_of(r.qos.m_reliability, r.qos.m_durability, r.qos.m_ownership, r.qos.m_deadline)});
  }
  return out;
}

namespace {

bool same(const QosSignature& a, const QosSignature& b) {
  if (a.reliable != b.reliable || a.transient_local != b.transient_local || a.exclusive != b.exclusive) return false;
  if (a.deadline_s.has_value() != b.deadline_s.has_value()) return false;
  // Durations travel as seconds + fraction; allow for the rounding of the conversion.
  return !a.deadline_s || std::abs(*a.deadline_s - *b.deadline_s) < 1e-6;
}

}  // namespace

std::string describe_custom(const QosSignature& q) {
  std::string s = "custom(";
  s += q.reliable ? "reliable" : "best-effort";
  s += q.transient_local ? ", transient-local" : ", volatile";
  if (q.exclusive) s += ", exclusive";
  if (q.deadline_s) {
    char buf[48];
    std::snprintf(buf, sizeof buf, ", deadline %g ms", *q.deadline_s * 1e3);
    s += buf;
  }
  return s + ")";
}

std::string infer_profile(const QosSignature& q, bool writer, const std::vector<NamedProfile>& profiles,
                          const std::string& expected) {
  std::vector<std::string> matches;
  for (const auto& p : profiles) {
    if (same(q, writer ? p.writer : p.reader)) matches.push_back(p.name);
  }
  if (matches.empty()) return describe_custom(q);
  // On a topic whose profile is known, another profile that happens to look the same says less
  // than the QoS itself (a tool's reader on a command topic is no "estimate" reader).
  if (!expected.empty()) {
    for (const auto& candidate : {expected, expected + "_lockstep"}) {
      for (const auto& m : matches) {
        if (m == candidate) return m;
      }
    }
    return describe_custom(q);
  }
  if (matches.size() == 1) return matches.front();
  std::string joined;
  for (const auto& m : matches) joined += (joined.empty() ? "" : "|") + m;
  return joined;
}

}  // namespace swiftlet::tools
