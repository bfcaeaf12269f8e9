#pragma once
// A participant for the topic tools and a typed reader that watches a topic without disturbing
// its writers: best effort, volatile (transient-local for state topics), keep last, no deadline,
// and the ownership kind of the topic's profile (it must equal the writer's for a reader to match).

#include "common/dds_security.hpp"
#include "common/messages.hpp"
#include "tools/topic/qos_profile.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include <algorithm>
#include <array>
#include <atomic>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace swiftlet::tools {

/// The topic tools' DomainParticipant ("swiftlet-topic"), with swiftlet's participant profile so
/// it discovers and is forgotten as fast as the components.
class MonitorParticipant {
 public:
  /// Throws std::runtime_error when the QoS file or the participant cannot be set up, and
  /// KeystoreError when credentials are given and refused. Secured, data sharing is off.
  MonitorParticipant(int domain, const std::string& qos_file,
                     eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr,
                     const Credentials& credentials = {});
  ~MonitorParticipant();
  MonitorParticipant(const MonitorParticipant&) = delete;
  MonitorParticipant& operator=(const MonitorParticipant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_; }
  /// swiftlet's profiles as read from the QoS file (for profile inference).
  const std::vector<NamedProfile>& profiles() const { return profiles_; }
  const Credentials& credentials() const { return credentials_; }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  Credentials credentials_;
  std::vector<NamedProfile> profiles_;
};

/// The monitoring reader QoS: see the file comment. late_joiner (for state topics, whose writers
/// keep their latest sample) asks for transient-local durability to receive that sample.
eprosima::fastdds::dds::DataReaderQos monitor_reader_qos(bool exclusive_ownership, bool late_joiner = false);

/// Calls on_sample(sample, info) on the DDS listener thread for every valid sample of T on topic.
/// The callback must be quick: it runs where the next samples wait.
template <class T>
class MonitorReader final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  using Callback = std::function<void(const T&, const eprosima::fastdds::dds::SampleInfo&)>;

  MonitorReader(MonitorParticipant& participant, const std::string& topic, bool exclusive_ownership,
                bool late_joiner, Callback cb)
      : participant_(participant.get()), credentials_(participant.credentials()), callback_(std::move(cb)) {
    namespace dds = eprosima::fastdds::dds;
    dds::TypeSupport type(new typename TypeSupportOf<T>::type());
    type->setName(TypeSupportOf<T>::name);
    if (type.register_type(participant_) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error(std::string("cannot register type ") + TypeSupportOf<T>::name);
    }
    topic_ = participant_->create_topic(topic, TypeSupportOf<T>::name, dds::TOPIC_QOS_DEFAULT);
    subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    if (!topic_ || !subscriber_) throw std::runtime_error("cannot create topic '" + topic + "'");
    auto qos_of = [&](bool exclusive) {
      dds::DataReaderQos qos = monitor_reader_qos(exclusive, late_joiner);
      if (credentials_.secured()) qos.data_sharing().off();  // Fast DDS: no data sharing under security
      return qos;
    };
    readers_[0] = subscriber_->create_datareader(topic_, qos_of(exclusive_ownership), this);
    if (!readers_[0] && credentials_.secured()) throw NotPermitted(not_permitted_message(credentials_, "subscribe", topic));
    if (!readers_[0]) throw std::runtime_error("cannot create a reader on '" + topic + "'");
    // Command topics are exclusive in real time and shared in lockstep (the _lockstep profiles),
    // and ownership kind must match: a second, shared reader sees a lockstep launch. A writer
    // matches one of the two, so no sample arrives twice.
    if (exclusive_ownership) {
      readers_[1] = subscriber_->create_datareader(topic_, qos_of(false), this);
      if (!readers_[1]) throw std::runtime_error("cannot create a reader on '" + topic + "'");
    }
  }

  ~MonitorReader() override {
    for (auto* r : readers_) {
      if (!r) continue;
      r->set_listener(nullptr);
      subscriber_->delete_datareader(r);
    }
    if (subscriber_) participant_->delete_subscriber(subscriber_);
    if (topic_) participant_->delete_topic(topic_);
  }
  MonitorReader(const MonitorReader&) = delete;
  MonitorReader& operator=(const MonitorReader&) = delete;

  /// Writers matched now.
  int matched_writers() const { return matched_[0].load() + matched_[1].load(); }
  /// Writers seen whose QoS this reader cannot match (a profile this tool does not expect).
  int incompatible() const {
    return readers_[1] ? std::min(incompatible_[0].load(), incompatible_[1].load()) : incompatible_[0].load();
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    eprosima::fastdds::dds::SampleInfo info;
    T& sample = sample_[index(reader)];
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) callback_(sample, info);
    }
  }
  void on_subscription_matched(eprosima::fastdds::dds::DataReader* reader,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_[index(reader)].store(status.current_count);
  }
  void on_requested_incompatible_qos(eprosima::fastdds::dds::DataReader* reader,
                                     const eprosima::fastdds::dds::RequestedIncompatibleQosStatus& status) override {
    incompatible_[index(reader)].store(status.total_count);
  }

 private:
  eprosima::fastdds::dds::DomainParticipant* participant_;
  Credentials credentials_;
  Callback callback_;
  eprosima::fastdds::dds::Topic* topic_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::size_t index(const eprosima::fastdds::dds::DataReader* r) const { return r == readers_[1] ? 1 : 0; }

  std::array<eprosima::fastdds::dds::DataReader*, 2> readers_{};  // [1]: shared twin of an exclusive reader
  std::array<T, 2> sample_;  // reused per reader: its listener is the only one that takes
  std::array<std::atomic<int>, 2> matched_{};
  std::array<std::atomic<int>, 2> incompatible_{};
};

}  // namespace swiftlet::tools
