// The recorder process: subscribes every recorded topic of the registry (common/topics.hpp) and
// appends each sample, serialized, to the recording. In lockstep it sees every sample (the clock
// releases them); in real time what it missed shows as gaps in seq.

#include "components/entries.hpp"
#include "common/cdr.hpp"
#include "common/component.hpp"
#include "components/recorder/recording.hpp"

#include <algorithm>
#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <sstream>
#include <thread>
#include <type_traits>
#include <tuple>
#include <utility>

namespace swiftlet::recorder {
namespace {

struct RecorderParams {
  std::string file = "recording.sqlite";  // recording path
  std::string health_of = "plant,mocap,estimator,guidance,attitude,recorder,launcher";  // components whose health is recorded
  double flush_hz = 10.0;                 // Hz, how often buffered samples are written

  template <class V>
  void visit(V& v) {
    v.text("file", file, "path of the SQLite recording (created if missing)");
    v.text("health_of", health_of, "comma-separated component names whose <name>/health is recorded");
    v.number("flush_hz", flush_hz, 0.5, 200.0, "Hz, buffered samples are written this often");
  }
};

class RecorderNode {
 public:
  RecorderNode(ComponentContext& ctx, const RecorderParams& p) : ctx_(ctx), recording_(p.file, Recording::Mode::ReadWrite) {
    topics::for_each([this](const auto& t) {
      using T = typename std::decay_t<decltype(t)>::type;
      if (t.recorded && !std::is_same_v<T, msg::Health>) add(t, t.name);
    });
    std::stringstream names(p.health_of);
    for (std::string name; std::getline(names, name, ',');) {
      if (!name.empty()) add(topics::kHealth, topics::health(name));
    }
    writer_ = std::thread([this] { write_batches(); });
    ctx.executor.add_periodic("flush", p.flush_hz, [this](std::int64_t) { flush(); });
    // The file name only: the run directory differs between otherwise identical runs.
    ctx.health.set(msg::HEALTH_OK, "recording to " + std::filesystem::path(p.file).filename().string());
    ctx.log->info("recording {} topics to {}", readers_.size(), p.file);
  }
  ~RecorderNode() {
    readers_.clear();
    {
      std::lock_guard lock(batches_mutex_);
      hand_over();
      closing_ = true;
    }
    batches_cv_.notify_one();
    writer_.join();
    // Not rethrown: a destructor that throws ends the process. What the loop did not see is said here.
    if (failure_) {
      try {
        std::rethrow_exception(failure_);
      } catch (const std::exception& e) {
        ctx_.log->error("recording stopped after {} samples: {}", written_, e.what());
      }
    }
    ctx_.log->info("recorded {} samples", written_);
  }

 private:
  template <class T>
  void add(const Topic<T>& entry, const std::string& topic) {
    recording_.add_topic(topic, TypeSupportOf<T>::name);
    auto sub = ctx_.node.subscriber<T>(topic, entry.reader_profile, 0);
    sub->on_sample_sourced([this, topic](const T& s, std::int64_t source_ns) {
      RawSample r{topic, s.seq(), static_cast<std::int64_t>(s.stamp_ns()), ctx_.executor.now_ns(), serialize(s), source_ns};
      std::lock_guard lock(mutex_);
      buffer_.push_back(std::move(r));
    });
    readers_.push_back(std::shared_ptr<void>(sub.release(), [](void* q) { delete static_cast<Subscriber<T>*>(q); }));
  }

  // The loop only hands the buffered samples over; SQLite takes them on a thread of its own, so
  // that a lockstep tick (or a real-time loop) does not wait for the disk.
  void flush() {
    {
      std::lock_guard lock(batches_mutex_);
      // A write that failed ends the component from its loop, as it did when the loop wrote.
      if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
      hand_over();
    }
    batches_cv_.notify_one();
  }

  // Moves the buffered samples to the writer's queue; under batches_mutex_.
  void hand_over() {
    std::vector<RawSample> out;
    {
      std::lock_guard lock(mutex_);
      out.swap(buffer_);
    }
    if (!out.empty()) batches_.push_back(std::move(out));
  }

  void write_batches() {
    for (;;) {
      std::vector<RawSample> out;
      {
        std::unique_lock lock(batches_mutex_);
        batches_cv_.wait(lock, [&] { return closing_ || !batches_.empty(); });
        if (batches_.empty()) return;  // closing, everything written
        out = std::move(batches_.front());
        batches_.pop_front();
      }
      try {
        write(out);
      } catch (...) {
        std::lock_guard lock(batches_mutex_);
        failure_ = std::current_exception();
        return;
      }
    }
  }

  void write(std::vector<RawSample>& out) {
    // Samples of one topic from two writers (a hot standby) are released in either order within
    // a lockstep tick; in this order identical runs write identical recordings. One writer's
    // samples keep theirs (seq rises).
    std::stable_sort(out.begin(), out.end(), [](const RawSample& a, const RawSample& b) {
      return std::tie(a.recv_ns, a.topic, a.seq, a.data) < std::tie(b.recv_ns, b.topic, b.seq, b.data);
    });
    recording_.append(out);
    written_ += out.size();
  }

  ComponentContext& ctx_;
  Recording recording_;
  std::mutex mutex_;
  std::vector<RawSample> buffer_;
  std::vector<std::shared_ptr<void>> readers_;
  std::mutex batches_mutex_;
  std::condition_variable batches_cv_;
  std::deque<std::vector<RawSample>> batches_;  // guarded by batches_mutex_: flushed, not yet written
  bool closing_ = false;                        // guarded by batches_mutex_
  std::exception_ptr failure_;                  // guarded by batches_mutex_: from the writer thread
  std::thread writer_;                          // the only user of recording_ after construction
  std::uint64_t written_ = 0;                   // by the writer thread; read after it ended
};

}  // namespace
}  // namespace swiftlet::recorder

namespace swiftlet {

int recorder_main(int argc, char** argv, Hosted* hosted) {
  return component_main<recorder::RecorderNode, recorder::RecorderParams>(argc, argv, hosted, "recorder",
                                                                          "swiftlet recorder: every topic to SQLite");
}

}  // namespace swiftlet
