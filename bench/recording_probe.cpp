// Reads what bench/run needs from a run's recording.sqlite and prints it as JSON:
//   health: per "<name>/health" topic, the last Health report (state and each loop's target and
//           achieved rate and p99 period error, with the median and worst p99 over every
//           report's window but the first) and how many reports there were;
//   truth:  count and first/last stamp_ns and recv_ns of sim/truth (sim time span of the run);
//   topics: sample count per topic;
//   e2e:    mocap-to-motor-command latency split at the recorder's arrival of the mocap sample:
//           "age_us" (every motor command: recv - origin_ns, what metrics.json reports),
//           "first_use_us" (the first motor command carrying each origin: recv - origin_ns) and
//           "software_us" (that first motor command's recv minus the recorder's recv of the mocap
//           sample itself: the pipeline estimator -> guidance -> attitude without the simulated
//           mocap link latency) and "written_us" (the same span between the two writes: the
//           motor command's DDS source time minus the mocap sample's, so neither of the
//           recorder's own hops is in it; the aim figure). Real-time runs only (recv_ns is the
//           system clock there).
//
//   recording_probe DIR/recording.sqlite

#include "common/cdr.hpp"
#include "common/topics.hpp"
#include "common/messages.hpp"
#include "components/recorder/recording.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <map>
#include <unordered_map>
#include <string>

using namespace swiftlet;

namespace {
nlohmann::json percentiles(std::vector<double> v) {
  if (v.empty()) return {{"count", 0}};
  std::sort(v.begin(), v.end());
  auto at = [&](double p) { return v[std::min(v.size() - 1, std::size_t(p * double(v.size() - 1) + 0.5))]; };
  return {{"count", v.size()}, {"p50", at(0.5)}, {"p99", at(0.99)}, {"max", v.back()}, {"min", v.front()}};
}
}  // namespace

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: recording_probe RECORDING.sqlite\n";
    return 2;
  }
  try {
    const recorder::Recording rec(argv[1], recorder::Recording::Mode::ReadOnly);
    nlohmann::json out = {{"health", nlohmann::json::object()}, {"topics", nlohmann::json::object()}};
    const std::string suffix = "/health";
    for (const auto& [topic, type] : rec.topics()) {
      out["topics"][topic] = rec.count(topic);
      if (topic.size() <= suffix.size() || topic.compare(topic.size() - suffix.size(), suffix.size(), suffix) != 0) {
        continue;
      }
      msg::Health last;
      std::int64_t last_stamp = 0;
      std::uint64_t n = 0, bad = 0;
      std::map<std::string, std::vector<double>> windows;  // loop -> p99 period error of each report's window
      rec.for_each(topic, [&](const recorder::RawSample& s) {
        msg::Health h;
        if (!deserialize(s.data, h)) {
          ++bad;
          return;
        }
        ++n;
        last = h;
        last_stamp = s.stamp_ns;
        for (const auto& l : h.loops()) windows[std::string(l.name().c_str())].push_back(l.period_error_p99_us());
      });
      nlohmann::json loops = nlohmann::json::array();
      for (const auto& l : last.loops()) {
        const std::string name = l.name().c_str();
        // Each Health report covers the window since the one before (about 0.5 s): the median
        // window is the run's typical p99, the worst window its tail.
        std::vector<double> w = windows[name];
        if (w.size() > 1) w.erase(w.begin());  // the first window includes start-up
        std::sort(w.begin(), w.end());
        loops.push_back({{"name", name},
                         {"target_hz", l.target_hz()},
                         {"achieved_hz", l.achieved_hz()},
                         {"period_error_p99_us", l.period_error_p99_us()},
                         {"window_p99_median_us", w.empty() ? 0.0 : w[w.size() / 2]},
                         {"window_p99_worst_us", w.empty() ? 0.0 : w.back()},
                         {"windows", w.size()}});
      }
      out["health"][topic.substr(0, topic.size() - suffix.size())] = {
          {"reports", n}, {"undecodable", bad}, {"state", int(last.state())}, {"detail", std::string(last.detail().c_str())},
          {"stamp_ns", last_stamp}, {"loops", loops}};
    }
    nlohmann::json truth = {{"count", 0}};
    std::uint64_t n = 0;
    std::int64_t fs = 0, ls = 0, fr = 0, lr = 0;
    rec.for_each(topics::kTruth, [&](const recorder::RawSample& s) {
      if (n == 0) {
        fs = s.stamp_ns;
        fr = s.recv_ns;
      }
      ls = s.stamp_ns;
      lr = s.recv_ns;
      ++n;
    });
    if (n > 0) {
      truth = {{"count", n}, {"first_stamp_ns", fs}, {"last_stamp_ns", ls}, {"first_recv_ns", fr}, {"last_recv_ns", lr}};
    }
    out["truth"] = truth;
    std::unordered_map<std::uint64_t, std::int64_t> mocap_recv;    // mocap stamp -> recorder arrival
    std::unordered_map<std::uint64_t, std::int64_t> mocap_source;  // mocap stamp -> its write()
    rec.for_each(topics::kMocapPose, [&](const recorder::RawSample& s) {
      mocap_recv.emplace(std::uint64_t(s.stamp_ns), s.recv_ns);
      if (s.source_ns > 0) mocap_source.emplace(std::uint64_t(s.stamp_ns), s.source_ns);
    });
    std::vector<double> age, first_use, software, written;
    std::unordered_map<std::uint64_t, bool> seen;
    rec.for_each(topics::kMotorCommand, [&](const recorder::RawSample& s) {
      msg::MotorCommand m;
      if (!deserialize(s.data, m) || m.origin_ns() == 0) return;
      const double a = double(s.recv_ns - std::int64_t(m.origin_ns())) * 1e-3;
      age.push_back(a);
      if (seen.emplace(m.origin_ns(), true).second) {
        first_use.push_back(a);
        const auto it = mocap_recv.find(m.origin_ns());
        if (it != mocap_recv.end()) software.push_back(double(s.recv_ns - it->second) * 1e-3);
        const auto src = mocap_source.find(m.origin_ns());
        if (src != mocap_source.end() && s.source_ns > 0) written.push_back(double(s.source_ns - src->second) * 1e-3);
      }
    });
    out["e2e"] = {{"age_us", percentiles(age)}, {"first_use_us", percentiles(first_use)},
                  {"software_us", percentiles(software)}, {"written_us", percentiles(written)}};
    // Where the written span goes: the first estimate and the first setpoint that carry each
    // mocap sample's origin, between the writes.
    auto first_written = [&](const std::string& topic, auto msg_tag) {
      std::unordered_map<std::uint64_t, std::int64_t> first;  // origin -> first write
      rec.for_each(topic, [&](const recorder::RawSample& s) {
        decltype(msg_tag) m;
        if (s.source_ns > 0 && deserialize(s.data, m) && m.origin_ns() > 0) first.emplace(m.origin_ns(), s.source_ns);
      });
      return first;
    };
    const auto est_first = first_written(topics::kState, msg::StateEstimate{});
    const auto sp_first = first_written(topics::kAttitudeSetpoint, msg::AttitudeSetpoint{});
    // Every command's write per origin: the first command carrying an origin may come from the
    // estimate (attitude reads its attitude) before the setpoint made from it; the stage counts
    // from the setpoint to the first command after it.
    std::unordered_map<std::uint64_t, std::vector<std::int64_t>> cmd_writes;
    rec.for_each(topics::kMotorCommand, [&](const recorder::RawSample& s) {
      msg::MotorCommand m;
      if (s.source_ns > 0 && deserialize(s.data, m) && m.origin_ns() > 0) cmd_writes[m.origin_ns()].push_back(s.source_ns);
    });
    std::vector<double> to_estimate, to_setpoint, to_command;
    for (const auto& [origin, mocap_ns] : mocap_source) {
      const auto e = est_first.find(origin);
      if (e == est_first.end()) continue;
      to_estimate.push_back(double(e->second - mocap_ns) * 1e-3);
      const auto sp = sp_first.find(origin);
      if (sp == sp_first.end()) continue;
      to_setpoint.push_back(double(sp->second - e->second) * 1e-3);
      const auto c = cmd_writes.find(origin);
      if (c == cmd_writes.end()) continue;
      const auto after = std::find_if(c->second.begin(), c->second.end(), [&](std::int64_t w) { return w >= sp->second; });
      if (after != c->second.end()) to_command.push_back(double(*after - sp->second) * 1e-3);
    }
    out["e2e"]["stages_us"] = {{"mocap_to_estimate", percentiles(to_estimate)},
                               {"estimate_to_setpoint", percentiles(to_setpoint)},
                               {"setpoint_to_command", percentiles(to_command)}};
    out["meta"] = rec.meta();
    std::cout << out.dump(2) << "\n";
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "recording_probe: " << e.what() << "\n";
    return 1;
  }
}
