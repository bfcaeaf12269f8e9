#include "tools/report/metrics.hpp"

#include "common/eigen_msg.hpp"

#include <algorithm>
#include <map>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>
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

// Every change of the estimator that the flown guidance computed from (estimate_writer of the
// followed guidance's status), after the first: a standby estimator taking over shows here.
json estimate_handover_metrics(const RunData& run, const StatusList& flown) {
  json out = json::array();
  std::string last;
  for (const auto& s : flown) {
    const std::string writer = s.msg.estimate_writer().to_string();
    if (writer.empty() || writer == last) continue;
    if (!last.empty()) out.push_back({{"from", last}, {"to", writer}, {"at_s", double(s.stamp_ns - run.t0_ns) * 1e-9}});
    last = writer;
  }
  return out;
}

// The truth position at the first truth sample at or after t_ns (the last one if none is).
json truth_position_at(const RunData& run, std::int64_t t_ns) {
  if (run.truth.empty()) return nullptr;
  auto it = std::find_if(run.truth.begin(), run.truth.end(), [&](const auto& t) { return t.stamp_ns >= t_ns; });
  const auto& p = (it == run.truth.end() ? run.truth.back() : *it).msg.p_WB();
  return json::array({p[0], p[1], p[2]});
}

// Guidance's events, per guidance: each start of a geofence hold (a status with reason
// "geofence-hold" after one without), with where the vehicle was, and each flightplan refused
// (plans_refused counting up, so that a lost status sample loses no refusal), with its rule.
json guidance_events(const RunData& run, bool holds) {
  json out = json::array();
  std::map<std::string, std::pair<bool, std::uint32_t>> last;  // writer -> (holding, plans refused)
  for (const auto& s : run.status) {
    auto& [was_holding, refused] = last[s.msg.writer().to_string()];
    const bool holding = s.msg.reason().to_string() == "geofence-hold";
    const double at_s = double(s.stamp_ns - run.t0_ns) * 1e-9;
    if (holds && holding && !was_holding) {
      out.push_back({{"writer", s.msg.writer().to_string()}, {"at_s", at_s}, {"p_m", truth_position_at(run, s.stamp_ns)},
                     {"plan_id", s.msg.plan_id()}});
    }
    if (!holds && s.msg.plans_refused() > refused) {
      out.push_back({{"writer", s.msg.writer().to_string()}, {"at_s", at_s}, {"plan_id", s.msg.refused_plan_id()},
                     {"refusal", s.msg.refusal().to_string()}});
    }
    was_holding = holding;
    refused = s.msg.plans_refused();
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

// The first ground truth at or after t, the last one after the end.
Stamped<msg::GroundTruth> truth_at(const RunData& run, std::int64_t t) {
  auto it = std::lower_bound(run.truth.begin(), run.truth.end(), t,
                             [](const auto& s, std::int64_t x) { return s.stamp_ns < x; });
  return it == run.truth.end() ? run.truth.back() : *it;
}

// The plane through a leg's target perpendicular to the leg.
struct TargetPlane {
  Eigen::Vector3d to;
  Eigen::Vector3d d;  // m, from the leg's start to its target
  bool has_plane;
  // m past the plane; 0 on a leg of no length.
  double along(const Eigen::Vector3d& p) const { return has_plane ? (p - to).dot(d.normalized()) : 0.0; }
};

// What the ground truth shows of a leg: its closest approach, m, and when it arrived.
struct LegArrival {
  double min_distance = std::numeric_limits<double>::infinity();
  std::optional<std::int64_t> arrival;
  std::string arrival_by;
  std::size_t samples = 0;
};

LegArrival arrival_on_leg(const RunData& run, const TargetPlane& plane, bool rest, std::int64_t start_ns,
                          std::int64_t leg_end, double arrival_tolerance_m) {
  LegArrival a;
  for (const auto& s : run.truth) {
    if (s.stamp_ns < start_ns) continue;
    if (s.stamp_ns > leg_end) break;
    ++a.samples;
    const Eigen::Vector3d p = to_eigen(s.msg.p_WB());
    const double distance = (p - plane.to).norm();
    a.min_distance = std::min(a.min_distance, distance);
    if (rest && !a.arrival && (distance <= arrival_tolerance_m || (plane.has_plane && plane.along(p) >= 0.0))) {
      a.arrival = s.stamp_ns;
      // On the sample that is both, "plane": it went past, and may overshoot.
      a.arrival_by = plane.has_plane && plane.along(p) >= 0.0 ? "plane" : "tolerance";
    }
  }
  return a;
}

// Why a leg has no arrival, in words.
std::string no_arrival_reason(const LegArrival& a, bool rest, double arrival_tolerance_m) {
  char closest[64];
  std::snprintf(closest, sizeof closest, "closest %.2f m", a.min_distance);
  if (a.samples == 0) return "no ground truth during the leg";
  if (rest) {
    return "not reached: never within " + format_value(arrival_tolerance_m, 2, "m") +
           " of the target or past its plane, and guidance did not count it reached (" + closest + ")";
  }
  return std::string("not reached: guidance did not count it reached before the run ended (") + closest + ")";
}

// The metrics of the i-th leg guidance flew.
json leg_metrics(const RunData& run, const msg::Flightplan& plan, const std::vector<std::pair<LegKey, std::int64_t>>& starts,
                 std::size_t i, std::optional<std::int64_t> done, const MetricParams& params) {
  const std::int64_t end_ns = run.truth.back().stamp_ns;
  const auto& [key, start_ns] = starts[i];
  const auto& wp = plan.waypoints()[key.index];
  const std::int64_t leg_end = i + 1 < starts.size() ? starts[i + 1].second : (done ? std::max(*done, end_ns) : end_ns);
  // The instant guidance counted the waypoint reached: it moved on to the next one, or
  // declared the plan done on the last.
  std::optional<std::int64_t> reached_ns;
  if (i + 1 < starts.size()) {
    reached_ns = starts[i + 1].second;
  } else if (done) {
    reached_ns = *done;
  }
  const Eigen::Vector3d to = to_eigen(wp.p_W());
  Eigen::Vector3d from;
  json from_label;
  if (i == 0) {
    from = to_eigen(truth_at(run, start_ns).msg.p_WB());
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
  const TargetPlane plane{to, d, d.norm() >= 1e-6};
  const bool rest = !(wp.speed_mps() > 0.0);
  LegArrival a = arrival_on_leg(run, plane, rest, start_ns, leg_end, params.arrival_tolerance_m);
  // A pass-through waypoint arrives when guidance counts it reached (radius or plane); a
  // rest waypoint that guidance counted reached (inside its radius, slow) without coming
  // within the tolerance or past the plane arrives then too, so that every reached
  // waypoint has a time of arrival.
  if (!a.arrival && reached_ns && a.samples > 0) {
    a.arrival = *reached_ns;
    a.arrival_by = "guidance";
  }
  double velocity_error = std::nan("");
  double overshoot = std::nan("");
  double arrival_distance = std::nan("");
  std::string no_arrival;
  if (a.arrival) {
    const auto& at = truth_at(run, *a.arrival).msg;
    velocity_error = std::abs(to_eigen(at.v_WB_W()).norm() - wp.speed_mps());
    arrival_distance = (to_eigen(at.p_WB()) - to).norm();
    // An approach that never crosses the plane has no overshoot.
    overshoot = std::max(0.0, plane.along(to_eigen(at.p_WB())));
    for (const auto& s : run.truth) {
      if (s.stamp_ns < *a.arrival) continue;
      if (s.stamp_ns > leg_end) break;
      overshoot = std::max(overshoot, plane.along(to_eigen(s.msg.p_WB())));
    }
  } else {
    no_arrival = no_arrival_reason(a, rest, params.arrival_tolerance_m);
  }
  leg["rest"] = rest;
  leg["time_of_arrival_s"] = a.arrival ? json(double(*a.arrival - start_ns) * 1e-9) : json(nullptr);
  leg["arrival_by"] = a.arrival ? json(a.arrival_by) : json(nullptr);
  leg["no_arrival"] = a.arrival ? json(nullptr) : json(no_arrival);
  leg["arrival_distance_m"] = number_or_null(arrival_distance);
  leg["overshoot_m"] = number_or_null(overshoot);
  leg["velocity_error_mps"] = number_or_null(velocity_error);
  leg["min_distance_m"] = number_or_null(a.min_distance);
  return leg;
}

// Laps: from heading for waypoint loop_start in one lap to heading for it in the next (or done).
json lap_metrics(const RunData& run, const msg::Flightplan& plan, const std::vector<std::pair<LegKey, std::int64_t>>& starts,
                 std::optional<std::int64_t> done) {
  json laps = json::array();
  std::vector<std::int64_t> lap_starts;
  for (const auto& [key, t] : starts) {
    if (key.index == plan.loop_start()) lap_starts.push_back(t);
  }
  // Only a circuit has laps: a rest-to-rest primitive (one pass, loop_start 0) has none, else
  // its take-off and manoeuvre would count as a "lap" and enter the lap-time means.
  if (!(plan.laps() > 1 || plan.loop_start() > 0)) return laps;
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
    laps.push_back(lap);
  }
  return laps;
}

// The run's own keys: from the meta table, and the sim time the ground truth spans.
void add_run_keys(json& m, const RunData& run) {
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
  // "inproc": no DDS was involved (launch --inproc); recordings older than the key were all DDS.
  m["transport"] = meta("transport", "dds");
  m["secured"] = meta("secured", "false") == "true";
  // The flight alone, from the launcher's first step to its last: no start-up, discovery or
  // shutdown, so stepping_sim_s / stepping_wall_s is the lockstep real-time factor.
  m["stepping_wall_s"] = parse_number<double>(meta("stepping_wall_s", "0"));
  m["stepping_sim_s"] = parse_number<double>(meta("stepping_sim_s", "0"));
  m["sim_time_s"] = run.truth.size() > 1 ? double(run.truth.back().stamp_ns - run.truth.front().stamp_ns) * 1e-9 : 0.0;
}

// us from a command's origin_ns to its receipt, in real-time runs only.
json e2e_latency(const RunData& run) {
  std::vector<double> e2e;
  if (!run.lockstep()) {
    for (const auto& s : run.motors) {
      if (s.msg.origin_ns() > 0) e2e.push_back(double(s.recv_ns - static_cast<std::int64_t>(s.msg.origin_ns())) * 1e-3);
    }
  }
  return percentiles(e2e);
}

// us from the mocap server's send of a NatNet frame to the publication of its mocap/pose, in
// real-time runs whose ingest shares the server's clock (MocapPose.sent_ns set).
json natnet_hop_latency(const RunData& run) {
  std::vector<double> hop;
  if (!run.lockstep()) {
    for (const auto& s : run.mocap) {
      if (s.msg.sent_ns() > 0 && s.source_ns > 0) {
        hop.push_back(double(s.source_ns - static_cast<std::int64_t>(s.msg.sent_ns())) * 1e-3);
      }
    }
  }
  return percentiles(hop);
}

double max_touchdown_speed(const RunData& run) {
  double max_touchdown = 0.0;
  for (const auto& s : run.truth) {
    if (std::isfinite(s.msg.touchdown_speed_mps())) max_touchdown = std::max(max_touchdown, s.msg.touchdown_speed_mps());
  }
  return max_touchdown;
}

}  // namespace

json compute_metrics(const RunData& run, const MetricParams& params) {
  json m;
  add_run_keys(m, run);
  m["metric_params"] = {{"arrival_tolerance_m", params.arrival_tolerance_m}};
  m["legs"] = json::array();
  m["laps"] = json::array();
  m["no_legs"] = run.flightplans.empty() ? "no flightplan in the recording"
                 : run.truth.empty()     ? "no ground truth (sim/truth) in the recording"
                 : run.status.empty()    ? "no guidance/status in the recording"
                                         : "";
  const auto owners = owner_changes(run);
  const StatusList status = owned_status(run, owners);

  if (!run.flightplans.empty() && !run.truth.empty()) {
    const msg::Flightplan& plan = run.flightplans.front();
    m["plan"] = {{"laps", plan.laps()}, {"loop_start", plan.loop_start()}, {"waypoints", plan.waypoints().size()}};
    const auto starts = leg_starts(status, plan.plan_id());
    const auto done = done_time(status, plan.plan_id());
    for (std::size_t i = 0; i < starts.size(); ++i) {
      if (starts[i].first.index >= plan.waypoints().size()) continue;
      m["legs"].push_back(leg_metrics(run, plan, starts, i, done, params));
    }
    if (m["legs"].empty() && m["no_legs"] == "") m["no_legs"] = "guidance/status never reported flying plan " + std::to_string(plan.plan_id());
    m["laps"] = lap_metrics(run, plan, starts, done);
  }

  m["handovers"] = handover_metrics(run, owners);
  m["estimate_handovers"] = estimate_handover_metrics(run, status);
  m["geofence_holds"] = guidance_events(run, true);
  m["flightplan_refusals"] = guidance_events(run, false);
  m["topics"] = topic_metrics(run);
  m["e2e_latency_us"] = e2e_latency(run);
  m["natnet_hop_us"] = natnet_hop_latency(run);
  m["max_touchdown_speed_mps"] = max_touchdown_speed(run);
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

std::string format_value(const json& v, int digits, const std::string& unit) {
  if (!v.is_number()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v.get<double>());
  return unit.empty() ? std::string(buf) : std::string(buf) + " " + unit;
}

std::string display_path(const std::string& path) {
  namespace fs = std::filesystem;
  const fs::path p = fs::path(path).lexically_normal();
  std::error_code ec;
  const fs::path abs = fs::absolute(p, ec);
  if (ec) return p.string();
  const fs::path rel = abs.lexically_normal().lexically_relative(fs::current_path(ec));
  if (!ec && !rel.empty() && *rel.begin() != "..") return rel.string();
  return abs.lexically_normal().string();
}

namespace {

json field(const json& o, const char* key) { return o.is_object() && o.contains(key) ? o[key] : json(); }

std::string text_or(const json& v, const std::string& fallback) { return v.is_string() ? v.get<std::string>() : fallback; }

// ", optimum a 1.41 s (x0.90), b 1.50 s (x0.85)" for the summary lines; "" without references.
std::string optimum_text(const json& item) {
  const std::string text = optimum_summary(item);
  return text.empty() ? "" : ", optimum " + text;
}

std::string leg_line(const json& leg) {
  std::ostringstream out;
  const json from = field(leg, "from");
  out << "  leg " << (from.is_string() ? from.get<std::string>() : from.dump()) << " -> " << field(leg, "to").dump();
  if (field(leg, "lap").is_number() && field(leg, "lap").get<int>() > 0) out << " (lap " << field(leg, "lap").dump() << ")";
  out << ": ";
  const json toa = field(leg, "time_of_arrival_s");
  if (!toa.is_number()) {
    out << "arrival - (" << text_or(field(leg, "no_arrival"), "no reason recorded") << ")";
    return out.str() + "\n";
  }
  const std::string by = text_or(field(leg, "arrival_by"), "");
  out << "arrival " << format_value(toa, 2, "s");
  if (by == "tolerance") out << " (within tolerance)";
  if (by == "plane") out << " (crossed the plane)";
  if (by == "guidance") out << " (reached, " << format_value(field(leg, "arrival_distance_m"), 2, "m") << " off)";
  out << ", overshoot " << format_value(field(leg, "overshoot_m"), 2, "m") << ", velocity error "
      << format_value(field(leg, "velocity_error_mps"), 2, "m/s") << ", closest "
      << format_value(field(leg, "min_distance_m"), 2, "m") << optimum_text(leg);
  return out.str() + "\n";
}

}  // namespace

std::string format_summary(const json& m) {
  std::ostringstream out;
  out << text_or(field(m, "outcome"), "unknown");
  const std::string detail = text_or(field(m, "outcome_detail"), "");
  if (!detail.empty()) out << " (" << detail << ")";
  out << ", sim " << format_value(field(m, "sim_time_s"), 2, "s") << " in " << format_value(field(m, "wall_time_s"), 2, "s")
      << " wall\n";
  const json legs = field(m, "legs");
  if (!legs.is_array() || legs.empty()) {
    out << "  no legs: " << text_or(field(m, "no_legs"), "none recorded") << "\n";
    return out.str();
  }
  const json laps = field(m, "laps");
  const std::size_t loop_start = field(field(m, "plan"), "loop_start").is_number()
                                     ? field(field(m, "plan"), "loop_start").get<std::size_t>()
                                     : 0;
  std::uint64_t last_lap = 0;
  for (const auto& l : legs) {
    if (field(l, "lap").is_number_unsigned()) last_lap = std::max(last_lap, field(l, "lap").get<std::uint64_t>());
  }
  const bool circuit = (laps.is_array() && !laps.empty()) || last_lap > 0;
  if (!circuit) {
    for (const auto& l : legs) out << leg_line(l);
    return out.str();
  }
  // A circuit: the legs flown once, the lap table, the legs of the last lap, and what is
  // missing among the legs in between.
  std::size_t hidden = 0, hidden_without = 0;
  std::string last_lap_lines;
  for (const auto& l : legs) {
    const std::uint64_t lap = field(l, "lap").is_number_unsigned() ? field(l, "lap").get<std::uint64_t>() : 0;
    const bool once = lap == 0 && field(l, "to").is_number_unsigned() && field(l, "to").get<std::size_t>() < loop_start;
    if (once) {
      out << leg_line(l);
    } else if (lap == last_lap) {
      last_lap_lines += leg_line(l);
    } else {
      ++hidden;
      if (!field(l, "time_of_arrival_s").is_number()) ++hidden_without;
    }
  }
  if (laps.is_array() && !laps.empty()) {
    out << "  lap  time     closest approach per waypoint\n";
    for (const auto& l : laps) {
      char head[64];
      std::snprintf(head, sizeof head, "  %-4s %-8s ", field(l, "lap").dump().c_str(),
                    format_value(field(l, "lap_time_s"), 2, "s").c_str());
      out << head;
      const json mins = field(l, "min_distance_m");
      std::string list;
      if (mins.is_array()) {
        for (const auto& d : mins) list += (list.empty() ? "" : " ") + format_value(d, 2, "");
      }
      out << list << " m" << optimum_text(l) << "\n";
    }
  } else {
    out << "  no finished lap\n";
  }
  out << "  last lap (" << last_lap << "):\n" << last_lap_lines;
  if (hidden > 0) {
    out << "  " << hidden << " legs of earlier laps in metrics.json";
    if (hidden_without) {
      out << ", " << hidden_without << " of them without arrival";
    } else {
      out << ", every one with an arrival";
    }
    out << "\n";
  }
  return out.str();
}

std::string optimum_summary(const json& item) {
  const json o = item.is_object() && item.contains("optimal") ? item["optimal"] : json();
  if (!o.is_object()) return "";
  std::string text;
  for (const auto& [level, tag] : {std::pair<const char*, const char*>{"point-mass", "a"}, {"rigid-body", "b"}}) {
    const json e = o.contains(level) ? o[level] : json();
    if (!e.is_object()) continue;
    const json t = e.contains("time_s") ? e["time_s"] : json(), r = e.contains("ratio") ? e["ratio"] : json();
    text += (text.empty() ? "" : ", ") + std::string(tag) + " " + format_value(t, 2, "s");
    if (r.is_number()) text += " (x" + format_value(r, 2, "") + ")";
    if (!t.is_number()) text += " (" + (e.contains("status") && e["status"].is_string() ? e["status"].get<std::string>() : std::string("no status")) + ")";
  }
  return text;
}

}  // namespace swiftlet::report
