#pragma once
// The DDS side of a process: one DomainParticipant, typed publishers and subscribers created by
// topic name and QoS profile name (profiles from deploy/dds/swiftlet_qos.xml).

#include "common/drop_counter.hpp"
#include "common/messages.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>

#include <atomic>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>

namespace swiftlet {

/// A DDS set-up problem (bad profile name, participant creation failed, ...).
class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct NodeOptions {
  std::string name;              // component instance name, also the participant name
  int domain_id = 0;             // DDS domain, [0, 232]
  std::string qos_file;          // Fast DDS XML profiles file
};

/// The domain id from SWIFTLET_DOMAIN when set (validated), else fallback.
int domain_from_env(int fallback);
/// The QoS file from SWIFTLET_QOS_FILE when set, else the one in the source tree's deploy/.
std::string default_qos_file();

template <class T>
class Publisher;
template <class T>
class Subscriber;

class Node {
 public:
  explicit Node(NodeOptions options);
  ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& name() const { return options_.name; }
  int domain_id() const { return options_.domain_id; }
  DropCounter& drops() { return drops_; }

  /// A writer on topic with the named profile; ownership_strength overrides the profile's.
  template <class T>
  std::unique_ptr<Publisher<T>> publisher(const std::string& topic, const std::string& profile,
                                          std::optional<std::int32_t> ownership_strength = {}) {
    return std::make_unique<Publisher<T>>(create_writer(topic_for<T>(topic), profile, ownership_strength),
                                          publisher_, topic);
  }

  /// A reader on topic with the named profile; see Subscriber for how samples are delivered.
  template <class T>
  std::unique_ptr<Subscriber<T>> subscriber(const std::string& topic, const std::string& profile,
                                            std::size_t queue_depth = 64) {
    auto sub = std::unique_ptr<Subscriber<T>>(new Subscriber<T>(topic, queue_depth, drops_));
    sub->reader_ = create_reader(topic_for<T>(topic), profile, sub.get());
    sub->subscriber_ = subscriber_;
    return sub;
  }

 private:
  template <class T>
  eprosima::fastdds::dds::Topic* topic_for(const std::string& topic) {
    return find_or_create_topic(topic, TypeSupportOf<T>::name,
                                [] { return new typename TypeSupportOf<T>::type(); });
  }
  eprosima::fastdds::dds::Topic* find_or_create_topic(const std::string& topic, const std::string& type_name,
                                                      const std::function<eprosima::fastdds::dds::TopicDataType*()>& make);
  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                                    std::optional<std::int32_t> strength);
  eprosima::fastdds::dds::DataReader* create_reader(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                                    eprosima::fastdds::dds::DataReaderListener* listener);

  NodeOptions options_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::mutex mutex_;
  DropCounter drops_;
};

/// Writes samples of T; counts what it published (the lockstep protocol reads the count).
template <class T>
class Publisher {
 public:
  Publisher(eprosima::fastdds::dds::DataWriter* writer, eprosima::fastdds::dds::Publisher* owner, std::string topic)
      : writer_(writer), owner_(owner), topic_(std::move(topic)) {}
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;
  ~Publisher() {
    if (writer_) owner_->delete_datawriter(writer_);
  }

  /// Sets sample.seq to the count published so far, then writes it.
  bool publish(T& sample) {
    sample.seq(published_.load());
    const bool ok = writer_->write(&sample);
    if (ok) published_.fetch_add(1);
    return ok;
  }
  std::uint64_t published() const { return published_.load(); }
  const std::string& topic() const { return topic_; }
  /// Count of readers currently matched (discovery).
  int matched_subscribers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }

 private:
  eprosima::fastdds::dds::DataWriter* writer_;
  eprosima::fastdds::dds::Publisher* owner_;
  std::string topic_;
  std::atomic<std::uint64_t> published_{0};
};

/// Receives samples of T on a DDS listener thread. A loop either reads the newest sample
/// (latest()) or drains every sample received since the last drain, oldest first (drain()).
/// A callback set with on_sample() runs on the listener thread (event-driven components).
/// The queue keeps queue_depth samples; older ones are dropped and counted as "queue-overflow".
template <class T>
class Subscriber final : public eprosima::fastdds::dds::DataReaderListener {
 public:
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;
  ~Subscriber() override {
    if (reader_) {
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
  }

  std::optional<T> latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

  /// Calls f(sample) for every sample queued since the last drain; returns how many.
  template <class F>
  std::size_t drain(F&& f) {
    std::deque<T> taken;
    {
      std::lock_guard lock(mutex_);
      taken.swap(queue_);
    }
    for (const auto& s : taken) f(s);
    return taken.size();
  }

  void on_sample(std::function<void(const T&)> callback) {
    std::lock_guard lock(mutex_);
    callback_ = std::move(callback);
  }

  std::uint64_t received() const { return received_.load(); }
  const std::string& topic() const { return topic_; }
  /// Count of writers currently matched (discovery).
  int matched_publishers() const { return matched_.load(); }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::function<void(const T&)> cb;
      {
        std::lock_guard lock(mutex_);
        latest_ = sample;
        if (queue_.size() >= depth_) {
          queue_.pop_front();
          drops_.add(topic_, "queue-overflow");
        }
        queue_.push_back(sample);
        cb = callback_;
      }
      received_.fetch_add(1);
      if (cb) cb(sample);
    }
  }

  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_.store(status.current_count);
  }

 private:
  friend class Node;
  Subscriber(std::string topic, std::size_t depth, DropCounter& drops)
      : topic_(std::move(topic)), depth_(depth), drops_(drops) {}

  std::string topic_;
  std::size_t depth_;
  DropCounter& drops_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  mutable std::mutex mutex_;
  std::optional<T> latest_;
  std::deque<T> queue_;
  std::function<void(const T&)> callback_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<int> matched_{0};
};

}  // namespace swiftlet
