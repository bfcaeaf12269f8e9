#pragma once
// The DDS side of a process: one DomainParticipant, typed publishers and subscribers created by
// topic name and QoS profile name (profiles from deploy/dds/swiftlet_qos.xml).
// Nodes and tools only: an algorithm library must not include it (its CMake target has no DDS).

#include "common/dds_security.hpp"
#include "common/drop_counter.hpp"
#include "common/lockstep_release.hpp"
#include "common/messages.hpp"
#include "common/topics.hpp"

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/common/Time_t.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <functional>
#include <iterator>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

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
  int participant_id = -1;       // RTPS participant id, unique per process on a domain; < 0: SWIFTLET_PARTICIPANT_ID, else probed
  // false: no data sharing. For components hosted in one process, whose samples to each other go
  // by intra-process delivery anyway: a data-sharing writer preallocates its whole history in
  // shared memory (the lockstep StepDone writer's is about 100 MB), and faulting those pages in
  // was a third of a composed lockstep run's CPU time.
  bool data_sharing = true;
  // DDS-Security: set, the participant authenticates as this enclave, its readers and writers
  // are what the enclave's permissions grant (NotPermitted otherwise), and data sharing is off
  // (Fast DDS delivers no data-sharing samples between secured participants).
  Credentials credentials{};
};

/// Highest participant id: its ports stay below 65536 on domain 232.
constexpr int kMaxParticipantId = 60;
/// The participant id from SWIFTLET_PARTICIPANT_ID (validated), or -1 when unset.
int participant_id_from_env();

/// The domain id from SWIFTLET_DOMAIN when set (validated), else fallback.
int domain_from_env(int fallback);
/// The QoS file from SWIFTLET_QOS_FILE when set, else the one in the source tree's deploy/.
std::string default_qos_file();

/// Now by the clock Fast DDS stamps a sample's source timestamp with (CLOCK_REALTIME), in ns.
inline std::int64_t source_clock_ns() {
  eprosima::fastrtps::rtps::Time_t now;
  eprosima::fastrtps::rtps::Time_t::now(now);
  return now.to_ns();
}

/// The topic and count of one writer, for the lockstep clock (Clock carries per-topic counts).
class CountedWriter {
 public:
  virtual ~CountedWriter() = default;
  virtual const std::string& topic() const = 0;
  virtual std::uint64_t published() const = 0;
  /// Readers currently matched (discovery).
  virtual int matched_readers() const = 0;
};

/// What the lockstep clock needs of every reader: its topic, how many samples arrived, and a way
/// to hold samples back until the clock says they were published before the current tick.
class GatedReader {
 public:
  virtual ~GatedReader() = default;
  virtual const std::string& topic() const = 0;
  /// Samples that arrived so far (visible or held back) written before `before_ns` (the
  /// writers' CLOCK_REALTIME ns; 0: every one that arrived).
  virtual std::uint64_t arrived_before(std::int64_t before_ns) const = 0;
  /// Writers currently matched (discovery).
  virtual int matched_writers() const = 0;
  /// Makes the first `count` arrived samples visible; every arrived sample when count is empty.
  virtual void release(std::optional<std::uint64_t> count) = 0;
  /// Joining a lockstep run mid-way: from now on only samples with seq >= first_seq count as
  /// arrived, except the newest ones a late joiner is meant to get (a transient-local profile
  /// such as "state"); the count starts again from 0. Returns how many of those it keeps.
  virtual std::uint64_t join(std::optional<std::uint64_t> first_seq) = 0;
};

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
  /// True for a sample written by this node's own participant.
  bool own(const eprosima::fastdds::dds::SampleInfo& info) const {
    return info.sample_identity.writer_guid().guidPrefix == guid_prefix_;
  }
  int domain_id() const { return options_.domain_id; }
  DropCounter& drops() { return drops_; }

  /// Lockstep: readers created afterwards hold arrived samples until GatedReader::release().
  /// Real time (the default): samples are visible as they arrive.
  void set_gated(bool gated) { gated_ = gated; }
  bool gated() const { return gated_; }

  /// A writer on topic with the named profile; ownership_strength overrides the profile's.
  /// Publishers and subscribers must be destroyed before their node.
  template <class T>
  std::unique_ptr<Publisher<T>> publisher(const std::string& topic, const std::string& profile,
                                          std::optional<std::int32_t> ownership_strength = {}) {
    return std::unique_ptr<Publisher<T>>(
        new Publisher<T>(*this, create_writer(topic_for<T>(topic), profile, ownership_strength), publisher_, topic));
  }

  /// A writer of a registry topic, with its writers' profile.
  template <class T>
  std::unique_ptr<Publisher<T>> publisher(const Topic<T>& topic, std::optional<std::int32_t> ownership_strength = {}) {
    return publisher<T>(topic.name, topic.profile, ownership_strength);
  }

  /// A reader of a registry topic, with its readers' profile.
  template <class T>
  std::unique_ptr<Subscriber<T>> subscriber(const Topic<T>& topic, std::size_t queue_depth = 64) {
    return subscriber<T>(topic.name, topic.reader_profile, queue_depth);
  }

  /// A reader on topic with the named profile; see Subscriber for how samples are delivered.
  template <class T>
  std::unique_ptr<Subscriber<T>> subscriber(const std::string& topic, const std::string& profile,
                                            std::size_t queue_depth = 64) {
    auto sub = std::unique_ptr<Subscriber<T>>(new Subscriber<T>(*this, topic, queue_depth, gated_));
    sub->reader_ = create_reader(topic_for<T>(topic), profile, sub.get(), sub->joiner_history_);
    sub->subscriber_ = subscriber_;
    return sub;
  }

  /// Names of the other participants of the domain this one has discovered (in a secured run:
  /// only those it has also authenticated), sorted, each once. The launcher holds a secured
  /// flight until every pair has found each other (docs/security.md).
  std::vector<std::string> peers() const;

  /// Samples published so far per topic by this node's writers.
  std::map<std::string, std::uint64_t> published_counts() const;
  /// Every reader of this node (lockstep gating).
  std::vector<GatedReader*> readers() const;
  /// Every writer of this node (lockstep start-up handshake).
  std::vector<CountedWriter*> writers() const;

  /// Wakes wait_for_arrival(): readers call it for every sample with themselves as source;
  /// without a source (stop()) it wakes every wait. A source is any tag a waiter names as `only`.
  void notify_arrival(const void* source = nullptr);
  /// Blocks until pred() holds or timeout; returns pred(). pred() is checked again on every
  /// arrival, or with `only` on arrivals on that reader alone (and source-less notifications):
  /// a lockstep follower waiting for the clock need not wake for each input that comes in
  /// meanwhile, and each such wake-up costs a thread switch.
  bool wait_for_arrival(const std::function<bool()>& pred, std::chrono::nanoseconds timeout,
                        const void* only = nullptr);

 private:
  template <class T>
  friend class Publisher;
  template <class T>
  friend class Subscriber;

  template <class T>
  eprosima::fastdds::dds::Topic* topic_for(const std::string& topic) {
    return find_or_create_topic(topic, TypeSupportOf<T>::name,
                                [] { return new typename TypeSupportOf<T>::type(); });
  }
  eprosima::fastdds::dds::Topic* find_or_create_topic(const std::string& topic, const std::string& type_name,
                                                      const std::function<eprosima::fastdds::dds::TopicDataType*()>& make);
  eprosima::fastdds::dds::DataWriter* create_writer(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                                    std::optional<std::int32_t> strength);
  /// joiner_history: how many past samples the profile hands to a late joiner (0: volatile).
  eprosima::fastdds::dds::DataReader* create_reader(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                                                    eprosima::fastdds::dds::DataReaderListener* listener,
                                                    std::uint64_t& joiner_history);
  void add(CountedWriter* w);
  void remove(CountedWriter* w);
  void add(GatedReader* r);
  void remove(GatedReader* r);

  class PeerListener;

  NodeOptions options_;
  std::unique_ptr<PeerListener> peer_listener_;  // outlives participant_, which calls it
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastrtps::rtps::GuidPrefix_t guid_prefix_;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  std::mutex mutex_;
  DropCounter drops_;
  bool gated_ = false;
  mutable std::mutex registry_mutex_;
  std::vector<CountedWriter*> writers_;
  std::vector<GatedReader*> readers_;
  std::mutex arrival_mutex_;
  std::condition_variable arrival_cv_;
  std::uint64_t arrivals_ = 0;                          // guarded by arrival_mutex_
  int waiting_for_any_ = 0;                             // guarded by arrival_mutex_: waits without `only`
  std::map<const void*, int> waiting_for_;              // guarded by arrival_mutex_: waits per `only` source
};

/// Held while a participant, reader or writer of this process is created or deleted: with
/// `launch --compose` every component does so on a thread of its own, and Fast DDS 2.9 is not safe
/// for that. ThreadSanitizer saw, on a composed flight, getpwuid()'s static buffer read by one
/// create_participant while another rewrote it, and a topic's payload pool (shared by the
/// participants of a process) freed by one component's reader deletion while another's writer
/// deletion had it locked.
std::mutex& dds_lifecycle_mutex();

/// Writes samples of T; counts what it published (the lockstep protocol reads the count).
template <class T>
class Publisher final : public CountedWriter {
 public:
  Publisher(const Publisher&) = delete;
  Publisher& operator=(const Publisher&) = delete;
  ~Publisher() override {
    node_.remove(this);
    std::lock_guard lifecycle(dds_lifecycle_mutex());
    if (writer_) owner_->delete_datawriter(writer_);
  }

  /// Sets sample.seq to the count published so far, then writes it.
  bool publish(T& sample) {
    sample.seq(published_.load());
    const bool ok = writer_->write(&sample);
    if (ok) published_.fetch_add(1);
    return ok;
  }
  std::uint64_t published() const override { return published_.load(); }
  const std::string& topic() const override { return topic_; }
  /// Count of readers currently matched (discovery).
  int matched_subscribers() const {
    eprosima::fastdds::dds::PublicationMatchedStatus status;
    writer_->get_publication_matched_status(status);
    return status.current_count;
  }
  int matched_readers() const override { return matched_subscribers(); }

 private:
  friend class Node;
  Publisher(Node& node, eprosima::fastdds::dds::DataWriter* writer, eprosima::fastdds::dds::Publisher* owner,
            std::string topic)
      : node_(node), writer_(writer), owner_(owner), topic_(std::move(topic)) {
    node_.add(this);
  }

  Node& node_;
  eprosima::fastdds::dds::DataWriter* writer_;
  eprosima::fastdds::dds::Publisher* owner_;
  std::string topic_;
  std::atomic<std::uint64_t> published_{0};
};

/// Receives samples of T on a DDS listener thread. A loop either reads the newest sample
/// (latest()) or drains every sample received since the last drain, oldest first (drain()).
/// A callback set with on_sample() runs for each sample as it becomes visible: on the listener
/// thread in real time, on the executor thread in lockstep (where samples become visible only
/// when the clock releases them). The queue keeps queue_depth samples; older ones are dropped
/// and counted as "queue-overflow". A depth of 0 keeps no queue (latest() and callbacks only).
template <class T>
class Subscriber final : public eprosima::fastdds::dds::DataReaderListener, public GatedReader {
 public:
  Subscriber(const Subscriber&) = delete;
  Subscriber& operator=(const Subscriber&) = delete;
  ~Subscriber() override {
    node_.remove(static_cast<GatedReader*>(this));
    if (reader_) {
      std::lock_guard lifecycle(dds_lifecycle_mutex());
      reader_->set_listener(nullptr);
      subscriber_->delete_datareader(reader_);
    }
  }

  std::optional<T> latest() const {
    std::lock_guard lock(mutex_);
    return latest_;
  }

  /// Calls f(sample) for every sample queued since the last drain, as an rvalue (f may keep
  /// it); returns how many.
  template <class F>
  std::size_t drain(F&& f) {
    // A vector: an empty one allocates nothing, and drains run several times per lockstep tick.
    std::vector<T> taken;
    {
      std::lock_guard lock(mutex_);
      taken.assign(std::make_move_iterator(queue_.begin()), std::make_move_iterator(queue_.end()));
      queue_.clear();
    }
    for (auto& s : taken) f(std::move(s));
    return taken.size();
  }

  void on_sample(std::function<void(const T&)> callback) {
    on_sample_sourced(callback ? SourcedCallback([f = std::move(callback)](const T& s, std::int64_t) { f(s); })
                               : SourcedCallback());
  }

  /// Like on_sample(), with the writer's system clock (CLOCK_REALTIME ns) at write(): the DDS
  /// source timestamp, so a reader can tell transport latency from the time it took to see it.
  void on_sample_sourced(std::function<void(const T&, std::int64_t source_ns)> callback) {
    auto shared = callback ? std::make_shared<const SourcedCallback>(std::move(callback)) : nullptr;
    std::lock_guard lock(mutex_);
    callback_ = std::move(shared);
  }

  /// Samples made visible so far.
  std::uint64_t received() const { return received_.load(); }
  std::uint64_t arrived_before(std::int64_t before_ns) const override {
    if (!gated_ || before_ns == 0) return arrived_.load();
    std::lock_guard lock(mutex_);
    return released_ + written_before(pending_, before_ns);
  }
  const std::string& topic() const override { return topic_; }
  /// Count of writers currently matched (discovery).
  int matched_publishers() const { return matched_.load(); }
  int matched_writers() const override { return matched_.load(); }

  void release(std::optional<std::uint64_t> count) override {
    std::vector<Sourced> ready;  // every reader is released every tick, mostly with nothing ready
    {
      std::lock_guard lock(mutex_);
      if (count) order_for_release(pending_, *count > released_ ? static_cast<std::size_t>(*count - released_) : 0);
      while (!pending_.empty() && (!count || released_ < *count)) {
        ready.push_back(std::move(pending_.front()));
        pending_.pop_front();
        ++released_;
      }
    }
    for (const auto& s : ready) make_visible(s.sample, s.source_ns);
  }

  std::uint64_t join(std::optional<std::uint64_t> first_seq) override {
    std::lock_guard lock(mutex_);
    const std::uint64_t keep = first_seq ? std::min(joiner_history_, *first_seq) : 0;
    drop_below_ = first_seq ? *first_seq - keep : 0;
    std::deque<Sourced> news;
    for (auto& s : pending_) {
      if (s.sample.seq() >= drop_below_) news.push_back(std::move(s));
    }
    pending_.swap(news);
    released_ = 0;
    arrived_.store(pending_.size());
    return keep;
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::int64_t source_ns = info.source_timestamp.to_ns();
      if (gated_) {
        std::lock_guard lock(mutex_);
        if (sample.seq() < drop_below_ && !node_.own(info)) continue;  // published before this node joined
        pending_.push_back({std::move(sample), source_ns});  // take_next_sample() assigns every field
        arrived_.fetch_add(1);
      } else {
        make_visible(sample, source_ns);
        arrived_.fetch_add(1);
      }
      node_.notify_arrival(this);
    }
  }

  void on_subscription_matched(eprosima::fastdds::dds::DataReader*,
                               const eprosima::fastdds::dds::SubscriptionMatchedStatus& status) override {
    matched_.store(status.current_count);
  }

 private:
  friend class Node;
  Subscriber(Node& node, std::string topic, std::size_t depth, bool gated)
      : node_(node), topic_(std::move(topic)), depth_(depth), gated_(gated) {
    node_.add(static_cast<GatedReader*>(this));
  }

  using SourcedCallback = std::function<void(const T&, std::int64_t)>;
  struct Sourced {
    T sample;
    std::int64_t source_ns;
  };

  void make_visible(const T& sample, std::int64_t source_ns) {
    // A shared pointer, not a copy of the std::function: copying one whose captures exceed its
    // small buffer allocates, once per sample.
    std::shared_ptr<const SourcedCallback> cb;
    {
      std::lock_guard lock(mutex_);
      latest_ = sample;
      if (depth_ > 0) {
        if (queue_.size() >= depth_) {
          queue_.pop_front();
          node_.drops().add(topic_, "queue-overflow");
        }
        queue_.push_back(sample);
      }
      cb = callback_;
    }
    received_.fetch_add(1);
    if (cb) (*cb)(sample, source_ns);
  }

  Node& node_;
  std::string topic_;
  std::size_t depth_;
  bool gated_;
  eprosima::fastdds::dds::DataReader* reader_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  mutable std::mutex mutex_;
  std::optional<T> latest_;
  std::deque<T> queue_;
  std::deque<Sourced> pending_;
  std::uint64_t released_ = 0;
  std::uint64_t joiner_history_ = 0;
  std::uint64_t drop_below_ = 0;
  std::shared_ptr<const SourcedCallback> callback_;
  std::atomic<std::uint64_t> received_{0};
  std::atomic<std::uint64_t> arrived_{0};
  std::atomic<int> matched_{0};
};

}  // namespace swiftlet
