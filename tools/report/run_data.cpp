#include "tools/report/run_data.hpp"
#include "common/topics.hpp"

#include "common/cdr.hpp"

namespace swiftlet::report {

bool RunData::lockstep() const {
  const auto it = meta.find("mode");
  return it != meta.end() && it->second == "lockstep";
}

namespace {
template <class T>
void read_topic(const recorder::Recording& rec, const std::string& topic, std::vector<Stamped<T>>& out,
                std::uint64_t& bad) {
  rec.for_each(topic, [&](const recorder::RawSample& r) {
    Stamped<T> s{r.stamp_ns, r.recv_ns, T{}, r.source_ns};
    if (deserialize(r.data, s.msg)) {
      out.push_back(std::move(s));
    } else {
      ++bad;
    }
  });
}
}  // namespace

RunData load_run(const recorder::Recording& rec, std::uint64_t* undecodable) {
  RunData d;
  std::uint64_t bad = 0;
  d.meta = rec.meta();
  d.events = rec.events();
  read_topic(rec, topics::kTruth, d.truth, bad);
  read_topic(rec, topics::kGuidanceStatus, d.status, bad);
  read_topic(rec, topics::kAttitudeSetpoint, d.setpoints, bad);
  read_topic(rec, topics::kState, d.estimates, bad);
  read_topic(rec, topics::kMotorCommand, d.motors, bad);
  read_topic(rec, topics::kMocapPose, d.mocap, bad);
  rec.for_each(topics::kFlightplan, [&](const recorder::RawSample& r) {
    msg::Flightplan p;
    if (deserialize(r.data, p)) {
      d.flightplans.push_back(p);
    } else {
      ++bad;
    }
  });
  for (const auto& [topic, type] : rec.topics()) {
    auto& v = d.samples[topic];
    rec.for_each(topic, [&](const recorder::RawSample& r) { v.push_back({r.seq, r.stamp_ns, r.recv_ns}); });
  }
  d.t0_ns = d.truth.empty() ? 0 : d.truth.front().stamp_ns;
  if (undecodable) *undecodable = bad;
  return d;
}

}  // namespace swiftlet::report
