#pragma once
// The recording of an `--inproc` run: the same recording.sqlite as the recorder component writes
// (components/recorder/recording.hpp: every registry topic and every component's health, each
// sample as its CDR bytes), made without DDS. Samples are serialized as they are made and
// written in batches of one SQLite transaction each on a thread of its own, so that the flight
// does not wait for the disk. No DDS participant: Fast DDS's type support serializes only.

#include "common/cdr.hpp"
#include "common/messages.hpp"
#include "components/recorder/recording.hpp"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <condition_variable>
#include <cstdint>
#include <deque>
#include <exception>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace swiftlet::inproc {

class InprocRecorder {
 public:
  /// Creates the recording at path with the registry's recorded topics and the health topics of
  /// `components` (instance names).
  InprocRecorder(const std::string& path, const std::vector<std::string>& components);
  ~InprocRecorder();
  InprocRecorder(const InprocRecorder&) = delete;
  InprocRecorder& operator=(const InprocRecorder&) = delete;

  /// Records sample s of `topic` as received at recv_ns (sim time), with its seq and stamp.
  template <class T>
  void add(const std::string& topic, const T& s, std::int64_t recv_ns) {
    typename TypeSupportOf<T>::type& support = type_support<T>();
    T& sample = const_cast<T&>(s);  // the Fast DDS 2.9 API takes void*
    const std::uint32_t size = support.getSerializedSizeProvider(&sample)();
    if (payload_.max_size < size) payload_.reserve(size);
    payload_.length = 0;
    payload_.pos = 0;
    if (!support.serialize(&sample, &payload_)) throw std::runtime_error(std::string("cannot serialize ") + TypeSupportOf<T>::name);
    buffer_.push_back(recorder::RawSample{topic, s.seq(), static_cast<std::int64_t>(s.stamp_ns()), recv_ns,
                                          {payload_.data, payload_.data + payload_.length}, 0});
    if (buffer_.size() >= kBatch) hand_over();
  }

  /// Writes what is buffered and waits for the writer; rethrows a failure of the writer thread.
  void finish();
  std::uint64_t samples() const { return added_; }

 private:
  static constexpr std::size_t kBatch = 8192;  // samples per transaction: ~0.5 s of flight

  template <class T>
  static typename TypeSupportOf<T>::type& type_support() {
    static thread_local typename TypeSupportOf<T>::type support;
    return support;
  }
  void hand_over();
  void write_batches();

  recorder::Recording recording_;
  eprosima::fastrtps::rtps::SerializedPayload_t payload_;
  std::vector<recorder::RawSample> buffer_;
  std::uint64_t added_ = 0;
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<std::vector<recorder::RawSample>> batches_;  // guarded by mutex_
  bool closing_ = false;                                  // guarded by mutex_
  std::exception_ptr failure_;                            // guarded by mutex_
  std::thread writer_;                                    // the only user of recording_ after construction
};

}  // namespace swiftlet::inproc
