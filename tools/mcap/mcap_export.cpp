#include "tools/mcap/mcap_export.hpp"
#include "common/topics.hpp"

#include "common/cdr.hpp"
#include "components/recorder/recording.hpp"
#include "tools/mcap/idl_texts.hpp"
#include "tools/mcap/mcap_writer.hpp"
#include "tools/topic/topic_types.hpp"

#include <nlohmann/json.hpp>
#include <sqlite3.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include <unistd.h>

#ifndef SWIFTLET_VERSION
#define SWIFTLET_VERSION "unknown"
#endif

namespace swiftlet::mcap {

namespace fs = std::filesystem;
using nlohmann::json;

namespace {

constexpr const char* kEventsTopic = "run/events";

// What the writer needs of one sample.
struct Sample {
  std::uint64_t log_time = 0;
  std::uint64_t publish_time = 0;
  std::uint32_t sequence = 0;
  std::vector<unsigned char> data;
};

struct Topic {
  std::string name;
  std::string type;
  std::vector<Sample> samples;
  std::vector<std::string> writers;  // in order of first appearance
  std::uint64_t undecodable = 0;
};

// The writer name a sample carries, if any.
template <class T>
std::string writer_of(const T&) {
  return {};
}
std::string writer_of(const msg::StateEstimate& m) { return m.writer().to_string(); }
std::string writer_of(const msg::AttitudeSetpoint& m) { return m.writer().to_string(); }
std::string writer_of(const msg::GuidanceStatus& m) { return m.writer().to_string(); }
std::string writer_of(const msg::Health& m) { return m.name().to_string(); }
std::string writer_of(const msg::ParamReply& m) { return m.responder().to_string(); }
std::string writer_of(const msg::StepDone& m) { return m.participant().to_string(); }

// Clears the wall-clock fields of a lockstep sample; true when the sample changed.
template <class T>
bool clear_wall_clock(T&) {
  return false;
}
bool clear_wall_clock(msg::GuidanceStatus& m) {
  if (m.solve_time_ns() == 0) return false;
  m.solve_time_ns(0);
  return true;
}

template <class... Ts>
struct Types {};
using RecordedTypes = Types<msg::GroundTruth, msg::ImuSample, msg::MocapPose, msg::StateEstimate, msg::AttitudeSetpoint,
                            msg::GuidanceStatus, msg::MotorCommand, msg::Flightplan, msg::Health, msg::Clock,
                            msg::StepDone, msg::ParamRequest, msg::ParamReply>;

template <class T>
void load(const recorder::Recording& rec, Topic& t, bool lockstep, bool keep_wall_clock) {
  rec.for_each(t.name, [&](const recorder::RawSample& raw) {
    T m;
    if (!deserialize(raw.data, m)) {
      ++t.undecodable;
      return;
    }
    const std::string w = writer_of(m);
    if (!w.empty() && std::find(t.writers.begin(), t.writers.end(), w) == t.writers.end()) t.writers.push_back(w);
    Sample s;
    s.log_time = raw.stamp_ns > 0 ? static_cast<std::uint64_t>(raw.stamp_ns) : 0;
    const bool wall_publish = !lockstep || keep_wall_clock;
    s.publish_time = wall_publish && raw.source_ns > 0 ? static_cast<std::uint64_t>(raw.source_ns) : s.log_time;
    s.sequence = static_cast<std::uint32_t>(raw.seq);
    if (lockstep && !keep_wall_clock && clear_wall_clock(m)) {
      s.data = serialize(m);
    } else {
      s.data = raw.data;
    }
    t.samples.push_back(std::move(s));
  });
}

template <class T, class... Rest>
bool load_as(const std::string& type, const recorder::Recording& rec, Topic& t, bool lockstep, bool keep, Types<T, Rest...>) {
  if (type == TypeSupportOf<T>::name) {
    load<T>(rec, t, lockstep, keep);
    return true;
  }
  if constexpr (sizeof...(Rest) > 0) {
    return load_as(type, rec, t, lockstep, keep, Types<Rest...>{});
  } else {
    return false;
  }
}

// SQLite's own check of the file; empty when it finds nothing wrong.
std::string damage_of(const std::string& db) {
  sqlite3* h = nullptr;
  std::string out;
  if (sqlite3_open_v2(db.c_str(), &h, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    out = h ? sqlite3_errmsg(h) : "cannot open";
    sqlite3_close(h);
    return out;
  }
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(h, "PRAGMA quick_check(5)", -1, &s, nullptr) != SQLITE_OK) {
    out = sqlite3_errmsg(h);
  } else {
    int rc;
    while ((rc = sqlite3_step(s)) == SQLITE_ROW) {
      const auto* p = reinterpret_cast<const char*>(sqlite3_column_text(s, 0));
      const std::string line = p ? p : "";
      if (line != "ok") out += (out.empty() ? "" : "; ") + line;
    }
    if (rc != SQLITE_DONE && out.empty()) out = sqlite3_errmsg(h);
  }
  sqlite3_finalize(s);
  sqlite3_close(h);
  return out;
}

// A recording cut short (a full disk, a copy that did not finish) has fewer pages than its header
// says, and SQLite then refuses the whole file. A copy whose header counts only the pages present
// opens, and every row on those pages reads. Returns the copy's path (empty when the file is not
// cut short) and says what it did in note.
std::string truncated_copy(const std::string& db, std::string& note) {
  std::ifstream in(db, std::ios::binary);
  std::string head(100, '\0');
  if (!in.read(head.data(), 100)) return {};
  if (head.compare(0, 16, std::string("SQLite format 3\0", 16)) != 0) return {};
  const auto byte = [&](int i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(head[i])); };
  std::uint32_t page = (byte(16) << 8) | byte(17);
  if (page == 1) page = 65536;
  const std::uint32_t pages = (byte(28) << 24) | (byte(29) << 16) | (byte(30) << 8) | byte(31);
  const std::uint64_t size = fs::file_size(db);
  const std::uint64_t present = size / page;
  if (page < 512 || present >= pages || present == 0) return {};
  const fs::path copy = fs::temp_directory_path() / ("swiftlet-export-" + std::to_string(::getpid()) + ".sqlite");
  in.seekg(0);
  std::string data(present * page, '\0');
  if (!in.read(data.data(), static_cast<std::streamsize>(data.size()))) return {};
  for (int i = 0; i < 4; ++i) data[28 + i] = static_cast<char>((present >> (8 * (3 - i))) & 0xFF);
  data[18] = data[19] = 1;  // a rollback journal, not WAL: a read-only open then leaves no -wal and -shm files
  std::ofstream out(copy, std::ios::binary | std::ios::trunc);
  if (!out.write(data.data(), static_cast<std::streamsize>(data.size()))) return {};
  note = db + ": the file is cut short (" + std::to_string(present) + " of " + std::to_string(pages) +
         " pages of " + std::to_string(page) + " bytes); exporting the samples on the pages present";
  return copy.string();
}

std::string profile_of(const std::string& topic) {
  // The readers' profile: the one the recorder subscribed with.
  if (const auto* t = tools::find_topic(topic)) return t->profile;
  return "";
}

std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ",") + x;
  return s;
}

// A foxglove.Log message (JSON), so that Foxglove's Log panel lists the run's events.
std::string log_message(std::uint64_t t_ns, int level, const std::string& name, const std::string& message) {
  json j;
  j["timestamp"] = {{"sec", t_ns / 1000000000ull}, {"nsec", t_ns % 1000000000ull}};
  j["level"] = level;
  j["message"] = message;
  j["name"] = name;
  j["file"] = "";
  j["line"] = 0;
  return j.dump();
}

const char* kLogSchema = R"({
  "title": "foxglove.Log",
  "description": "A run event: a launcher event of the recording (fault, flightplan, end, ...) or an expectation of metrics.json",
  "type": "object",
  "properties": {
    "timestamp": {"type": "object", "properties": {"sec": {"type": "integer", "minimum": 0}, "nsec": {"type": "integer", "minimum": 0}}},
    "level": {"type": "integer", "description": "1 debug, 2 info, 3 warning, 4 error, 5 fatal"},
    "message": {"type": "string"},
    "name": {"type": "string", "description": "event kind"},
    "file": {"type": "string"},
    "line": {"type": "integer", "minimum": 0}
  }
})";

int level_of(const std::string& kind) {
  if (kind == "fault" || kind == "component-exit" || kind == "restart" || kind == "swap") return 3;
  return 2;
}

std::vector<unsigned char> bytes_of(const std::string& s) { return {s.begin(), s.end()}; }

// The recording opened read-only, or a copy of its pages present when it is cut short (salvage
// names that copy, for the caller to remove). Null when neither opens; the problems say why.
std::unique_ptr<recorder::Recording> open_recording(const std::string& db, std::map<std::string, std::string>& topic_types,
                                                    std::string& salvage, ExportResult& r) {
  const std::string damage = damage_of(db);
  std::unique_ptr<recorder::Recording> rec;
  try {
    rec = std::make_unique<recorder::Recording>(db, recorder::Recording::Mode::ReadOnly);
    topic_types = rec->topics();
    if (!damage.empty()) r.problems.push_back(db + ": the file is damaged (SQLite: " + damage + "); exporting what can be read");
  } catch (const std::exception& e) {
    std::string note;
    salvage = truncated_copy(db, note);
    try {
      if (salvage.empty()) throw;
      rec = std::make_unique<recorder::Recording>(salvage, recorder::Recording::Mode::ReadOnly);
      topic_types = rec->topics();
      r.problems.push_back(note);
    } catch (const std::exception&) {
      r.problems.push_back(std::string(e.what()) + (damage.empty() ? "" : " (SQLite's check: " + damage + ")") +
                           "; not a readable recording, nothing written");
      return nullptr;
    }
  }
  return rec;
}

// One topic's samples, decoded once to check them (and to learn the writer names); false when
// the topic is left out whole. Every sample that cannot be read is counted in r.left_out.
bool load_topic(const recorder::Recording& rec, Topic& t, bool lockstep, bool keep_wall_clock, ExportResult& r) {
  const std::string& name = t.name;
  const std::string& type = t.type;
  std::uint64_t expected = 0;
  bool counted = true;
  try {
    expected = rec.count(name);
  } catch (const std::exception&) {
    counted = false;
  }
  if (!schema_text_of(type)) {
    r.problems.push_back(name + ": type " + type + " has no IDL in idl/swiftlet/; its " + std::to_string(expected) +
                         " samples are left out");
    r.left_out += expected;
    return false;
  }
  try {
    if (!load_as(type, rec, t, lockstep, keep_wall_clock, RecordedTypes{})) {
      r.problems.push_back(name + ": type " + type + " is not a type of this build; its " + std::to_string(expected) +
                           " samples are left out");
      r.left_out += expected;
      return false;
    }
  } catch (const std::exception& e) {
    r.problems.push_back(name + ": reading the samples failed after " + std::to_string(t.samples.size() + t.undecodable) +
                         " (" + e.what() + ")");
  }
  const std::uint64_t read = t.samples.size() + t.undecodable;
  if (t.undecodable) {
    r.problems.push_back(name + ": " + std::to_string(t.undecodable) + " of " + std::to_string(read) +
                         " samples do not deserialize as " + type + " and are left out");
    r.left_out += t.undecodable;
  }
  if (!counted) {
    r.problems.push_back(name + ": the recording cannot count its samples; " + std::to_string(read) + " were read");
  } else if (read < expected) {
    r.problems.push_back(name + ": " + std::to_string(expected - read) + " of " + std::to_string(expected) +
                         " samples cannot be read from the recording and are left out");
    r.left_out += expected - read;
  }
  return true;
}

// metrics.json as a file (the attachment) and as JSON (the expectations).
struct RunMetrics {
  std::string text;
  json doc;
  bool parsed = false;
};

RunMetrics read_metrics(const std::string& run_dir, bool drop_wall, ExportResult& r) {
  RunMetrics m;
  if (std::ifstream in(run_dir + "/metrics.json", std::ios::binary); in) {
    m.text.assign(std::istreambuf_iterator<char>(in), {});
    try {
      m.doc = json::parse(m.text);
      m.parsed = true;
    } catch (const json::exception& e) {
      r.problems.push_back(run_dir + "/metrics.json: not JSON (" + std::string(e.what()) + "); attached as it is");
    }
  }
  if (drop_wall && m.parsed && m.doc.is_object()) {
    for (const auto& k : wall_clock_keys()) m.doc.erase(k);
    m.text = m.doc.dump(2) + "\n";
  }
  return m;
}

// Sim times of the recording, ns: its first and last sample, and the flight's start.
struct RunSpan {
  std::uint64_t first = 0;
  std::uint64_t last = 0;
  std::uint64_t flight_start = 0;
};

// The launcher stamps its events relative to the tick that published the flightplan, whose
// stamp_ns is that tick's time.
RunSpan span_of(const std::vector<Topic>& topics) {
  std::uint64_t first_time = UINT64_MAX, last_time = 0, flight_start = UINT64_MAX;
  for (const auto& t : topics) {
    for (const auto& s : t.samples) {
      first_time = std::min(first_time, s.log_time);
      last_time = std::max(last_time, s.log_time);
    }
    if (t.name == topics::kFlightplan && !t.samples.empty()) flight_start = t.samples.front().log_time;
  }
  if (first_time == UINT64_MAX) first_time = 0;
  if (flight_start == UINT64_MAX) flight_start = first_time;
  return {first_time, last_time, flight_start};
}

// The "run/events" topic: the launcher's events at the sim time they happened, then one
// message per expectation of metrics.json at the end of the run.
Topic events_topic(const std::vector<recorder::Recording::Event>& events, const RunMetrics& metrics, const RunSpan& span) {
  Topic ev{kEventsTopic, "foxglove.Log", {}, {"launcher"}, 0};
  for (const auto& e : events) {
    Sample s;
    s.log_time = span.flight_start + static_cast<std::uint64_t>(std::max<std::int64_t>(0, e.t_ns));
    s.publish_time = s.log_time;
    s.sequence = static_cast<std::uint32_t>(ev.samples.size());
    s.data = bytes_of(log_message(s.log_time, level_of(e.kind), e.kind, e.detail));
    ev.samples.push_back(std::move(s));
  }
  if (metrics.parsed && metrics.doc.contains("expectations") && metrics.doc["expectations"].is_array()) {
    for (const auto& x : metrics.doc["expectations"]) {
      const bool held = x.value("held", false);
      const std::string text = x.value("metric", std::string()) + " " + x.value("wanted", std::string()) + ": got " +
                               x.value("got", std::string()) + (held ? ", held" : ", FAILED");
      Sample s;
      s.log_time = std::max(span.last, span.flight_start);
      s.publish_time = s.log_time;
      s.sequence = static_cast<std::uint32_t>(ev.samples.size());
      s.data = bytes_of(log_message(s.log_time, held ? 2 : 4, "expectation", text));
      ev.samples.push_back(std::move(s));
    }
  }
  std::stable_sort(ev.samples.begin(), ev.samples.end(),
                   [](const Sample& a, const Sample& b) { return a.log_time < b.log_time; });
  return ev;
}

// One channel per recorded topic (and one schema per type), then the events' channel; returns
// the channel id of each topic in order, the events' last.
std::vector<std::uint16_t> add_channels(Writer& w, const std::vector<Topic>& topics) {
  std::map<std::string, std::uint16_t> schemas;
  std::vector<std::uint16_t> channel_of;
  for (const auto& t : topics) {
    auto it = schemas.find(t.type);
    if (it == schemas.end()) it = schemas.emplace(t.type, w.add_schema(t.type, "omgidl", *schema_text_of(t.type))).first;
    std::map<std::string, std::string> md{{"type", t.type}};
    if (const std::string p = profile_of(t.name); !p.empty()) md["qos_profile"] = p;
    if (!t.writers.empty()) md["writers"] = join(t.writers);
    channel_of.push_back(w.add_channel(it->second, t.name, "cdr", md));
  }
  const std::uint16_t log_schema = w.add_schema("foxglove.Log", "jsonschema", kLogSchema);
  channel_of.push_back(w.add_channel(log_schema, kEventsTopic, "json", {{"writers", "launcher"}}));
  return channel_of;
}

// Every message in log_time order (ties: channel order, then recording order).
void add_messages(Writer& w, const std::vector<Topic>& topics, const std::vector<std::uint16_t>& channel_of) {
  struct Ref {
    std::uint64_t log_time;
    std::uint32_t topic;
    std::uint32_t index;
  };
  std::vector<Ref> order;
  for (std::uint32_t i = 0; i < topics.size(); ++i) {
    for (std::uint32_t k = 0; k < topics[i].samples.size(); ++k) order.push_back({topics[i].samples[k].log_time, i, k});
  }
  std::stable_sort(order.begin(), order.end(), [](const Ref& a, const Ref& b) { return a.log_time < b.log_time; });
  for (const auto& ref : order) {
    const Sample& s = topics[ref.topic].samples[ref.index];
    w.add_message(channel_of[ref.topic], s.sequence, s.log_time, s.publish_time, s.data);
  }
}

// The meta table as the metadata record "run", less the wall-clock keys when they are dropped.
std::map<std::string, std::string> run_metadata(const std::map<std::string, std::string>& meta, bool drop_wall) {
  std::map<std::string, std::string> run_meta;
  for (const auto& [k, v] : meta) {
    if (drop_wall && std::find(wall_clock_keys().begin(), wall_clock_keys().end(), k) != wall_clock_keys().end()) continue;
    run_meta[k] = v;
  }
  return run_meta;
}

// Writes the file: schemas and channels first, then the messages, the attachment and the
// metadata; to out_file + ".partial", renamed when complete. What was written goes to r; on a
// failure the partial file is removed and nothing is written.
void write_mcap(const std::string& out_file, std::vector<Topic> topics, Topic ev, const RunMetrics& metrics,
                const RunSpan& span, const std::map<std::string, std::string>& run_meta, bool drop_wall,
                const ExportOptions& options, ExportResult& r) {
  const fs::path out_path(out_file);
  const std::string partial = out_file + ".partial";
  try {
    if (out_path.has_parent_path()) fs::create_directories(out_path.parent_path());
    std::ofstream out(partial, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(partial + ": cannot write");
    Writer w(out, {"", std::string("swiftlet ") + SWIFTLET_VERSION, options.chunk_size});
    const std::vector<std::uint16_t> channel_of = add_channels(w, topics);
    topics.push_back(std::move(ev));
    add_messages(w, topics, channel_of);
    const std::uint64_t end_time = std::max(span.last, span.flight_start);
    if (!metrics.text.empty()) w.add_attachment(end_time, 0, "metrics.json", "application/json", bytes_of(metrics.text));
    if (!run_meta.empty()) w.add_metadata("run", run_meta);
    w.add_metadata("export", {{"source", "recording.sqlite"},
                              {"samples_left_out", std::to_string(r.left_out)},
                              {"wall_clock", drop_wall ? "left out (lockstep)" : "kept"}});
    w.finish();
    r.messages = w.message_count();
    r.channels = channel_of.size();
    r.bytes = w.bytes_written();
    out.close();
    if (!out) throw std::runtime_error(partial + ": write failed");
    fs::rename(partial, out_path);
    r.written = true;
  } catch (const std::exception& e) {
    std::error_code ec;
    fs::remove(partial, ec);
    r.problems.push_back(out_file + ": " + e.what() + "; nothing written");
    r.written = false;
  }
}

}  // namespace

const std::vector<std::string>& wall_clock_keys() {
  static const std::vector<std::string> keys{"wall_time_s", "stepping_wall_s"};
  return keys;
}

ExportResult export_run(const std::string& run_dir, const std::string& out_file, const ExportOptions& options) {
  ExportResult r;
  const std::string db = run_dir + "/recording.sqlite";
  if (!fs::exists(db)) {
    r.problems.push_back(db + ": no recording (give a run directory written by swiftlet launch); nothing written");
    return r;
  }
  std::map<std::string, std::string> topic_types;
  std::string salvage;  // a copy of a cut-short recording, removed at the end
  struct Remove {
    std::string& path;
    ~Remove() {
      std::error_code ec;
      if (!path.empty()) fs::remove(path, ec);
    }
  } remove_salvage{salvage};
  const std::unique_ptr<recorder::Recording> rec = open_recording(db, topic_types, salvage, r);
  if (!rec) return r;
  std::map<std::string, std::string> meta;
  std::vector<recorder::Recording::Event> events;
  try {
    meta = rec->meta();
  } catch (const std::exception& e) {
    r.problems.push_back(db + ": the run's meta table cannot be read (" + e.what() + ")");
  }
  try {
    events = rec->events();
  } catch (const std::exception& e) {
    r.problems.push_back(db + ": the run's events cannot be read (" + e.what() + ")");
  }
  const auto mode = meta.find("mode");
  const bool lockstep = mode != meta.end() && mode->second == "lockstep";
  const bool drop_wall = lockstep && !options.keep_wall_clock;

  std::vector<Topic> topics;
  for (const auto& [name, type] : topic_types) {
    Topic t{name, type, {}, {}, 0};
    if (load_topic(*rec, t, lockstep, options.keep_wall_clock, r)) topics.push_back(std::move(t));
  }
  if (!salvage.empty()) {
    std::uint64_t n = 0;
    for (const auto& t : topics) n += t.samples.size();
    r.problems.push_back(db + ": " + std::to_string(n) + " samples on " + std::to_string(topics.size()) +
                         " topics could be read from the pages present; the rest of the recording is lost");
  }
  const RunMetrics metrics = read_metrics(run_dir, drop_wall, r);
  const RunSpan span = span_of(topics);
  Topic ev = events_topic(events, metrics, span);

  write_mcap(out_file, std::move(topics), std::move(ev), metrics, span, run_metadata(meta, drop_wall), drop_wall,
             options, r);
  return r;
}

}  // namespace swiftlet::mcap
