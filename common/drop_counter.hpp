#pragma once
// The count of dropped input, by topic and reason, that Health reports. Counts only: it never
// logs and never decides what is dropped.
#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

namespace swiftlet {

/// Counts dropped input samples by (topic, reason). Thread-safe: DDS listener threads and loops
/// both count.
class DropCounter {
 public:
  struct Entry {
    std::string topic;
    std::string reason;
    std::uint64_t count;
  };

  void add(const std::string& topic, const std::string& reason, std::uint64_t n = 1) {
    std::lock_guard lock(mutex_);
    counts_[{topic, reason}] += n;
  }

  std::uint64_t count(const std::string& topic, const std::string& reason) const {
    std::lock_guard lock(mutex_);
    const auto it = counts_.find({topic, reason});
    return it == counts_.end() ? 0 : it->second;
  }

  std::uint64_t total() const {
    std::lock_guard lock(mutex_);
    std::uint64_t n = 0;
    for (const auto& [key, c] : counts_) n += c;
    return n;
  }

  std::vector<Entry> entries() const {
    std::lock_guard lock(mutex_);
    std::vector<Entry> out;
    for (const auto& [key, c] : counts_) out.push_back({key.first, key.second, c});
    return out;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::pair<std::string, std::string>, std::uint64_t> counts_;
};

}  // namespace swiftlet
