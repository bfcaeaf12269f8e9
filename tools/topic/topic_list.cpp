#include "tools/topic/topic_list.hpp"

#include "tools/topic/monitor.hpp"
#include "tools/topic/topic_types.hpp"

#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/rtps/participant/ParticipantDiscoveryInfo.h>
#include <fastdds/rtps/reader/ReaderDiscoveryInfo.h>
#include <fastdds/rtps/writer/WriterDiscoveryInfo.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <map>
#include <mutex>
#include <set>
#include <thread>

namespace swiftlet::tools {

namespace dds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;

namespace {

std::string key_of(const rtps::GuidPrefix_t& p) { return std::string(reinterpret_cast<const char*>(p.value), 12); }
std::string key_of(const rtps::GUID_t& g) {
  return key_of(g.guidPrefix) + std::string(reinterpret_cast<const char*>(g.entityId.value), 4);
}

// Collects what discovery reports; callbacks come on Fast DDS threads, the table is read once
// the wait is over.
class Collector final : public dds::DomainParticipantListener {
 public:
  void on_participant_discovery(dds::DomainParticipant*, rtps::ParticipantDiscoveryInfo&& info) override {
    std::lock_guard lock(mutex_);
    const std::string prefix = key_of(info.info.m_guid.guidPrefix);
    if (info.status == rtps::ParticipantDiscoveryInfo::DISCOVERED_PARTICIPANT ||
        info.status == rtps::ParticipantDiscoveryInfo::CHANGED_QOS_PARTICIPANT) {
      names_[prefix] = info.info.m_participantName.to_string();
    } else {
      // A participant that left takes its endpoints with it.
      names_.erase(prefix);
      std::erase_if(endpoints_, [&](const auto& e) { return e.first.compare(0, 12, prefix) == 0; });
    }
  }

  void on_publisher_discovery(dds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    const auto& d = info.info;
    update(key_of(d.guid()), info.status == rtps::WriterDiscoveryInfo::REMOVED_WRITER, d.topicName().to_string(),
           d.typeName().to_string(), true,
           signature_of(d.m_qos.m_reliability, d.m_qos.m_durability, d.m_qos.m_ownership, d.m_qos.m_deadline));
  }

  void on_subscriber_discovery(dds::DomainParticipant*, rtps::ReaderDiscoveryInfo&& info) override {
    const auto& d = info.info;
    update(key_of(d.guid()), info.status == rtps::ReaderDiscoveryInfo::REMOVED_READER, d.topicName().to_string(),
           d.typeName().to_string(), false,
           signature_of(d.m_qos.m_reliability, d.m_qos.m_durability, d.m_qos.m_ownership, d.m_qos.m_deadline));
  }

  std::vector<DiscoveredEndpoint> endpoints() const {
    std::lock_guard lock(mutex_);
    std::vector<DiscoveredEndpoint> out;
    for (const auto& [guid, e] : endpoints_) {
      DiscoveredEndpoint copy = e;
      auto it = names_.find(guid.substr(0, 12));
      copy.participant = it != names_.end() && !it->second.empty() ? it->second : "?";
      out.push_back(std::move(copy));
    }
    return out;
  }

 private:
  void update(const std::string& guid, bool removed, std::string topic, std::string type, bool writer,
              QosSignature qos) {
    std::lock_guard lock(mutex_);
    if (removed) {
      endpoints_.erase(guid);
      return;
    }
    endpoints_[guid] = DiscoveredEndpoint{std::move(topic), std::move(type), "", writer, qos};
  }

  mutable std::mutex mutex_;
  std::map<std::string, std::string> names_;  // guid prefix -> participant name
  std::map<std::string, DiscoveredEndpoint> endpoints_;  // endpoint guid -> endpoint
};

std::string join(const std::vector<std::string>& v, const char* sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : sep) + x;
  return s;
}

}  // namespace

std::vector<TopicRow> summarize_topics(const std::vector<DiscoveredEndpoint>& endpoints,
                                       const std::vector<NamedProfile>& profiles) {
  std::map<std::string, std::vector<const DiscoveredEndpoint*>> by_topic;
  for (const auto& e : endpoints) by_topic[e.topic].push_back(&e);
  std::vector<TopicRow> rows;
  for (const auto& [topic, list] : by_topic) {
    const KnownTopic* known = find_topic(topic);
    const std::string writer_expected = known ? known->writer_profile : "";
    const std::string reader_expected = known ? known->profile : "";
    std::vector<std::string> types, writer_qos, reader_qos;
    std::set<std::string> pubs, subs;
    auto add_unique = [](std::vector<std::string>& v, const std::string& x) {
      if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
    };
    for (const auto* e : list) {
      add_unique(types, short_type_name(e->type));
      add_unique(e->writer ? writer_qos : reader_qos,
                 infer_profile(e->qos, e->writer, profiles, e->writer ? writer_expected : reader_expected));
      (e->writer ? pubs : subs).insert(e->participant);
    }
    TopicRow r;
    r.topic = topic;
    r.type = join(types, "|");
    r.qos = join(writer_qos.empty() ? reader_qos : writer_qos, ", ");
    // Readers with a profile of their own (a monitor, a misconfigured node) are worth seeing.
    if (!writer_qos.empty()) {
      std::vector<std::string> extra;
      for (const auto& q : reader_qos) {
        if (std::find(writer_qos.begin(), writer_qos.end(), q) == writer_qos.end()) extra.push_back(q);
      }
      if (!extra.empty()) r.qos += " (readers: " + join(extra, ", ") + ")";
    }
    r.publishers.assign(pubs.begin(), pubs.end());
    r.subscribers.assign(subs.begin(), subs.end());
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string format_topic_table(const std::vector<TopicRow>& rows) {
  std::vector<std::array<std::string, 5>> cells{{"TOPIC", "TYPE", "QOS", "PUBLISHERS", "SUBSCRIBERS"}};
  for (const auto& r : rows) {
    cells.push_back({r.topic, r.type, r.qos, r.publishers.empty() ? "-" : join(r.publishers, ","),
                     r.subscribers.empty() ? "-" : join(r.subscribers, ",")});
  }
  std::array<std::size_t, 5> width{};
  for (const auto& c : cells) {
    for (std::size_t i = 0; i < c.size(); ++i) width[i] = std::max(width[i], c[i].size());
  }
  std::string out;
  for (const auto& c : cells) {
    std::string line;
    for (std::size_t i = 0; i < c.size(); ++i) {
      line += c[i];
      if (i + 1 < c.size()) line += std::string(width[i] - c[i].size() + 2, ' ');
    }
    out += line + "\n";
  }
  return out;
}

std::vector<DiscoveredEndpoint> discover_endpoints(int domain, const std::string& qos_file, double wait_s,
                                                   std::vector<NamedProfile>* profiles, const Credentials& credentials) {
  Collector collector;
  std::vector<DiscoveredEndpoint> found;
  {
    MonitorParticipant participant(domain, qos_file, &collector, credentials);
    if (profiles) *profiles = participant.profiles();
    std::this_thread::sleep_for(std::chrono::duration<double>(wait_s));
    found = collector.endpoints();
  }  // the participant (and its listener threads) is gone before the collector
  return found;
}

}  // namespace swiftlet::tools
