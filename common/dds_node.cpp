#include "common/dds_node.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include "common/domain_ports.hpp"
#include "common/paths.hpp"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <set>

namespace swiftlet {

namespace dds = eprosima::fastdds::dds;

int domain_from_env(int fallback) {
  const char* env = std::getenv("SWIFTLET_DOMAIN");
  if (!env || !*env) return fallback;
  char* end = nullptr;
  const long d = std::strtol(env, &end, 10);
  if (*end != '\0' || d < 0 || d > 232) {
    throw DdsError(std::string("SWIFTLET_DOMAIN='") + env + "' is not a DDS domain id; allowed: an integer in [0, 232]");
  }
  return static_cast<int>(d);
}

int participant_id_from_env() {
  const char* env = std::getenv("SWIFTLET_PARTICIPANT_ID");
  if (!env || !*env) return -1;
  char* end = nullptr;
  const long id = std::strtol(env, &end, 10);
  if (*end != '\0' || id < 0 || id > kMaxParticipantId) {
    throw DdsError(std::string("SWIFTLET_PARTICIPANT_ID='") + env + "' is not a participant id; allowed: an integer in [0, " +
                   std::to_string(kMaxParticipantId) + "]");
  }
  return static_cast<int>(id);
}

std::string default_qos_file() {
  const char* env = std::getenv("SWIFTLET_QOS_FILE");
  if (env && *env) return env;
  return deploy_dir() + "/dds/swiftlet_qos.xml";
}

namespace {

// Profiles are process-wide in Fast DDS; load each file once.
void load_profiles(const std::string& file) {
  static std::mutex mutex;
  static std::string loaded;
  std::lock_guard lock(mutex);
  if (loaded == file) return;
  if (!std::ifstream(file).good()) throw DdsError(file + ": cannot open the QoS profiles file");
  if (dds::DomainParticipantFactory::get_instance()->load_XML_profiles_file(file) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(file + ": Fast DDS rejected the QoS profiles file (see its log above)");
  }
  loaded = file;
}

// SWIFTLET_TRANSPORT: "shm" (or unset) keeps Fast DDS's built-in transports, shared memory and
// data sharing between processes of one host; "udp" uses UDPv4 only and no data sharing, so
// that this process shares no memory with its peers. A process killed (SIGKILL) while a Fast
// DDS thread of it holds a lock in a shared segment leaves that lock held: its peers then block
// on it and fail after 10 s with "Interprocess mutex timeout". Processes that a scenario kills
// run with udp.
bool udp_only() {
  static const bool udp = [] {
    const char* env = std::getenv("SWIFTLET_TRANSPORT");
    const std::string v = env ? env : "";
    if (v.empty() || v == "shm") return false;
    if (v == "udp") return true;
    throw DdsError("SWIFTLET_TRANSPORT='" + v + "' is not a transport; allowed: shm, udp");
  }();
  return udp;
}

}  // namespace

std::mutex& dds_lifecycle_mutex() {
  static std::mutex mutex;
  return mutex;
}

// The remote participants this one knows, by GUID prefix. Fast DDS 2.9 now and then never
// completes a DDS-Security handshake between two participants, and neither side says so; what
// each has found is what tells the launcher which pair was lost.
class Node::PeerListener : public dds::DomainParticipantListener {
 public:
  explicit PeerListener(bool secured) : secured_(secured) {}

  void on_participant_discovery(dds::DomainParticipant*, eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using Info = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    const std::string key = prefix(info.info.m_guid);
    std::lock_guard lock(mutex_);
    if (info.status == Info::DISCOVERED_PARTICIPANT || info.status == Info::CHANGED_QOS_PARTICIPANT) {
      names_[key] = info.info.m_participantName.to_string();
    } else {
      names_.erase(key);
      authenticated_.erase(key);
    }
  }

  void onParticipantAuthentication(dds::DomainParticipant*,
                                   eprosima::fastrtps::rtps::ParticipantAuthenticationInfo&& info) override {
    const std::string key = prefix(info.guid);
    std::lock_guard lock(mutex_);
    if (info.status == eprosima::fastrtps::rtps::ParticipantAuthenticationInfo::AUTHORIZED_PARTICIPANT) {
      authenticated_.insert(key);
    } else {
      authenticated_.erase(key);
    }
  }

  std::vector<std::string> peers() const {
    std::set<std::string> out;
    std::lock_guard lock(mutex_);
    for (const auto& [key, name] : names_) {
      if (!secured_ || authenticated_.count(key)) out.insert(name);
    }
    return {out.begin(), out.end()};
  }

 private:
  static std::string prefix(const eprosima::fastrtps::rtps::GUID_t& guid) {
    return std::string(reinterpret_cast<const char*>(guid.guidPrefix.value), eprosima::fastrtps::rtps::GuidPrefix_t::size);
  }

  const bool secured_;
  mutable std::mutex mutex_;
  std::map<std::string, std::string> names_;  // prefix -> participant name, as discovered
  std::set<std::string> authenticated_;       // prefixes authenticated (secured runs)
};

Node::Node(NodeOptions options)
    : options_(std::move(options)), peer_listener_(std::make_unique<PeerListener>(options_.credentials.secured())) {
  if (options_.domain_id < 0 || options_.domain_id > 232) {
    throw DdsError("domain id " + std::to_string(options_.domain_id) + " is out of range; allowed: [0, 232]");
  }
  if (const std::string w = domain_port_warning(options_.domain_id); !w.empty()) spdlog::warn("{}", w);
  if (options_.qos_file.empty()) options_.qos_file = default_qos_file();
  load_profiles(options_.qos_file);
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile("swiftlet_participant", pqos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(options_.qos_file + ": participant profile 'swiftlet_participant' is missing");
  }
  pqos.name(options_.name);
  // A fixed id per process of a launch: with ids probed at start-up, processes started at once
  // on a loaded machine were seen to end up on one shared-memory port, after which one of them
  // never received acknowledgements (its reliable writers filled up).
  const int id = options_.participant_id >= 0 ? options_.participant_id : participant_id_from_env();
  if (id >= 0) pqos.wire_protocol().participant_id = id;
  if (options_.credentials.secured()) {
    check_credentials(options_.credentials);
    for (const auto& [key, value] : security_properties(options_.credentials)) {
      pqos.properties().properties().emplace_back(key, value);
    }
    options_.data_sharing = false;
  }
  if (udp_only()) {
    pqos.transport().use_builtin_transports = false;
    pqos.transport().user_transports.push_back(std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>());
  }
  {
    std::lock_guard lifecycle(dds_lifecycle_mutex());
    participant_ = factory->create_participant(options_.domain_id, pqos, peer_listener_.get(), dds::StatusMask::none());
  }
  if (!participant_ && options_.credentials.secured()) {
    throw KeystoreError("cannot create a DDS participant on domain " + std::to_string(options_.domain_id) +
                        " as enclave '" + options_.credentials.enclave + "' of keystore " +
                        options_.credentials.keystore + ": Fast DDS refused its identity or permissions (see its log above)");
  }
  if (!participant_) throw DdsError("cannot create a DDS participant on domain " + std::to_string(options_.domain_id));
  guid_prefix_ = participant_->guid().guidPrefix;
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) {
    std::lock_guard lifecycle(dds_lifecycle_mutex());
    participant_->delete_contained_entities();
    factory->delete_participant(participant_);  // before peer_listener_, which it calls, is gone
    throw DdsError("cannot create the DDS publisher/subscriber");
  }
}

Node::~Node() {
  if (!participant_) return;
  // Writers and readers are owned by Publisher/Subscriber objects, which components destroy
  // before the node; whatever is left goes here.
  std::lock_guard lifecycle(dds_lifecycle_mutex());
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

std::vector<std::string> Node::peers() const { return peer_listener_->peers(); }

dds::Topic* Node::find_or_create_topic(const std::string& topic, const std::string& type_name,
                                       const std::function<dds::TopicDataType*()>& make) {
  std::lock_guard lock(mutex_);
  if (auto it = topics_.find(topic); it != topics_.end()) {
    if (it->second->get_type_name() != type_name) {
      throw DdsError("topic '" + topic + "' is already used with type " + it->second->get_type_name() +
                     ", not " + type_name);
    }
    return it->second;
  }
  dds::TypeSupport type(make());
  type->setName(type_name.c_str());
  if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK &&
      participant_->find_type(type_name).empty()) {
    throw DdsError("cannot register type " + type_name);
  }
  dds::Topic* t = participant_->create_topic(topic, type_name, dds::TOPIC_QOS_DEFAULT);
  if (!t) throw DdsError("cannot create topic '" + topic + "'");
  topics_[topic] = t;
  return t;
}

dds::DataWriter* Node::create_writer(dds::Topic* topic, const std::string& profile,
                                     std::optional<std::int32_t> strength) {
  dds::DataWriterQos qos;
  // In lockstep a "<profile>_lockstep" variant, where the file has one, replaces the profile.
  if (!(gated_ && publisher_->get_datawriter_qos_from_profile(profile + "_lockstep", qos) == ReturnCode_t::RETCODE_OK) &&
      publisher_->get_datawriter_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(options_.qos_file + ": no data_writer profile '" + profile + "' (topic '" +
                   topic->get_name() + "'); allowed: sensor, status, estimate, command, state, service, health, lockstep");
  }
  if (strength) qos.ownership_strength().value = static_cast<std::uint32_t>(*strength);
  if (udp_only() || !options_.data_sharing) qos.data_sharing().off();
  std::lock_guard lifecycle(dds_lifecycle_mutex());
  dds::DataWriter* w = publisher_->create_datawriter(topic, qos);
  if (!w && options_.credentials.secured()) {
    throw NotPermitted(not_permitted_message(options_.credentials, "publish", topic->get_name()));
  }
  if (!w) throw DdsError("cannot create a writer on '" + topic->get_name() + "' with profile '" + profile + "'");
  return w;
}

dds::DataReader* Node::create_reader(dds::Topic* topic, const std::string& profile,
                                     dds::DataReaderListener* listener, std::uint64_t& joiner_history) {
  dds::DataReaderQos qos;
  const bool variant =
      gated_ && subscriber_->get_datareader_qos_from_profile(profile + "_lockstep", qos) == ReturnCode_t::RETCODE_OK;
  if (!variant && subscriber_->get_datareader_qos_from_profile(profile, qos) != ReturnCode_t::RETCODE_OK) {
    throw DdsError(options_.qos_file + ": no data_reader profile '" + profile + "' (topic '" +
                   topic->get_name() + "'); allowed: sensor, estimate, command, state, service, health, lockstep");
  }
  // Lockstep variants keep history only so that no sample is lost to a reader that matches
  // late; the history a late joiner is meant to have is the plain profile's.
  const bool for_joiners = !variant && qos.durability().kind != dds::VOLATILE_DURABILITY_QOS;
  joiner_history = for_joiners && qos.history().kind == dds::KEEP_LAST_HISTORY_QOS
                       ? static_cast<std::uint64_t>(qos.history().depth)
                       : 0;
  if (udp_only() || !options_.data_sharing) qos.data_sharing().off();
  std::lock_guard lifecycle(dds_lifecycle_mutex());
  dds::DataReader* r = subscriber_->create_datareader(topic, qos, listener);
  if (!r && options_.credentials.secured()) {
    throw NotPermitted(not_permitted_message(options_.credentials, "subscribe", topic->get_name()));
  }
  if (!r) throw DdsError("cannot create a reader on '" + topic->get_name() + "' with profile '" + profile + "'");
  return r;
}

void Node::add(CountedWriter* w) {
  std::lock_guard lock(registry_mutex_);
  writers_.push_back(w);
}

void Node::remove(CountedWriter* w) {
  std::lock_guard lock(registry_mutex_);
  writers_.erase(std::remove(writers_.begin(), writers_.end(), w), writers_.end());
}

void Node::add(GatedReader* r) {
  std::lock_guard lock(registry_mutex_);
  readers_.push_back(r);
}

void Node::remove(GatedReader* r) {
  std::lock_guard lock(registry_mutex_);
  readers_.erase(std::remove(readers_.begin(), readers_.end(), r), readers_.end());
}

std::map<std::string, std::uint64_t> Node::published_counts() const {
  std::lock_guard lock(registry_mutex_);
  std::map<std::string, std::uint64_t> counts;
  for (const auto* w : writers_) counts[w->topic()] += w->published();
  return counts;
}

std::vector<CountedWriter*> Node::writers() const {
  std::lock_guard lock(registry_mutex_);
  return writers_;
}

std::vector<GatedReader*> Node::readers() const {
  std::lock_guard lock(registry_mutex_);
  return readers_;
}

void Node::notify_arrival(const void* source) {
  bool wake = false;
  {
    std::lock_guard lock(arrival_mutex_);
    ++arrivals_;
    wake = source == nullptr || waiting_for_any_ > 0 || waiting_for_.count(source) > 0;
  }
  if (wake) arrival_cv_.notify_all();
}

bool Node::wait_for_arrival(const std::function<bool()>& pred, std::chrono::nanoseconds timeout,
                            const void* only) {
  const auto deadline = std::chrono::steady_clock::now() + timeout;
  std::unique_lock lock(arrival_mutex_);
  // Registered before pred() is first checked, under the mutex that notify_arrival() takes, so
  // an arrival between the check and the wait still wakes it.
  if (only) {
    ++waiting_for_[only];
  } else {
    ++waiting_for_any_;
  }
  struct Unregister {
    Node& n;
    const void* only;
    ~Unregister() {
      if (!only) {
        --n.waiting_for_any_;
      } else if (--n.waiting_for_[only] == 0) {
        n.waiting_for_.erase(only);
      }
    }
  } unregister{*this, only};
  while (!pred()) {
    // Arrivals bump the counter under the mutex, so a notification between pred() and the wait
    // is not lost.
    const std::uint64_t seen = arrivals_;
    if (!arrival_cv_.wait_until(lock, deadline, [&] { return arrivals_ != seen; })) return pred();
  }
  return true;
}

}  // namespace swiftlet
