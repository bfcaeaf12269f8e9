#include "tools/report/metrics.hpp"

#include "common/eigen_msg.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <type_traits>

namespace swiftlet::report {

namespace {

using nlohmann::json;

json number_or_null(double x) { return std::isfinite(x) ? json(x) : json(nullptr); }

template <class T>
json parse_number(const std::string& text) {
  try {
    std::size_t used = 0;
    const T v = std::is_floating_point_v<T> ? T(std::stod(text, &used)) : T(std::stoull(text, &used));
    return used == text.size() ? json(v) : json(nullptr);
  } catch (const std::exception&) {
    return nullptr;
  }
}

json percentiles(std::vector<double> v) {
  if (v.empty()) return nullptr;
  std::sort(v.begin(), v.end());
  auto at = [&](double q) { return v[std::min(v.size() - 1, static_cast<std::size_t>(std::ceil(q * double(v.size()))) - 1)]; };
  return json{{"p50", at(0.5)}, {"p99", at(0.99)}, {"max", v.back()}};
}

struct LegKey {
  std::uint32_t lap;
  std::uint32_t index;
};

using StatusList = std::vector<Stamped<msg::GuidanceStatus>>;

// When the setpoint writer the attitude loop follows (MotorCommand.setpoint_writer) changes,
// the first included: (stamp of the first command that follows it, writer).
using OwnerChanges = std::vector<std::pair<std::int64_t, std::string>>;
OwnerChanges owner_changes(const RunData& run) {
  OwnerChanges out;
  for (const auto& c : run.motors) {
    const std::string writer = c.msg.setpoint_writer().to_string();
    if (!writer.empty() && (out.empty() || out.back().second != writer)) out.emplace_back(c.stamp_ns, writer);
  }
  return out;
}

// With a hot standby two guidance processes report progress; what was flown is the status of
// the one the attitude loop followed at the time.
StatusList owned_status(const RunData& run, const OwnerChanges& owners) {
  StatusList out;
  auto next = owners.begin();
  std::string owner;
  for (const auto& s : run.status) {
    for (; next != owners.end() && next->first <= s.stamp_ns; ++next) owner = next->second;
    if (owner.empty() || s.msg.writer().size() == 0 || s.msg.writer().to_string() == owner) out.push_back(s);
  }
  return out;
}

// Every change of owner after the first. gap_ms: from the old owner's last setpoint to the first
// command that follows the new one (the longest time without a setpoint from any owner);
// altitude_loss_m: the most the vehicle sank below its height at that last setpoint, within
// handover_window_s of the change.
json handover_metrics(const RunData& run, const OwnerChanges& owners) {
  constexpr double handover_window_s = 1.0;
  json out = json::array();
  for (std::size_t i = 1; i < owners.size(); ++i) {
    const auto& [at_ns, writer] = owners[i];
    const std::string& from = owners[i - 1].second;
    std::int64_t last_ns = -1;
    for (const auto& s : run.setpoints) {
      if (s.msg.writer().to_string() == from && s.stamp_ns <= at_ns) last_ns = std::max(last_ns, s.stamp_ns);
    }
    json h;
    h["from"] = from;
    h["to"] = writer;
    h["at_s"] = double(at_ns - run.t0_ns) * 1e-9;
    h["gap_ms"] = last_ns >= 0 ? json(double(at_ns - last_ns) * 1e-6) : json(nullptr);
    double z0 = std::nan(""), z_max = -std::numeric_limits<double>::infinity();
    const std::int64_t window_end = at_ns + static_cast<std::int64_t>(handover_window_s * 1e9);
    for (const auto& t : run.truth) {
      if (t.stamp_ns < last_ns) continue;
      if (t.stamp_ns > window_end) break;
      if (std::isnan(z0)) z0 = t.msg.p_WB()[2];
      z_max = std::max(z_max, t.msg.p_WB()[2]);  // NED: down is +z
    }
    h["altitude_loss_m"] = std::isnan(z0) ? json(nullptr) : json(std::max(0.0, z_max - z0));
    out.push_back(h);
  }
  return out;
}

// First status time at which guidance flew each (lap, waypoint) of the plan.
std::vector<std::pair<LegKey, std::int64_t>> leg_starts(const StatusList& status, std::uint32_t plan_id) {
  std::vector<std::pair<LegKey, std::int64_t>> out;
  for (const auto& s : status) {
    if (s.msg.plan_id() != plan_id) continue;
    const LegKey k{s.msg.lap(), s.msg.waypoint_index()};
    if (out.empty() || out.back().first.lap != k.lap || out.back().first.index != k.index) out.push_back({k, s.stamp_ns});
  }
  return out;
}

std::optional<std::int64_t> done_time(const StatusList& status, std::uint32_t plan_id) {
  for (const auto& s : status) {
    if (s.msg.plan_id() == plan_id && s.msg.flightplan_done()) return s.stamp_ns;
  }
  return std::nullopt;
}

json topic_metrics(const RunData& run) {
  json topics = json::object();
  for (const auto& [topic, samples] : run.samples) {
    json t;
    t["count"] = samples.size();
    std::uint64_t lost = 0;
    std::vector<double> latency_us;
    for (std::size_t i = 0; i < samples.size(); ++i) {
      if (i > 0 && samples[i].seq > samples[i - 1].seq + 1) lost += samples[i].seq - samples[i - 1].seq - 1;
      latency_us.push_back(double(samples[i].recv_ns - samples[i].stamp_ns) * 1e-3);
    }
    double rate = 0.0;
    if (samples.size() > 1) {
      const double span_s = double(samples.back().stamp_ns - samples.front().stamp_ns) * 1e-9;
      rate = span_s > 0.0 ? double(samples.size() - 1) / span_s : 0.0;
    }
    t["rate_hz"] = rate;
    t["lost"] = lost;
    t["latency_us"] = percentiles(latency_us);
    topics[topic] = t;
  }
  return topics;
}

}  // namespace

json compute_metrics(const RunData& run) {
  json m;
  auto meta = [&](const char* key, const char* fallback) {
    const auto it = run.meta.find(key);
    return it == run.meta.end() ? std::string(fallback) : it->second;
  };
  m["scenario"] = meta("scenario", "");
  m["outcome"] = meta("outcome", "unknown");
  m["outcome_detail"] = meta("outcome_detail", "");
  m["controller"] = meta("controller", "");
  m["mode"] = meta("mode", "");
  // The meta table is text; a value that is no number (a hand-edited recording) becomes null
  // rather than an exception out of every report.
  m["seed"] = parse_number<std::uint64_t>(meta("seed", "0"));
  m["wall_time_s"] = parse_number<double>(meta("wall_time_s", "0"));
  m["deployment"] = meta("deployment", "processes");
  // The flight alone, from the launcher's first step to its last: no start-up, discovery or
  // shutdown, so stepping_sim_s / stepping_wall_s is the lockstep real-time factor.
  m["stepping_wall_s"] = parse_number<double>(meta("stepping_wall_s", "0"));
  m["stepping_sim_s"] = parse_number<double>(meta("stepping_sim_s", "0"));
  m["sim_time_s"] = run.truth.size() > 1 ? double(run.truth.back().stamp_ns - run.truth.front().stamp_ns) * 1e-9 : 0.0;
  m["legs"] = json::array();
  m["laps"] = json::array();
  const auto owners = owner_changes(run);

  if (!run.flightplans.empty() && !run.truth.empty()) {
    const msg::Flightplan& plan = run.flightplans.front();
    const StatusList status = owned_status(run, owners);
    const auto starts = leg_starts(status, plan.plan_id());
    const auto done = done_time(status, plan.plan_id());
    const std::int64_t end_ns = run.truth.back().stamp_ns;
    auto truth_at = [&](std::int64_t t) {
      auto it = std::lower_bound(run.truth.begin(), run.truth.end(), t,
                                 [](const auto& s, std::int64_t x) { return s.stamp_ns < x; });
      return it == run.truth.end() ? run.truth.back() : *it;
    };
    for (std::size_t i = 0; i < starts.size(); ++i) {
      const auto& [key, start_ns] = starts[i];
      if (key.index >= plan.waypoints().size()) continue;
      const auto& wp = plan.waypoints()[key.index];
      const std::int64_t leg_end = i + 1 < starts.size() ? starts[i + 1].second : (done ? std::max(*done, end_ns) : end_ns);
      const Eigen::Vector3d to = to_eigen(wp.p_W());
      Eigen::Vector3d from;
      json from_label;
      if (i == 0) {
        from = to_eigen(truth_at(start_ns).msg.p_WB());
        from_label = "start";
      } else {
        const auto& prev = plan.waypoints()[starts[i - 1].first.index];
        from = to_eigen(prev.p_W());
        from_label = starts[i - 1].first.index;
      }
      json leg;
      leg["from"] = from_label;
      leg["to"] = key.index;
      leg["lap"] = key.lap;
      leg["start_s"] = double(start_ns - run.t0_ns) * 1e-9;
      leg["length_m"] = (to - from).norm();
      const Eigen::Vector3d d = to - from;
      double min_distance = std::numeric_limits<double>::infinity();
      std::optional<std::int64_t> arrival;
      double velocity_error = std::nan("");
      double overshoot = 0.0;
      for (const auto& s : run.truth) {
        if (s.stamp_ns < start_ns) continue;
        if (s.stamp_ns > leg_end) break;
        const Eigen::Vector3d p = to_eigen(s.msg.p_WB());
        min_distance = std::min(min_distance, (p - to).norm());
        if (d.norm() < 1e-6) continue;
        const double along = (p - to).dot(d.normalized());
        if (!arrival && along >= 0.0) {
          arrival = s.stamp_ns;
          velocity_error = std::abs(to_eigen(s.msg.v_WB_W()).norm() - wp.speed_mps());
        }
        if (arrival) overshoot = std::max(overshoot, along);
      }
      leg["time_of_arrival_s"] = arrival ? json(double(*arrival - start_ns) * 1e-9) : json(nullptr);
      leg["overshoot_m"] = arrival ? json(overshoot) : json(nullptr);
      leg["velocity_error_mps"] = number_or_null(velocity_error);
      leg["min_distance_m"] = number_or_null(min_distance);
      m["legs"].push_back(leg);
    }

    // Laps: from heading for waypoint loop_start in one lap to heading for it in the next (or done).
    std::vector<std::int64_t> lap_starts;
    for (const auto& [key, t] : starts) {
      if (key.index == plan.loop_start()) lap_starts.push_back(t);
    }
    // Only a circuit has laps: a rest-to-rest primitive (one pass, loop_start 0) has none, else
    // its take-off and manoeuvre would count as a "lap" and enter the lap-time means.
    if (plan.laps() > 1 || plan.loop_start() > 0) {
      for (std::size_t k = 0; k < lap_starts.size(); ++k) {
        const bool last = k + 1 == lap_starts.size();
        if (last && !done) break;  // an unfinished lap has no time
        const std::int64_t a = lap_starts[k];
        const std::int64_t b = last ? *done : lap_starts[k + 1];
        json lap;
        lap["lap"] = k;
        lap["lap_time_s"] = double(b - a) * 1e-9;
        json mins = json::array();
        for (std::size_t w = plan.loop_start(); w < plan.waypoints().size(); ++w) {
          const auto& wp = plan.waypoints()[w];
          double best = std::numeric_limits<double>::infinity();
          for (const auto& s : run.truth) {
            if (s.stamp_ns < a) continue;
            if (s.stamp_ns > b) break;
            best = std::min(best, (to_eigen(s.msg.p_WB()) - to_eigen(wp.p_W())).norm());
          }
          mins.push_back(number_or_null(best));
        }
        lap["min_distance_m"] = mins;
        m["laps"].push_back(lap);
      }
    }
  }

  m["handovers"] = handover_metrics(run, owners);
  m["topics"] = topic_metrics(run);
  std::vector<double> e2e;
  if (!run.lockstep()) {
    for (const auto& s : run.motors) {
      if (s.msg.origin_ns() > 0) e2e.push_back(double(s.recv_ns - static_cast<std::int64_t>(s.msg.origin_ns())) * 1e-3);
    }
  }
  m["e2e_latency_us"] = percentiles(e2e);
  double max_touchdown = 0.0;
  for (const auto& s : run.truth) {
    if (std::isfinite(s.msg.touchdown_speed_mps())) max_touchdown = std::max(max_touchdown, s.msg.touchdown_speed_mps());
  }
  m["max_touchdown_speed_mps"] = max_touchdown;
  m["final_position_m"] = run.truth.empty() ? json(nullptr) : json(run.truth.back().msg.p_WB());
  return m;
}

json metric_at(const json& metrics, const std::string& path) {
  const json* cur = &metrics;
  std::size_t i = 0;
  while (i < path.size()) {
    std::size_t j = path.find_first_of(".[", i);
    const std::string key = path.substr(i, j == std::string::npos ? std::string::npos : j - i);
    if (!key.empty()) {
      // "count" is the spelling launch/scenario.hpp documents for the same thing.
      if ((key == "length" || key == "count") && cur->is_array()) return json(cur->size());
      if (!cur->is_object() || !cur->contains(key)) return nullptr;
      cur = &(*cur)[key];
    }
    if (j == std::string::npos) break;
    if (path[j] == '[') {
      const std::size_t close = path.find(']', j);
      if (close == std::string::npos) return nullptr;
      const std::string idx = path.substr(j + 1, close - j - 1);
      long k = 0;
      try {
        std::size_t used = 0;
        k = std::stol(idx, &used);
        if (used != idx.size()) return nullptr;  // "1x" is no index
      } catch (const std::exception&) {
        return nullptr;
      }
      if (!cur->is_array()) return nullptr;
      if (k < 0) k += static_cast<long>(cur->size());
      if (k < 0 || static_cast<std::size_t>(k) >= cur->size()) return nullptr;
      cur = &(*cur)[static_cast<std::size_t>(k)];
      i = close + 1;
      if (i < path.size() && path[i] == '.') ++i;
    } else {
      i = j + 1;
    }
  }
  return *cur;
}

}  // namespace swiftlet::report
