#include "tools/report/csv_export.hpp"

#include "common/msg_names.hpp"

#include "common/cdr.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <stdexcept>

namespace swiftlet::report {

namespace {

// A flattened sample: column names and values side by side, so the header of a type is the names
// of any one of its rows.
struct Row {
  std::vector<std::string> names;
  std::vector<std::string> values;
  void add(const std::string& name, std::string value) {
    names.push_back(name);
    values.push_back(std::move(value));
  }
};

std::string u64(std::uint64_t x) { return std::to_string(x); }

void put(Row& r, const std::string& n, double x) { r.add(n, format_double(x)); }
void put(Row& r, const std::string& n, std::uint64_t x) { r.add(n, u64(x)); }
void put(Row& r, const std::string& n, std::uint32_t x) { r.add(n, u64(x)); }
void put(Row& r, const std::string& n, bool x) { r.add(n, x ? "1" : "0"); }
template <std::size_t N>
void put(Row& r, const std::string& n, const std::array<double, N>& a) {
  for (std::size_t i = 0; i < N; ++i) put(r, n + "_" + std::to_string(i), a[i]);
}
template <std::size_t N>
void put(Row& r, const std::string& n, const eprosima::fastrtps::fixed_string<N>& s) {
  r.add(n, s.to_string());
}


struct Context {
  bool lockstep = true;
  // Child tables by field name; null while only the header is wanted.
  std::map<std::string, std::vector<Row>>* children = nullptr;
};

void child(const Context& c, const std::string& field, std::uint64_t seq, std::uint64_t stamp_ns, std::size_t index,
           Row element) {
  if (!c.children) return;
  Row r;
  put(r, "parent_seq", seq);
  put(r, "parent_stamp_ns", stamp_ns);
  put(r, "index", std::uint64_t{index});
  r.names.insert(r.names.end(), element.names.begin(), element.names.end());
  r.values.insert(r.values.end(), element.values.begin(), element.values.end());
  (*c.children)[field].push_back(std::move(r));
}

void flatten(const msg::GroundTruth& m, Row& r, const Context&) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "p_WB", m.p_WB());
  put(r, "v_WB_W", m.v_WB_W());
  put(r, "a_WB_W", m.a_WB_W());
  put(r, "q_WB", m.q_WB());
  put(r, "w_WB_B", m.w_WB_B());
  put(r, "rotor_speed_radps", m.rotor_speed_radps());
  put(r, "on_ground", m.on_ground());
  put(r, "touchdown_speed_mps", m.touchdown_speed_mps());
}

void flatten(const msg::ImuSample& m, Row& r, const Context&) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "w_WB_B", m.w_WB_B());
  put(r, "f_B", m.f_B());
}

void flatten(const msg::MocapPose& m, Row& r, const Context&) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "origin_ns", m.origin_ns());
  put(r, "rigid_body_id", m.rigid_body_id());
  put(r, "p_WB", m.p_WB());
  put(r, "q_WB", m.q_WB());
  put(r, "tracked", m.tracked());
}

void flatten(const msg::StateEstimate& m, Row& r, const Context&) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "origin_ns", m.origin_ns());
  put(r, "p_WB", m.p_WB());
  put(r, "v_WB_W", m.v_WB_W());
  put(r, "a_WB_W", m.a_WB_W());
  put(r, "q_WB", m.q_WB());
  put(r, "w_WB_B", m.w_WB_B());
  put(r, "position_trusted", m.position_trusted());
  put(r, "mocap_age_s", m.mocap_age_s());
  put(r, "writer", m.writer());
  put(r, "strength", m.strength());
}

void flatten(const msg::AttitudeSetpoint& m, Row& r, const Context&) {
  put(r, "vehicle_id", m.vehicle_id());
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "origin_ns", m.origin_ns());
  put(r, "q_WB", m.q_WB());
  put(r, "thrust_n", m.thrust_n());
  put(r, "w_WB_B_ff", m.w_WB_B_ff());
  put(r, "source", m.source());
  put(r, "writer", m.writer());
  put(r, "strength", m.strength());
}

void flatten(const msg::GuidanceStatus& m, Row& r, const Context& c) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "origin_ns", m.origin_ns());
  put(r, "controller", m.controller());
  put(r, "writer", m.writer());
  r.add("mode", enum_name(m.mode()));
  put(r, "plan_id", m.plan_id());
  put(r, "waypoint_index", m.waypoint_index());
  put(r, "lap", m.lap());
  put(r, "flightplan_done", m.flightplan_done());
  // ' ' (no critical axis) is kept as is; a NUL would end the CSV cell early, so it becomes empty.
  r.add("saturated_axis", m.saturated_axis() == '\0' ? std::string() : std::string(1, m.saturated_axis()));
  put(r, "switch_time_s", m.switch_time_s());
  put(r, "arrival_time_s", m.arrival_time_s());
  put(r, "saturation_angle_rad", m.saturation_angle_rad());
  put(r, "lateral_angle_rad", m.lateral_angle_rad());
  put(r, "evaluations", m.evaluations());
  // Wall time of the solve: differs between identical lockstep runs.
  if (!c.lockstep) put(r, "solve_time_ns", m.solve_time_ns());
  put(r, "reason", m.reason());
}

void flatten(const msg::MotorCommand& m, Row& r, const Context&) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "origin_ns", m.origin_ns());
  put(r, "rotor_speed_radps", m.rotor_speed_radps());
  put(r, "failsafe", m.failsafe());
  put(r, "setpoint_writer", m.setpoint_writer());
}

void flatten(const msg::Flightplan& m, Row& r, const Context& c) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "plan_id", m.plan_id());
  put(r, "laps", m.laps());
  put(r, "loop_start", m.loop_start());
  put(r, "waypoints_count", std::uint64_t{m.waypoints().size()});
  for (std::size_t i = 0; i < m.waypoints().size(); ++i) {
    const auto& w = m.waypoints()[i];
    Row e;
    put(e, "p_W", w.p_W());
    put(e, "speed_mps", w.speed_mps());
    put(e, "acceptance_radius_m", w.acceptance_radius_m());
    put(e, "heading_rad", w.heading_rad());
    put(e, "controller", w.controller());
    child(c, "waypoints", m.seq(), m.stamp_ns(), i, std::move(e));
  }
}

void flatten(const msg::Health& m, Row& r, const Context& c) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "name", m.name());
  r.add("state", enum_name(m.state()));
  put(r, "detail", m.detail());
  put(r, "loops_count", std::uint64_t{m.loops().size()});
  put(r, "drops_count", std::uint64_t{m.drops().size()});
  for (std::size_t i = 0; i < m.loops().size(); ++i) {
    const auto& l = m.loops()[i];
    Row e;
    put(e, "name", l.name());
    put(e, "target_hz", l.target_hz());
    put(e, "achieved_hz", l.achieved_hz());
    put(e, "period_error_p99_us", l.period_error_p99_us());
    child(c, "loops", m.seq(), m.stamp_ns(), i, std::move(e));
  }
  for (std::size_t i = 0; i < m.drops().size(); ++i) {
    const auto& d = m.drops()[i];
    Row e;
    put(e, "topic", d.topic());
    put(e, "reason", d.reason());
    put(e, "count", d.count());
    child(c, "drops", m.seq(), m.stamp_ns(), i, std::move(e));
  }
}

void flatten(const msg::Clock& m, Row& r, const Context& c) {
  put(r, "stamp_ns", m.stamp_ns());
  put(r, "seq", m.seq());
  put(r, "counts_count", std::uint64_t{m.counts().size()});
  for (std::size_t i = 0; i < m.counts().size(); ++i) {
    Row e;
    put(e, "topic", m.counts()[i].topic());
    put(e, "published", m.counts()[i].published());
    child(c, "counts", m.seq(), m.stamp_ns(), i, std::move(e));
  }
}

// A sample with one element in every sequence, so that child tables get a header even when the
// recording has no element.
template <class T>
T header_sample() {
  return T{};
}
template <>
msg::Flightplan header_sample<msg::Flightplan>() {
  msg::Flightplan p;
  p.waypoints().resize(1);
  return p;
}
template <>
msg::Health header_sample<msg::Health>() {
  msg::Health h;
  h.loops().resize(1);
  h.drops().resize(1);
  return h;
}
template <>
msg::Clock header_sample<msg::Clock>() {
  msg::Clock k;
  k.counts().resize(1);
  return k;
}

template <class T>
void export_topic(const recorder::Recording& rec, const std::string& topic, bool lockstep, std::vector<CsvTable>& out,
                  std::uint64_t& bad) {
  const std::string stem = topic_file_stem(topic);
  std::map<std::string, std::vector<Row>> header_children;
  Row header;
  if (lockstep) header.add("recv_ns", "");
  flatten(header_sample<T>(), header, Context{lockstep, &header_children});

  CsvTable main{stem + ".csv", header.names, {}};
  std::map<std::string, std::vector<Row>> children;
  const Context c{lockstep, &children};
  rec.for_each(topic, [&](const recorder::RawSample& raw) {
    T m;
    if (!deserialize(raw.data, m)) {
      ++bad;
      return;
    }
    Row r;
    if (lockstep) put(r, "recv_ns", static_cast<std::uint64_t>(raw.recv_ns));
    flatten(m, r, c);
    main.rows.push_back(std::move(r.values));
  });
  out.push_back(std::move(main));
  for (const auto& [field, rows] : header_children) {
    CsvTable t{stem + "_" + field + ".csv", rows.front().names, {}};
    for (const auto& r : children[field]) t.rows.push_back(r.values);
    out.push_back(std::move(t));
  }
}

bool needs_quotes(const std::string& s) {
  return s.find_first_of(",\"\n\r") != std::string::npos || (!s.empty() && (s.front() == ' ' || s.back() == ' '));
}

void write_cell(std::string& out, const std::string& s) {
  if (!needs_quotes(s)) {
    out += s;
    return;
  }
  out += '"';
  for (char ch : s) {
    if (ch == '"') out += '"';
    out += ch;
  }
  out += '"';
}

}  // namespace

std::string topic_file_stem(const std::string& topic) {
  std::string s = topic;
  for (char& ch : s) {
    if (ch == '/') ch = '_';
  }
  return s;
}

std::string format_double(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[40];
  std::snprintf(buf, sizeof buf, "%.17g", x);
  return buf;
}

std::string to_csv(const CsvTable& table) {
  std::string out;
  auto line = [&](const std::vector<std::string>& cells) {
    for (std::size_t i = 0; i < cells.size(); ++i) {
      if (i) out += ',';
      write_cell(out, cells[i]);
    }
    out += '\n';
  };
  line(table.header);
  for (const auto& r : table.rows) line(r);
  return out;
}

std::vector<CsvTable> export_tables(const recorder::Recording& rec, bool lockstep, ExportResult* result) {
  std::vector<CsvTable> out;
  std::uint64_t bad = 0;
  std::vector<std::string> skipped;
  using Exporter = void (*)(const recorder::Recording&, const std::string&, bool, std::vector<CsvTable>&, std::uint64_t&);
  const std::map<std::string, Exporter> exporters = {
      {TypeSupportOf<msg::GroundTruth>::name, &export_topic<msg::GroundTruth>},
      {TypeSupportOf<msg::ImuSample>::name, &export_topic<msg::ImuSample>},
      {TypeSupportOf<msg::MocapPose>::name, &export_topic<msg::MocapPose>},
      {TypeSupportOf<msg::StateEstimate>::name, &export_topic<msg::StateEstimate>},
      {TypeSupportOf<msg::AttitudeSetpoint>::name, &export_topic<msg::AttitudeSetpoint>},
      {TypeSupportOf<msg::GuidanceStatus>::name, &export_topic<msg::GuidanceStatus>},
      {TypeSupportOf<msg::MotorCommand>::name, &export_topic<msg::MotorCommand>},
      {TypeSupportOf<msg::Flightplan>::name, &export_topic<msg::Flightplan>},
      {TypeSupportOf<msg::Health>::name, &export_topic<msg::Health>},
      {TypeSupportOf<msg::Clock>::name, &export_topic<msg::Clock>},
  };
  for (const auto& [topic, type] : rec.topics()) {
    const auto it = exporters.find(type);
    if (it == exporters.end()) {
      skipped.push_back(topic + " (" + type + ")");
      continue;
    }
    it->second(rec, topic, lockstep, out, bad);
  }
  if (result) {
    result->undecodable = bad;
    result->skipped_topics = skipped;
    result->files.clear();
    for (const auto& t : out) result->files.push_back(t.file);
  }
  return out;
}

ExportResult export_csv(const recorder::Recording& rec, const std::string& out_dir) {
  const auto meta = rec.meta();
  const auto mode = meta.find("mode");
  const bool lockstep = mode != meta.end() && mode->second == "lockstep";
  ExportResult result;
  const auto tables = export_tables(rec, lockstep, &result);
  std::error_code ec;
  std::filesystem::create_directories(out_dir, ec);
  if (ec) throw std::runtime_error(out_dir + ": cannot create the output folder: " + ec.message());
  for (const auto& t : tables) {
    const std::string path = out_dir + "/" + t.file;
    std::ofstream f(path, std::ios::binary | std::ios::trunc);
    if (!f) throw std::runtime_error(path + ": cannot write");
    f << to_csv(t);
    if (!f) throw std::runtime_error(path + ": write failed");
  }
  return result;
}

}  // namespace swiftlet::report
