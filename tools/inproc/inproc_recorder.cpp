#include "tools/inproc/inproc_recorder.hpp"

#include "common/topics.hpp"

#include <type_traits>

namespace swiftlet::inproc {

InprocRecorder::InprocRecorder(const std::string& path, const std::vector<std::string>& components)
    : recording_(path, recorder::Recording::Mode::ReadWrite), payload_(1024) {
  topics::for_each([this](const auto& t) {
    using T = typename std::decay_t<decltype(t)>::type;
    if (t.recorded && !std::is_same_v<T, msg::Health>) recording_.add_topic(t.name, TypeSupportOf<T>::name);
  });
  for (const auto& c : components) recording_.add_topic(topics::health(c), TypeSupportOf<msg::Health>::name);
  buffer_.reserve(kBatch);
  writer_ = std::thread([this] { write_batches(); });
}

InprocRecorder::~InprocRecorder() {
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  cv_.notify_one();
  if (writer_.joinable()) writer_.join();
}

void InprocRecorder::hand_over() {
  added_ += buffer_.size();
  std::vector<recorder::RawSample> out;
  out.reserve(kBatch);
  out.swap(buffer_);
  {
    std::lock_guard lock(mutex_);
    if (failure_) std::rethrow_exception(failure_);
    batches_.push_back(std::move(out));
  }
  cv_.notify_one();
}

void InprocRecorder::write_batches() {
  for (;;) {
    std::vector<recorder::RawSample> out;
    {
      std::unique_lock lock(mutex_);
      cv_.wait(lock, [&] { return closing_ || !batches_.empty(); });
      if (batches_.empty()) return;
      out = std::move(batches_.front());
      batches_.pop_front();
    }
    try {
      recording_.append(out);
    } catch (...) {
      std::lock_guard lock(mutex_);
      failure_ = std::current_exception();
      batches_.clear();
      return;
    }
  }
}

void InprocRecorder::finish() {
  if (!buffer_.empty()) hand_over();
  {
    std::lock_guard lock(mutex_);
    closing_ = true;
  }
  cv_.notify_one();
  if (writer_.joinable()) writer_.join();
  if (failure_) std::rethrow_exception(failure_);
}

}  // namespace swiftlet::inproc
