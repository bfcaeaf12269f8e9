#include "tools/topic/monitor.hpp"

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

namespace swiftlet::tools {

namespace dds = eprosima::fastdds::dds;

MonitorParticipant::MonitorParticipant(int domain, const std::string& qos_file, dds::DomainParticipantListener* listener,
                                       const Credentials& credentials)
    : credentials_(credentials), profiles_(load_named_profiles(qos_file)) {
  auto* factory = dds::DomainParticipantFactory::get_instance();
  dds::DomainParticipantQos pqos;
  if (factory->get_participant_qos_from_profile("swiftlet_participant", pqos) != ReturnCode_t::RETCODE_OK) {
    throw std::runtime_error(qos_file + ": participant profile 'swiftlet_participant' is missing");
  }
  pqos.name("swiftlet-topic");
  if (credentials_.secured()) {
    check_credentials(credentials_);
    for (const auto& [key, value] : security_properties(credentials_)) pqos.properties().properties().emplace_back(key, value);
  }
  participant_ = factory->create_participant(domain, pqos, listener,
                                             listener ? dds::StatusMask::all() : dds::StatusMask::none());
  if (!participant_ && credentials_.secured()) {
    throw KeystoreError("cannot create a DDS participant on domain " + std::to_string(domain) + " as enclave '" +
                        credentials_.enclave + "' of keystore " + credentials_.keystore +
                        ": Fast DDS refused its identity or permissions (see its log above)");
  }
  if (!participant_) throw std::runtime_error("cannot create a DDS participant on domain " + std::to_string(domain));
}

MonitorParticipant::~MonitorParticipant() {
  if (!participant_) return;
  participant_->set_listener(nullptr);
  participant_->delete_contained_entities();
  dds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
}

dds::DataReaderQos monitor_reader_qos(bool exclusive_ownership, bool late_joiner) {
  dds::DataReaderQos qos = dds::DATAREADER_QOS_DEFAULT;
  // Best effort: the writer never waits for, resends to or tracks acknowledgements of this
  // reader, so watching a topic costs its publisher one more send per sample and nothing else.
  qos.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
  qos.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  qos.history().kind = dds::KEEP_LAST_HISTORY_QOS;
  qos.history().depth = 64;  // room for a burst while the listener thread is busy
  // State topics publish on change; a volatile reader would wait for the next change. A
  // best-effort transient-local reader gets the writer's kept sample once, on matching.
  if (late_joiner) qos.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  // Infinite deadline and liveliness lease (the defaults) request nothing, so every writer's
  // offer satisfies them. Ownership kind is the one policy that must be equal on both sides.
  qos.ownership().kind = exclusive_ownership ? dds::EXCLUSIVE_OWNERSHIP_QOS : dds::SHARED_OWNERSHIP_QOS;
  return qos;
}

}  // namespace swiftlet::tools
