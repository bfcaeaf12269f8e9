#pragma once
// Which writer a reader follows when several publish one topic (hot standby: guidance setpoints,
// state estimates): the strongest one heard within the ownership lease, the rule of DDS
// exclusive ownership. In real time DDS already delivers only the owner's samples, so this sees
// one writer at a time; in lockstep the profiles share ownership and this makes the choice in
// sim time, at the same tick in every run. Standard library only.

#include <cstdint>
#include <map>
#include <optional>
#include <string>

namespace swiftlet {

template <class Sample>
class OwnershipArbiter {
 public:
  struct Heard {
    Sample sample;
    std::uint32_t strength = 0;
    std::int64_t t_ns = 0;  // ns, when it was received
  };

  /// lease_ns: a writer not heard for longer than this no longer owns the topic.
  explicit OwnershipArbiter(std::int64_t lease_ns) : lease_ns_(lease_ns) {}

  void offer(const std::string& writer, std::uint32_t strength, std::int64_t t_ns, const Sample& s) {
    writers_[writer] = Heard{s, strength, t_ns};
  }

  /// The owner at t_ns: the strongest writer heard within the lease (ties go to the lower name,
  /// so the choice never depends on arrival order); when none is, the one heard last, so that
  /// a staleness timeout runs from the newest sample. Empty before any sample.
  std::optional<std::string> owner(std::int64_t t_ns) const {
    std::optional<std::string> best, newest;
    for (const auto& [name, h] : writers_) {
      if (!newest || h.t_ns > writers_.at(*newest).t_ns) newest = name;
      if (t_ns - h.t_ns > lease_ns_) continue;
      if (!best || h.strength > writers_.at(*best).strength) best = name;
    }
    return best ? best : newest;
  }

  const Heard& heard(const std::string& writer) const { return writers_.at(writer); }

 private:
  std::int64_t lease_ns_;
  std::map<std::string, Heard> writers_;
};

}  // namespace swiftlet
