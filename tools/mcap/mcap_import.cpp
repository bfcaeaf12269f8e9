#include "tools/mcap/mcap_import.hpp"
#include "common/topics.hpp"

#include "common/cdr.hpp"
#include "components/recorder/recording.hpp"
#include "tools/mcap/mcap_reader.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>

namespace swiftlet::mcap {

namespace fs = std::filesystem;

namespace {

template <class... Ts>
struct Types {};
using ImportTypes = Types<msg::GroundTruth, msg::ImuSample, msg::MocapPose, msg::StateEstimate, msg::AttitudeSetpoint,
                          msg::GuidanceStatus, msg::MotorCommand, msg::Flightplan, msg::Health, msg::Clock, msg::StepDone,
                          msg::ParamRequest, msg::ParamReply>;

template <class... Ts>
bool known(const std::string& type, Types<Ts...>) {
  return ((type == TypeSupportOf<Ts>::name) || ...);
}

// Decodes data as type; false when it is not one. seq and stamp_ns from the sample.
template <class T, class... Rest>
bool keys_of(const std::string& type, const std::vector<unsigned char>& data, std::uint64_t& seq, std::uint64_t& stamp,
             Types<T, Rest...>) {
  if (type == TypeSupportOf<T>::name) {
    T m;
    if (!deserialize(data, m)) return false;
    seq = m.seq();
    stamp = m.stamp_ns();
    return true;
  }
  if constexpr (sizeof...(Rest) > 0) {
    return keys_of(type, data, seq, stamp, Types<Rest...>{});
  } else {
    return false;
  }
}

struct PendingEvent {
  std::uint64_t log_time;
  std::string kind, detail;
};

struct Target {
  std::string topic, type;  // type empty: not imported
};

// What the file's records become while it is read.
struct ImportState {
  std::map<std::uint16_t, Schema> schemas;
  std::map<std::uint16_t, Target> channels;
  std::map<std::string, std::uint64_t> skipped;       // topic -> messages not imported
  std::map<std::string, std::uint64_t> undecodable;   // topic -> messages whose data is not its type
  std::vector<PendingEvent> events;
  std::map<std::string, std::string> meta;
  std::string metrics;
  std::uint64_t flight_start = UINT64_MAX;
  std::vector<recorder::RawSample> batch;
};

// A CDR channel of a swiftlet type becomes a topic of the recording, foxglove.Log JSON the events.
void add_channel(ImportState& st, recorder::Recording& rec, const Channel& c) {
  const auto s = st.schemas.find(c.schema_id);
  Target t{c.topic, ""};
  if (c.message_encoding == "cdr" && s != st.schemas.end() && known(s->second.name, ImportTypes{})) {
    t.type = s->second.name;
    rec.add_topic(c.topic, t.type);
  } else if (c.message_encoding == "json" && s != st.schemas.end() && s->second.name == "foxglove.Log") {
    t.type = "events";
  }
  st.channels[c.id] = t;
}

void add_event(ImportState& st, const Target& t, const Message& m) {
  const auto j = nlohmann::json::parse(m.data, nullptr, false);
  if (j.is_discarded() || !j.is_object()) {
    ++st.undecodable[t.topic];
    return;
  }
  const std::string kind = j.value("name", std::string());
  // Expectations are metrics.json's, attached; the export derives them again.
  if (kind != "expectation") st.events.push_back({m.log_time, kind, j.value("message", std::string())});
}

void add_message(ImportState& st, recorder::Recording& rec, const Message& m, const std::string& mcap_file, ImportResult& r) {
  const auto c = st.channels.find(m.channel_id);
  if (c == st.channels.end()) throw ReadError(mcap_file + ": a message on channel " + std::to_string(m.channel_id) + " before its Channel record");
  const Target& t = c->second;
  if (t.type.empty()) {
    ++st.skipped[t.topic];
    return;
  }
  if (t.type == "events") return add_event(st, t, m);
  recorder::RawSample s;
  s.topic = t.topic;
  s.data.assign(m.data.begin(), m.data.end());
  std::uint64_t seq = 0, stamp = 0;
  if (!keys_of(t.type, s.data, seq, stamp, ImportTypes{})) {
    ++st.undecodable[t.topic];
    return;
  }
  s.seq = seq;
  s.stamp_ns = static_cast<std::int64_t>(stamp);
  s.recv_ns = static_cast<std::int64_t>(m.log_time);
  s.source_ns = m.publish_time != m.log_time ? static_cast<std::int64_t>(m.publish_time) : 0;
  if (t.topic == topics::kFlightplan) st.flight_start = std::min(st.flight_start, stamp);
  st.batch.push_back(std::move(s));
  ++r.samples;
  if (st.batch.size() >= 20000) {
    rec.append(st.batch);
    st.batch.clear();
  }
}

// Reads the whole file into rec: samples, meta table and events. Throws when not one sample
// could be read.
void read_into(ImportState& st, recorder::Recording& rec, const std::string& mcap_file, ImportResult& r) {
  ReadHandlers h;
  h.schema = [&](const Schema& s) { st.schemas[s.id] = s; };
  h.channel = [&](const Channel& c) { add_channel(st, rec, c); };
  h.message = [&](const Message& m) { add_message(st, rec, m, mcap_file, r); };
  h.attachment = [&](const Attachment& a) {
    if (a.name == "metrics.json") st.metrics = a.data;
  };
  h.metadata = [&](const std::string& name, const std::map<std::string, std::string>& m) {
    if (name == "run") st.meta = m;
  };
  std::string read_error;
  try {
    read_mcap(mcap_file, h);
  } catch (const ReadError& e) {
    read_error = e.what();
  }
  if (!st.batch.empty()) rec.append(st.batch);
  if (!read_error.empty()) {
    if (r.samples == 0) throw std::runtime_error(read_error);
    r.problems.push_back(read_error + "; the " + std::to_string(r.samples) + " samples before it are imported");
  }
  for (const auto& [k, v] : st.meta) rec.set_meta(k, v);
  if (st.flight_start == UINT64_MAX) st.flight_start = 0;
  for (const auto& e : st.events) {
    rec.add_event(static_cast<std::int64_t>(e.log_time >= st.flight_start ? e.log_time - st.flight_start : 0), e.kind, e.detail);
  }
}

}  // namespace

ImportResult import_run(const std::string& mcap_file, const std::string& run_dir) {
  ImportResult r;
  const std::string db = run_dir + "/recording.sqlite";
  if (fs::exists(db)) {
    r.problems.push_back(db + " exists; give a new run directory; nothing written");
    return r;
  }
  std::error_code ec;
  fs::create_directories(run_dir, ec);
  if (ec) {
    r.problems.push_back(run_dir + ": cannot create: " + ec.message() + "; nothing written");
    return r;
  }
  const std::string partial = db + ".partial";
  fs::remove(partial, ec);
  ImportState st;
  try {
    recorder::Recording rec(partial, recorder::Recording::Mode::ReadWrite);
    read_into(st, rec, mcap_file, r);
  } catch (const std::exception& e) {
    fs::remove(partial, ec);
    r.problems.push_back(e.what() + std::string("; nothing written"));
    return r;
  }
  for (const auto& [topic, n] : st.skipped) {
    r.problems.push_back(topic + ": " + std::to_string(n) + " messages not imported (not CDR of a swiftlet type)");
  }
  for (const auto& [topic, n] : st.undecodable) {
    r.problems.push_back(topic + ": " + std::to_string(n) + " messages do not decode as their schema's type and are left out");
  }
  fs::rename(partial, db, ec);
  if (ec) {
    r.problems.push_back(db + ": " + ec.message() + "; nothing written");
    return r;
  }
  if (!st.metrics.empty()) std::ofstream(run_dir + "/metrics.json", std::ios::binary) << st.metrics;
  r.written = true;
  return r;
}

}  // namespace swiftlet::mcap
